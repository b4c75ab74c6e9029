#pragma once
// The online estimate of σ (`noise_sigma: auto`), the std of the white noise on each output,
// from the output residual r_k = y_k - C x̂_k of the C-UIO baseline once the transient is over.
// The C-UIO, not the R-UIO: it flows without jumps, so its noise part is stationary, whereas
// every reset injects -(I - A_R) M E n into the R-UIO's estimate.
//
// Residual model. y_k = C x_k + n_k, n_k ~ N(0, σ² I) white, sampled every h seconds; the
// C-UIO flows Z with y linear between samples (ResetObserver), so the noise part ζ of Z obeys
//   ζ_{k+1} = Φ ζ_k + (Γ₀ - Γ₁) n_k + Γ₁ n_{k+1},  Φ = e^{N h}, Γ₀, Γ₁ of (N, L) (discretization.h),
// and with x̂ = Z - E y, M = I + E C (uio_design.h) the residual is
//   r_k = -C e_k + (I + C E) n_k - C ζ_k,    e_k = e^{N t_k} e(0) the noise-free error.
// ξ_k = ζ_k - Γ₁ n_k depends on n_0 .. n_{k-1} only:
//   ξ_{k+1} = Φ ξ_k + B_ξ n_k,  B_ξ = Φ Γ₁ + Γ₀ - Γ₁,
//   r_k = -C e_k + D_r n_k - C ξ_k,  D_r = I + C E - C Γ₁,
// so at stationarity (e_k = 0)
//   E[r rᵀ] = σ² R₁,  R₁ = D_r D_rᵀ + C Ξ₁ Cᵀ,  Φ Ξ₁ Φᵀ - Ξ₁ + B_ξ B_ξᵀ = 0   (lyapunov.h),
//   E‖r‖² = σ² ρ(h),  ρ = trace R₁   ⇒   σ̂² = mean ‖r_k‖² / ρ.
// As h → 0, Ξ₁ → h Σ₁ (Σ₁ of noise_floor.h at σ = 1): ρ → trace((I+CE)(I+CE)ᵀ) + O(h).
// The trace, not the whitened rᵀ R₁⁻¹ r: (I + C E) C D = 0, so along the outputs the unknown
// input reaches R₁ is only O(h) and the residual there is mostly the intersample error of the
// linear-y flow; whitening would weigh exactly those directions most.
// Assumptions: the same σ on every output (as noise_sigma); with σ_j per output σ̂² is their
// mix weighted by R₁'s columns (paper example: (I + C E) = [0 1; 0 2], σ̂ is y_2's σ); white,
// stationary over the window; x(0) in the box (else the gate below is no bound). The
// intersample error of the flow is no noise but is counted as such: it is σ̂'s floor.
//
// "Transient over" (the gate). x(0) in the box puts e_k in the hull of the C-UIO's vertex
// trajectories e^{N t} e_vi(0) (Theorem 3 without jumps) and ‖C e‖² is convex, so
//   ‖C e_k‖² ≤ b_k² = max_i ‖C e^{N t_k} e_vi(0)‖².
// By the triangle inequality for weighted RMS, with S_k, B_k EWMAs of ‖r‖² and b² over the
// samples before k, the noise part of the residual has mean square ≥ ℓ_k = (√S_k - √B_k)₊².
// Sample k is used when b_k² ≤ δ ℓ_k, δ = 0.01: the transient's share of ‖r_k‖² is then
// ≤ 1 % of the noise's, so it biases σ̂² by ≤ 1 % (σ̂ by ≤ 0.5 %), whatever σ is. (S_k leaves
// r_k out, so a large r_k cannot open the gate for itself.) The EWMAs' time constant is
// T_g = 1/(4|α(N)|): b² decays like e^{2α t}, and B then stays within 2 b² (B = b²/(1 - 2|α|T_g));
// a longer T_g lets B lag far behind b² (paper example, T_g = 1 s: valid 0.8-1.9 s later).
// Not the supervisor's max_i V_i: its vertices jump with the R-UIO (resets make them smaller
// than the C-UIO's error), and V = eᵀPe weighs directions C does not see.
//
// The estimate. s_k = ‖r_k‖² / ρ(h̄) on the used samples (h̄ the 1 s EWMA of the period);
// v ← v + α (s - v) with α = max(1/count, 1 - e^{-h/T_w}): the running mean of the first
// T_w/h samples, then an EWMA of time constant T_w = noise_sigma_window.
// Outliers and bursts. One bad y is no single bad r: the C-UIO spreads it over its impulse
// response C Φ^j B_ξ, which decays like e^{α(N) t}. So once valid, a sample with s > 16 ℓ is
// an outlier, ℓ the robust level: the median of s over the gate-open samples of the last T_w
// seconds (outliers included, so a real rise of σ moves it), divided by the median of χ²₁
// (0.455: the smallest median/mean ratio of s, so ℓ ≥ σ² for Gaussian noise). Each outlier
// (re)starts a hold-off of 4/|α(N)| seconds (the tail then below e^{-4} of the last outlier):
// a burst and the long tail it leaves are held as a whole. The median's breakdown point is
// 50 %: σ̂ holds while the burst with its tail above ℓ fills less than half the window's
// samples (measured, paper example, σ = 0.05, 100 Hz, T_w = 30 s, burst at 20 s with 12 s of
// gate-open samples before it: y + 1e6 for 0.5 s / 1 s / 2 s: σ̂ within 2.3 / 5.8 / 44 %;
// y + 1e3 up to 5 s: within 2 %; doc/noise.md). A persistent rise of σ by more than 4× is
// outliers until it fills half the window, then taken in at the EWMA's pace. For Gaussian
// noise s > 16 ℓ ≥ 16 σ² has probability ≤ P(χ²₁ > 35) ≈ 3e-9 (one degree of freedom): no
// bias, hardly ever a hold-off. The median is refreshed every T_w/64 (a copy and nth_element
// of the window's samples: at 1 kHz, T_w = 30 s, 30000 values twice a second).
// σ̂ = √v, valid after kNoiseMinSamples = 50 used samples: relative std ≤ 1/√(2·50) = 10 %
// (one degree of freedom), ample for the floor, which needs σ only to a factor ~3 (the
// results are flat for κ ∈ [1e-3, 10], doc/noise.md); the estimate then keeps converging, to
// a relative std ≈ √(h / (4 T_w)) in steady state (one degree of freedom; 0.9 % at 100 Hz,
// T_w = 30 s). Before that sigma() is 0 and valid() false. On a restart the vertex
// trajectories start again from the box (the gate closes until the new transient is over);
// the estimate is kept: σ belongs to the sensor, not to the run.
#include <deque>
#include <utility>
#include <vector>

#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/runtime/sampled_noise.h"

namespace reset_uio {

constexpr double kDefaultNoiseSigmaWindow = 30.0;  // s, T_w of the estimate's EWMA
constexpr long kNoiseMinSamples = 50;               // used samples before σ̂ is valid
constexpr double kNoiseGateDelta = 0.01;           // δ: transient share of ‖r‖² allowed
constexpr double kNoiseOutlier = 16.0;              // s > kNoiseOutlier · v is an outlier

// T_g of the gate's EWMAs S, B: 1 / (4 |α|), α = errorDecayRate (max Re λ(N), or ln ρ(N) / h₀
// for a discrete design; 1 s if the error does not decay).
double noiseGateWindow(const ObserverConfig& config);

// R₁ = E[r rᵀ] / σ² of the sampled C-UIO at period h (above): residualCovariance, sampled_noise.h.

class NoiseEstimator {
 public:
  // Error(kConfig, "noise_sigma_window") unless finite > 0; Error(kConfig, "noise_sigma")
  // when I + C E = 0 (see residualCovariance).
  NoiseEstimator(const ObserverConfig& config, double window = kDefaultNoiseSigmaWindow);

  // The C-UIO's vertex errors e_vi (columns, as initialVertexErrors()) at a (re)start.
  void restart(const Matrix& vertex_errors);
  // One sample dt seconds after the last: r (the C-UIO's y - C x̂) is used if the transient
  // is over, judged by the C-UIO's vertex errors at this sample, e^{N (t_k - t_0)} e_vi(0)
  // (SampledEstimator::baselineVertices(): the estimator flows them, this class does not keep
  // a second copy). Never throws: a bad dt, r (size, NaN) or vertex set, or no restart() yet,
  // skips the sample; returns whether r was used.
  bool add(double dt, const Vector& residual, const Matrix& vertex_errors);

  bool valid() const { return used_ >= kNoiseMinSamples; }
  double sigma() const;                     // σ̂ (units of y); 0 until valid
  bool transientOver() const { return gate_open_; }  // the gate at the last sample
  long samplesUsed() const { return used_; }
  long outliers() const { return outliers_; }         // samples dropped as outliers
  double transientBound() const { return b2_; }       // b_k² (units of y²)
  double window() const { return window_; }

 private:
  double gain();                            // ρ(h̄) at the period cache's h̄ (sampled_noise.h)
  double outputBound(const Matrix& vertex_errors);  // b² = max_i ‖C e_vi‖²
  // The outlier level: the median of s over the last T_w (this sample's s in), / the median
  // of χ²₁; v until the window holds kNoiseMinSamples samples.
  double robustLevel(double dt, double s);

  ObserverConfig config_;
  double window_, gate_window_, hold_time_;
  Matrix cv_;
  bool started_ = false, gate_open_ = false;
  long used_ = 0, gate_count_ = 0, outliers_ = 0;
  double v_ = 0.0, S_ = 0.0, B_ = 0.0, b2_ = 0.0, hold_left_ = 0.0;
  double rho_ = 0.0;                        // ρ at the period the cache took it at
  SamplePeriodCache period_;
  double clock_ = 0.0;                      // s of samples seen (the window's time axis)
  std::deque<std::pair<double, double>> recent_;  // (clock, s) of the gate-open samples in T_w
  std::vector<double> sorted_;              // scratch of the median
  double median_ = 0.0, median_at_ = -1.0;  // the median of s, and the clock it was taken at
};

}  // namespace reset_uio
