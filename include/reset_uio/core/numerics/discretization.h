#pragma once
// Exact discretisation of a linear flow x' = A x + B w over a step h, with w either held
// (zero-order hold) or linear between the step's two samples (first-order hold):
//   x(h) = Φ x(0) + Γ₀ w(0) + Γ₁ (w(h) - w(0)),
//   Φ = e^{Ah},  Γ₀ = ∫₀ʰ e^{Aσ} dσ B,  Γ₁ = (1/h) ∫₀ʰ e^{A(h-s)} s ds B,
// all three read off one matrix exponential of [[A, B, 0], [0, 0, I], [0, 0, 0]]·h.
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

struct DiscreteStep {
  double h = 0.0;
  Matrix Phi, Gamma0, Gamma1;
};

// Precondition: h ≥ 0 finite; A square, B with A.rows() rows.
DiscreteStep discretize(const Matrix& A, const Matrix& B, double h);

// The sampled plant x_{k+1} = Φ x_k + Γ_u u_k + Γ_v v_k, y_k = C x_k with u, v held over
// each period h (exact ZOH): {A = Φ, B = Γ_u, C, D = Γ_v}, [Γ_u Γ_v] = ∫₀ʰ e^{As} ds [B D]
// from one exponential of [A, [B D]]. Error(kInput, "h") unless h > 0 finite; sys.validate().
LinearSystem zohDiscretize(const LinearSystem& sys, double h);

// Keeps the last step's matrices: a stream at a fixed rate pays one exponential in all.
class CachedDiscretizer {
 public:
  CachedDiscretizer() = default;
  CachedDiscretizer(Matrix A, Matrix B) : A_(std::move(A)), B_(std::move(B)) {}
  const DiscreteStep& step(double h);  // recomputed only when h changes (relative 1e-12)
  const Matrix& A() const { return A_; }
  const Matrix& B() const { return B_; }

 private:
  Matrix A_, B_;
  DiscreteStep cached_;
  bool valid_ = false;
};

}  // namespace reset_uio
