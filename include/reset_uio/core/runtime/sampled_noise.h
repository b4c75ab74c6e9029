#pragma once
// The noise model of the sampled C-UIO, one for the σ estimate (noise_estimate.h), the
// residual detector (residual_detector.h) and the interval's noise term (interval_inflation.h).
// y_k = C x_k + n_k, n_k ~ N(0, σ² I) white, sampled every h seconds; the C-UIO flows Z with
// y linear between samples (ResetObserver), so the noise part ζ of Z obeys
//   ζ_{k+1} = Φ ζ_k + (Γ₀ - Γ₁) n_k + Γ₁ n_{k+1},  Φ = e^{N h}, Γ₀, Γ₁ of (N, L) (discretization.h);
// ξ_k = ζ_k - Γ₁ n_k depends on n_0 .. n_{k-1} only:
//   ξ_{k+1} = Φ ξ_k + B_ξ n_k,  B_ξ = Φ Γ₁ + Γ₀ - Γ₁,   Φ Ξ₁ Φᵀ - Ξ₁ + B_ξ B_ξᵀ = 0 (lyapunov.h),
// and at stationarity, per σ²:
//   the residual r = y - C x̂ = D_r n_k - C ξ_k:  R₁ = D_r D_rᵀ + C Ξ₁ Cᵀ,  D_r = I + C E - C Γ₁;
//   the estimate's error x̂ - x = ξ_k + (Γ₁ - E) n_k:  Σ₁ = Ξ₁ + (Γ₁ - E)(Γ₁ - E)ᵀ.
// A discrete design (observer_flow.h) is the same model with Φ = N(h), Γ₀ = L(h), Γ₁ = 0:
// ε_{k+1} = N ε_k + L n_k, x̂ - x = ε_k - E n_k, r = (I + C E) n_k - C ε_k.
#include <limits>

#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/observer/observer_config.h"

namespace reset_uio {

// Φ, Γ₀, Γ₁ and Ξ₁ at period h (above). Error(kInput, "dt") for h not finite > 0, the
// Stein solver's errors otherwise.
struct SampledNoiseModel {
  DiscreteStep step;  // of (N, L) over h, y linear: Γ₀, Γ₁
  Matrix Xi;          // Ξ₁
  SampledNoiseModel(const ObserverConfig& config, double h);
  // R₁ = E[r rᵀ] / σ². Error(kConfig, "noise_sigma") when I + C E = 0 (directNoiseMap).
  Matrix residualCovariance(const ObserverConfig& config) const;
  Matrix estimateCovariance(const ObserverConfig& config) const;  // Σ₁ = Cov(x̂ - x) / σ²
};

// I + C E, the direct path of the noise into y - C x̂. Error(kConfig, "noise_sigma") when it
// vanishes (rank CD = p: the unknown input reaches every output), so auto makes no sense.
Matrix directNoiseMap(const ObserverConfig& config);

// R₁ and Σ₁ of the model at period h (the errors above).
Matrix residualCovariance(const ObserverConfig& config, double h);
Matrix estimateNoiseCovariance(const ObserverConfig& config, double h);

// The period a noise model is taken at, cached: h̄, the 1 s EWMA of the periods (the running
// mean of the first ones, so h̄ = the first period at the first), and whether the model is
// due: none yet, or h̄ moved by more than 5 % from the period it was taken at (the model
// moves O(h): jitter costs nothing).
class SamplePeriodCache {
 public:
  // A period above max_period is a gap, not a period (not averaged).
  explicit SamplePeriodCache(double max_period = std::numeric_limits<double>::infinity())
      : max_period_(max_period) {}
  void add(double dt);  // ignored unless finite, > 0 and ≤ max_period
  double mean() const { return h_mean_; }  // h̄; 0 before the first period
  bool due() const;                        // h̄ > 0 and (no model or h̄ moved > 5 %)
  void taken() { h_model_ = h_mean_; }     // the model is now the one at h̄
  bool hasModel() const { return h_model_ > 0.0; }

 private:
  double max_period_;
  double h_mean_ = 0.0, h_model_ = 0.0;
  long count_ = 0;
  double weight_dt_ = 0.0, weight_ = 0.0;  // 1 - e^{-dt/1 s} for the last dt (a fixed rate pays one expm1)
};

}  // namespace reset_uio
