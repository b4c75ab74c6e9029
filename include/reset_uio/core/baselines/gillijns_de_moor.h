#pragma once
// Baseline (b) beside the C-UIO: the unbiased minimum-variance input and state filter of
// S. Gillijns & B. De Moor, "Unbiased minimum-variance input and state estimation for
// linear discrete-time systems", Automatica 43 (2007) 111-116, for systems without direct
// feedthrough,
//   x_{k+1} = A_d x_k + B_d u_k + G d_k + w_k,   y_k = C x_k + v_k,
// here the plant discretised exactly over each sample interval h with u, v held
// (discretization.h, as the plant simulator): A_d = Φ, [B_d G] = Γ₀ of (A, [B D]), so
// d_{k-1} is v held over [t_{k-1}, t_k] (the ZOH value). Nothing is assumed about d: it is
// estimated from the innovation by weighted least squares and the state update is made
// blind to it. No process noise (w = 0: the plant model is the simulator's), R = σ² I.
// Per sample k (the paper's recursion (3)-(6), the gains of its Sections 3-4):
//   x̂_{k|k-1} = Φ x̂_{k-1|k-1} + B_d u,      P_{k|k-1} = Φ P_{k-1|k-1} Φᵀ
//   R̃_k = C P_{k|k-1} Cᵀ + R,   F_k = C G,   M_k = (F_kᵀ R̃_k⁻¹ F_k)⁻¹ F_kᵀ R̃_k⁻¹
//   d̂_{k-1} = M_k (y_k - C x̂_{k|k-1}),      P^d_{k-1} = (F_kᵀ R̃_k⁻¹ F_k)⁻¹
//   x̂*_{k|k} = x̂_{k|k-1} + G d̂_{k-1},
//   P*_{k|k} = (I - G M_k C) P_{k|k-1} (I - G M_k C)ᵀ + G M_k R M_kᵀ Gᵀ,  S*_k = -G M_k R
//   R̃*_k = (I - F_k M_k) R̃_k (I - F_k M_k)ᵀ      (singular: rank p - m)
//   K_k = (P*_{k|k} Cᵀ + S*_k) αᵀ (α R̃*_k αᵀ)⁻¹ α   (α: p - m rows, α F_k = 0)
//   x̂_{k|k} = x̂*_{k|k} + K_k (y_k - C x̂*_{k|k})
// It needs rank(C G) = rank(G) = m (the paper's existence condition): checked on the
// continuous (C, D) at construction (Error(kRank, "D")) and on each new h at run time.
// k = 0 (the first sample after reset()) is a plain Kalman update: y_0 holds no d.
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/baselines/sample_filter.h"

namespace reset_uio {

class GillijnsDeMoor : public SampleFilter {
 public:
  // Error(kRank, "D") unless rank(D) = rank(C D) = m; the SampleFilter errors otherwise.
  GillijnsDeMoor(const LinearSystem& plant, double noise_sigma);

  // d̂_{k-1}: v over [t_{k-1}, t_k] (m entries; zero before the first interval).
  const Vector& unknownInputEstimate() const { return d_hat_; }
  const Matrix& unknownInputCovariance() const { return P_d_; }  // P^d_{k-1}

 protected:
  void prime(const Vector& x_hat0, const Matrix& P0) override;
  bool start(const Vector& y) override;
  bool advance(double h, const Vector& u, const Vector& y) override;

 private:
  CachedDiscretizer discretizer_;  // of (A, [B D])
  Vector x_, d_hat_;
  Matrix P_, P_d_;
};

}  // namespace reset_uio
