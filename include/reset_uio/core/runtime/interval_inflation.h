#pragma once
// What sampling and noise add to the certified interval of hull_interval.h on the sampled
// path (SampledEstimator): the hull x̂ - conv{e_vi} is exact for the continuous observer
// driven by the true y; the node flows Z with u held (as the plant's u is) and y linear
// between samples, and y carries noise. Both enter x̂ at the samples as a Z-error ζ
// (x̂ = Z - E y with the same sampled y), so x ∈ x̂ - ζ - conv{e_vi} and the interval is
// widened entry-wise by a bound on |ζ| (doc/interval.md).
//
// Sampling term. w = y_lin - y, the chord error of the true y on each step, drives
//   ζ' = N ζ + L w        (flow, the same (N, L) as (R-Obs))
//   ζ⁺ = H ζ + J w(t_j)   (R-UIO jumps: H = M - A_R E C of (error-dynamic), J = -(I - A_R) M E)
// Chord error: |w_i| ≤ h² max|y_i''| / 8 on a step of length h; y_i'' is estimated from
// the last three samples' second divided difference, times kSamplingSafety = 2 (y'' may
// vary over the two steps the difference spans; a kink of y at a sample, CB ≠ 0 with u
// stepping, only makes the difference larger), less the noise's share k σ_{y''}
// (σ_{y''} = √6 σ / h² at a fixed rate: curvature below the noise is counted by the noise
// term). δ_k is the bound of step k. A fading max δ̄_k = max(δ_k, e^{-h/T_f} δ̄_{k-1}),
// T_f = 4 / |α(N)|, then bounds every past step, δ_{k-m} ≤ e^{(t_k - t_{k-m})/T_f} δ̄_k, so
//   |ζ(t_k)| ≤ G_f δ̄_k,  G_f = ∫₀^∞ |e^{N σ} L| e^{σ/T_f} dσ   (entry-wise |·|, finite for
// 1/T_f < |α(N)|), for the C-UIO; for the R-UIO after its last jump at t_j the jump's part
// decays in the norm ‖ζ‖_P = √(ζᵀ P_ζ ζ), Nᵀ P_ζ + P_ζ N = -I (so ‖e^{N t} ζ‖_P ≤ e^{-λ t} ‖ζ‖_P,
// λ = 1 / (2 λ_max(P_ζ))), and |ζ_j| ≤ √(P_ζ⁻¹)_jj ‖ζ‖_P:
//   |ζ(t_k)| ≤ r⁺ e^{-λ (t_k - t_j)} √diag(P_ζ⁻¹) + G_f δ̄_k,
//   r⁺ = √(b⁺ᵀ |P_ζ| b⁺),  b⁺ = |H| b(t_j⁻) + |J| δ (the step's δ)
// (a scalar carried, no matrix product per sample).
// Assumption: y is C² within each step and the sampled δ_k bounds the step's chord error
// (the rate resolves y's curvature); under it the bound is rigorous. It stays bounded:
// the jump's part decays between jumps, and |H| of the paper example is ≈ a projection.
// A discrete design (observer_flow.h) has no sampling term (zero): its map is the plant's
// exact sampled model for u and v held over each step (zero-order hold), so the hull is exact
// there; v varying inside a step leaks M Γ_v-orthogonal terms that this does not bound.
//
// Noise term. n_k ~ N(0, σ² I) white on each sampled y: the C-UIO's noise part (noise_estimate.h)
//   ζ_{k+1} = Φ ζ_k + (Γ₀ - Γ₁) n_k + Γ₁ n_{k+1},  ξ_k = ζ_k - Γ₁ n_k,
//   ξ_{k+1} = Φ ξ_k + B_ξ n_k,  x̂-noise = ζ_k - E n_k = ξ_k + (Γ₁ - E) n_k,
// ξ_k independent of n_k, so at stationarity Cov = σ² Σ₁,
//   Σ₁ = Ξ₁ + (Γ₁ - E)(Γ₁ - E)ᵀ,  Φ Ξ₁ Φᵀ - Ξ₁ + B_ξ B_ξᵀ = 0   (lyapunov.h),
// and the interval is widened by k σ √(Σ₁)_jj (k = interval_noise_k). The default k = 4:
// two-sided Gaussian tail 6.3e-5 per entry, so by Bonferroni all n entries hold jointly with
// ≥ 99.9 % for n ≤ 15. The R-UIO uses the same Σ₁: its resets inject J n, but with noise
// the auto reset floor stops them once the hull is at the noise level (noise_floor.h).
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/runtime/sampled_noise.h"

namespace reset_uio {

constexpr double kDefaultIntervalNoiseK = 4.0;  // k of k σ √Σ_jj: ≥ 99.9 % jointly for n ≤ 15
constexpr double kSamplingSafety = 2.0;         // on the second-difference estimate of y''
// The residual's sampling term (residualReset) takes the median of the last kRobustSteps
// step bounds δ_k before the fading max: a jump of y at one sample (a sensor fault's onset,
// a bias or a stuck reading) gives two huge second differences, which the interval must
// count (y is no longer C²) but which, counted in the detector's bound b, would hide the very
// fault it is to see (seen: b 0.26 for 8 s after a 0.5 bias on y_1 of the paper example).
// Real curvature lasts over many samples and passes the median.
constexpr int kRobustSteps = 5;
// When σ in use rises by more than this factor (or becomes known: noise_sigma auto), the
// residual's window restarts: its past δ_k took the noise above the old σ for curvature (seen:
// with σ̂ a 1.8 s detection delay, against 0.8 s with σ declared).
constexpr double kSigmaRise = 1.1;

// Σ₁ = Cov(x̂ error from noise) / σ² of the sampled C-UIO at period h (above):
// estimateNoiseCovariance, sampled_noise.h.

// G_f = ∫₀^∞ |e^{N σ} L| e^{σ/T_f} dσ (n×p), by the trapezoid rule on a fine grid (+1 %).
// Error(kNotHurwitz, "N") unless N is Hurwitz with 1/T_f < |α(N)|.
Matrix fadingGain(const Matrix& N, const Matrix& L, double T_f);

// The sampling term's recursion (above), for the R-UIO (jumps) and the C-UIO (none).
// No heap allocation on a step without a jump; never throws after construction.
class SamplingErrorBound {
 public:
  SamplingErrorBound() = default;
  explicit SamplingErrorBound(const ObserverConfig& config);  // Error from fadingGain

  void restart();  // ζ = 0 at a (re)start: both observers start at the given x̂(0)
  // A new sample y_k dt seconds after the last (y_1, y_0 the two before; y_2 empty while
  // only one is known): δ_k of the step, the fading max. sigma: the noise's std in use.
  void addStep(double dt, const Vector& y, const Vector& y_last, const Vector& y_before,
               double dt_before, double sigma, double noise_k);
  void flow(double h);  // the R-UIO's flow over a piece of the step (h seconds)
  void jump();  // the R-UIO jumps (e⁺ = H e): b⁺ = |H| b⁻ + |J| δ_k

  Vector reset() const;     // bound on |ζ| of the R-UIO at the last sample (n entries)
  Vector baseline() const;  // bound on |ζ| of the C-UIO
  // reset() with δ̄ of the median of the last kRobustSteps δ_k (above): the sampling term of
  // the residual detector's bound (diagnosis_outputs.h); no bound where y jumps.
  Vector residualReset() const;
  const Vector& chordBound() const { return delta_bar_; }  // δ̄ (p entries, units of y)

 private:
  Matrix G_f_, H_abs_, J_abs_, P_abs_;  // P_ζ of the decay norm, |P_ζ|
  Vector unit_;                         // √diag(P_ζ⁻¹)
  double T_f_ = 1.0, lambda_ = 0.0;
  double t_ = 0.0, t_jump_ = 0.0, r_jump_ = 0.0;  // time since the start, of the last jump; r⁺
  double fade_dt_ = 0.0, fade_ = 1.0;   // e^{-dt/T_f} for the last dt (cached)
  Vector delta_, delta_bar_;
  Matrix recent_;            // the last kRobustSteps δ_k (p × kRobustSteps, a ring)
  Vector robust_bar_;        // fading max of their median
  long steps_ = 0;           // δ_k's since the (re)start (or the last rise of σ)
  double sigma_last_ = 0.0;  // σ of the last step
  bool jumped_ = false;
  Vector jumpPart(double r_jump) const;  // the R-UIO's last jump, decayed
  double jumpRadius(const Vector& before, const Vector& delta) const;  // r⁺ of a jump
  double r_jump_robust_ = 0.0;           // r⁺ of residualReset()
};

// k σ √(Σ₁)_jj, Σ₁ cached per period (SamplePeriodCache: when the period's 1 s EWMA moves by > 5 %).
class NoiseIntervalTerm {
 public:
  NoiseIntervalTerm() = default;
  explicit NoiseIntervalTerm(const ObserverConfig& config) : config_(config) {}
  // Once per sample while the noise term is in use (σ > 0, k > 0): the period's EWMA, Σ₁
  // when it moved. Never throws (a failed solve keeps the last Σ₁).
  void addStep(double dt);
  Vector bound(double sigma, double k) const;  // n entries; 0 before the first step
  const Vector& unitStd() const { return unit_std_; }  // √(Σ₁)_jj at σ = 1

 private:
  ObserverConfig config_;
  Vector unit_std_;
  SamplePeriodCache period_;
};

}  // namespace reset_uio
