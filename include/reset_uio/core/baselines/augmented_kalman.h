#pragma once
// Baseline (a) beside the C-UIO: the Kalman filter on the augmented state z = [x; v], the
// unknown input v modelled as a random walk v' = w_v, w_v white of intensity q_v I
// ((units of v)²/s):
//   z' = F z + [B; 0] u + [0; I] w_v,   F = [[A, D], [0, 0]],   y = [C 0] z + noise.
// Discretised exactly over each sample interval h, u held (discretization.h, as the plant
// simulator; the x-block of Φ_z is the plant's Φ and its (1,2) block the plant's Γ_v):
//   z_k = Φ_z z_{k-1} + Γ_z u + w_k,   Φ_z = e^{F h},   Γ_z = ∫₀ʰ e^{Fs} ds [B; 0],
//   Q_d = Cov w_k = ∫₀ʰ e^{Fs} diag(0, q_v I) e^{Fᵀs} ds   (Van Loan 1978, metrics.h).
// Predict P⁻ = Φ_z P Φ_zᵀ + Q_d; update K = P⁻Hᵀ(H P⁻ Hᵀ + R)⁻¹, H = [C 0], in Joseph form.
// The prior of v is v̂(0) = 0 with variance v_variance0 I; x's prior comes from reset().
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/baselines/kalman_options.h"
#include "reset_uio/core/baselines/sample_filter.h"

namespace reset_uio {

struct AugmentedKalmanOptions {
  double q_v = kDefaultKalmanQv;                // intensity of v's random walk, (units of v)²/s; > 0
  double v_variance0 = kDefaultKalmanVVariance0;  // Var v(0), (units of v)²; ≥ 0
  double noise_sigma = 0.0;   // std of y's white noise (units of y); 0: kMinMeasurementVariance
  void validate() const;      // Error(kConfig, "q_v" / "v_variance0" / "noise_sigma")
};

class AugmentedKalman : public SampleFilter {
 public:
  AugmentedKalman(const LinearSystem& plant, const AugmentedKalmanOptions& options);

  // The exact discrete model of z over h (cached: recomputed only when h changes).
  struct Model {
    double h = 0.0;
    Matrix Phi, Gamma, Q;  // Φ_z, Γ_z, Q_d
  };
  const Model& model(double h);

  const Vector& unknownInputEstimate() const { return v_hat_; }  // v̂_{k|k}
  const Vector& augmentedEstimate() const { return z_; }        // [x̂; v̂]_{k|k}
  const Matrix& augmentedCovariance() const { return P_z_; }    // P_{k|k} of z
  const AugmentedKalmanOptions& options() const { return options_; }

 protected:
  void prime(const Vector& x_hat0, const Matrix& P0) override;
  bool start(const Vector& y) override;
  bool advance(double h, const Vector& u, const Vector& y) override;

 private:
  bool update(const Vector& z_prior, const Matrix& P_prior, const Vector& y);

  AugmentedKalmanOptions options_;
  Matrix H_;                    // [C 0]
  CachedDiscretizer discretizer_;  // of (F, [B; 0])
  Model model_;
  Vector z_, v_hat_;
  Matrix P_z_;
};

}  // namespace reset_uio
