#pragma once
// Fault alarm from the output residual r = y - C x̂ (residual generation, Chen & Patton ch. 3).
// r is decoupled from the unknown input v: without faults and noise it is -C e, which the
// caller bounds by b (e.g. max_i ‖C e_vi‖ over the vertex hull plus a sampling term), so
// whatever exceeds b + the noise's share is a fault. b is given per sample: it is what keeps
// the detector quiet during the transient, by construction.
//
// The test. r = d + n + f: d the fault-free noise-free part (‖d‖ ≤ b), n the noise, f the
// fault's part. Per sample the alarm region is the ellipsoid {r : ‖r‖_W ≤ θ}:
//   residual_threshold τ (a number, units of y):  W = I / (b + τ)²,  θ = 1,
//                                                  i.e. ‖r‖ > b + τ exceeds;
//   residual_threshold auto (σ the declared or estimated noise std):
//     S = σ² R₁ + b² I,  W = S⁻¹,   R₁ = E[n nᵀ]/σ² of the sampled C-UIO (residualCovariance,
//     noise_estimate.h), R₁ = V diag(λ) Vᵀ, so S = V diag(σ²λ_i + b²) Vᵀ,
//     θ = b / √(σ²λ_min + b²) + √(μ_max χ²_p(1 - α)),  μ_i = σ²λ_i / (σ²λ_i + b²) ≤ 1.
//   Certified by the triangle inequality in ‖·‖_W: ‖d‖_W ≤ b √λ_max(W) (the first term) and
//   ‖n‖²_W = Σ μ_i z_i² ≤ μ_max χ²_p with z ~ N(0, I) (n ~ N(0, σ² R₁)), so without a fault
//   P(‖r‖_W > θ) ≤ α per sample, whatever d is within b.
// Why not ‖r‖ against b + σ √(λ_max(R₁) χ²_p) (the Euclidean bound): R₁ is near-singular. On
// the paper example at 100 Hz λ(R₁) = (8.0e-4, 4.92): (I + C E) = [0 1; 0 2] puts y_2's noise
// on one direction at full size and leaves the other O(h). A 0.5 bias on y_1 has a DC residual
// of 0.34, mostly along the noisy direction, where σ = 0.05 already gives a 1-σ ‖n‖ of 0.11:
// no Euclidean threshold separates them (α = 1e-6: 0.58 > 0.34). Whitened the same fault is
// ‖R₁^{-1/2} f‖ / σ = 81, almost all of it along the quiet direction. Why not the plain
// whitened rᵀ R₁⁻¹ r / σ²: the quiet direction carries what is not noise (the intersample
// error of the linear-y flow, noise_estimate.h), which the whitening multiplies by 1/√λ_min
// (35 here). S adds b² on every direction: each
// direction is weighed by its noise variance plus the square of the deterministic bound, so
// the caller's b (its sampling term) caps the weight of the quiet direction, and the test
// becomes ‖r‖ > b when σ = 0 and the whitened χ² test when b ≪ σ.
// σ = 0 declared with auto: τ_noise = 0 and the test is ‖r‖ > b (b carries the sampling term).
// σ unknown (noise_sigma auto before σ̂ is valid; the caller passes no σ): auto cannot judge,
// so the sample leaves the alarm as it is and restarts both hold timers (no alarm rises from
// an unknown σ, and none is cleared without evidence). A given τ needs no σ.
// α: residual_false_alarm_rate, the per-sample probability that the noise alone exceeds θ
// (default 1e-6: one exceedance per ~2.8 h at 100 Hz). The hold time lowers the alarm rate
// further, by an amount the residual's correlation sets (not claimed).
// R₁ and its eigen-decomposition are computed at the 1 s EWMA of the sample period and
// recomputed when it moves by > 5 % (λ(R₁) moves O(h)); no work beyond O(p²) otherwise.
//
// Hold and hysteresis (residual_hold_time T_h ≥ 0): the alarm rises at the first sample at
// which ‖r‖_W > θ has held on every sample for T_h (since the first of them), and falls at the
// first sample at which ‖r‖_W ≤ θ has held for T_h; with T_h = 0 at the first such sample.
// `since` is the t of the rise. A rejected sample leaves everything as it was.
#include <limits>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/runtime/sampled_noise.h"

namespace reset_uio {

constexpr double kDefaultResidualHoldTime = 0.1;      // s, T_h
constexpr double kDefaultResidualFalseAlarm = 1e-6;   // α per sample (auto threshold)

struct ResidualDetectorOptions {
  std::optional<double> threshold;  // τ_noise (units of y, ≥ 0); empty = auto
  double hold_time = kDefaultResidualHoldTime;        // s, ≥ 0
  double false_alarm_rate = kDefaultResidualFalseAlarm;  // α ∈ (0, 0.5], auto only
  // Error(kConfig/kNonFinite) naming residual_threshold, residual_hold_time or
  // residual_false_alarm_rate.
  void validate() const;
};

// From YAML: parseResidualDetectorOptions (io/diagnosis_options_io.h).

// max_i ‖C e_vi‖ over the vertex errors (columns, e.g. VertexSupervisor::vertices()): the
// bound on ‖C e‖ the hull gives (Theorem 3; ‖C e‖ is convex); 0 without vertices. b is this
// plus the sampling term.
double hullResidualBound(const Matrix& C, const Matrix& vertex_errors);

struct ResidualStatus {
  bool active = false;   // the alarm
  double since = std::numeric_limits<double>::quiet_NaN();  // t of the last rise; NaN before any
  long alarms = 0;       // rises since construction
  bool judged = false;   // the last sample was compared (false while σ is unknown with auto)
  double residual_norm = 0.0;  // ‖r‖ at the last sample (units of y)
  // θ as a radius along r: ‖r‖ θ / ‖r‖_W (b + τ with a number), so ‖r‖ > threshold exactly
  // when the sample exceeds; along the ellipsoid's shortest axis when r = 0; NaN if not judged.
  double threshold = std::numeric_limits<double>::quiet_NaN();
  double ratio = 0.0;    // ‖r‖_W / θ = ‖r‖ / threshold (> 1 exceeds); 0 if not judged
};

class ResidualDetector {
 public:
  // config: the design whose C-UIO gives R₁ (auto). Error(kConfig, "residual_threshold")
  // when auto is asked and the residual has no direct noise (I + C E = 0, residualCovariance);
  // the options' errors (validate).
  ResidualDetector(const ObserverConfig& config, const ResidualDetectorOptions& options);

  // One accepted sample at t (s, increasing): r (p entries), the bound b ≥ 0 on ‖d‖, and σ
  // (units of y, ≥ 0; empty while unknown). Never throws: returns false and leaves the state
  // untouched when t is not finite or not after the last sample, r has not p finite entries,
  // b or σ is not finite ≥ 0, or R₁ cannot be computed at this period (auto).
  bool update(double t, const Vector& r, double bound, std::optional<double> sigma);
  // Clears the alarm, its timers and the last sample (a new run or a clock jump); keeps the
  // alarm count and R₁.
  void restart();
  void setOptions(const ResidualDetectorOptions& options);  // validated; timers restart

  const ResidualStatus& status() const { return status_; }
  const ResidualDetectorOptions& options() const { return options_; }
  // λ(R₁) at the period in use (ascending; empty before the first period is known or with a
  // given τ): the noise model of the auto threshold, for reports.
  const Vector& covarianceEigenvalues() const { return lambda_; }

 private:
  bool refreshCovariance(double dt);  // R₁'s eigen-decomposition at the EWMA period
  // ‖r‖_W / θ of this sample; sets status_.threshold. σ known (or τ given).
  double exceedance(const Vector& r, double b, double sigma);
  void hold(double t, bool exceeds);  // the hysteresis

  ObserverConfig config_;
  ResidualDetectorOptions options_;
  ResidualStatus status_;
  double chi2_ = 0.0;                  // χ²_p(1 - α)
  Matrix V_;                           // eigenvectors of R₁ (columns)
  Vector lambda_, rotated_;            // λ(R₁); Vᵀ r (scratch)
  SamplePeriodCache period_{1.0};  // R₁'s period (a dt above 1 s is a gap, no period)
  bool started_ = false;
  double t_last_ = 0.0;
  double t_change_ = 0.0;              // first sample of the current run above / below θ
  bool above_ = false, run_ = false;   // the current run's side; whether a run is open
};

}  // namespace reset_uio
