#pragma once
// The plant (general-sys) x' = A x + B u + D v, y = C x (+ w, w white with std σ) sampled
// at a fixed period h with u, v held over each step (ZOH), by the exact discretisation
//   x_{k+1} = Φ x_k + Γ₀ [u_k; v_k],   Φ = e^{A h}   (discretization.h).
// Units are the plant's; time in seconds.
#include <random>

#include "reset_uio/core/model/linear_system.h"
#include "reset_uio/core/numerics/discretization.h"

namespace reset_uio {

class SampledPlant {
 public:
  // Preconditions: sys valid, h > 0, x0 of size n, noise_sigma ≥ 0; Error(kConfig/kSize).
  SampledPlant(const LinearSystem& sys, double h, const Vector& x0, double noise_sigma = 0.0,
               unsigned long seed = 1);

  Vector output();                                 // y_k = C x_k + w_k
  void step(const Vector& u, const Vector& v);     // x_{k+1} = Φ x_k + Γ₀ [u; v]
  // The same over another period h_k > 0 (sample-time jitter): Φ(h_k), Γ₀(h_k), cached per h.
  void step(const Vector& u, const Vector& v, double h);
  const Vector& state() const { return x_; }
  double period() const { return step_.h; }

 private:
  void advance(const DiscreteStep& step, const Vector& u, const Vector& v);

  LinearSystem sys_;
  DiscreteStep step_;
  CachedDiscretizer varying_;  // of (A, [B D]), for step(u, v, h)
  Vector x_;
  double sigma_;
  std::mt19937_64 rng_;
};

}  // namespace reset_uio
