#pragma once
// The R-UIO run on a stream of samples, as the ROS node and `ruio_design replay` both run
// it (one copy of the maths): the hybrid observer (R-Obs) with vertex-trajectory reset
// supervision (Theorems 2-3) beside the C-UIO baseline (C-Obs) on the same samples.
// Per accepted sample k at t_k (seconds, any clock that only moves forward):
//   flow both observers over [t_{k-1}, t_k] (u held, y linear between samples) and the
//   vertex errors e_vi' = N e_vi; the reset instant t_j where (lyap-trm2) first holds is
//   located inside the interval (VertexSupervisor::flowToEvent, as the offline simulator
//   does), where the observer and all vertices jump together (e⁺ = H e, y(t_j) on the
//   line between the samples), then the flow goes on to t_k.
// A discrete design (domain: discrete) flows only over the periods it is certified for: a
// sample more than kOffRateSlack beyond h₀(1 ± sample_jitter) after the last restarts the
// observers at it (RejectReason::kOffRate, like a gap), the detail naming the design's rate and
// the sample's, so a stream at another rate is refused sample by sample, never run uncertified.
// The first sample (and the first after reinitialize() or a gap > max_gap) only starts
// the observers at x̂(0) and the vertices at e_vi(0) = x̂(0) - v_i: over the box corners
// with x̂(0) given, or, with x_hat0_mode from_output, x̂(0) and the v_i from that sample's
// y (output_initialization.h: the box cut by |C x - y| ≤ slab_k · noise_sigma; with
// noise_sigma_auto slab_k · σ̂, and the whole box while σ̂ is not yet valid: σ unknown is no σ = 0).
// Bad samples are rejected with a reason and leave the state untouched: never a throw,
// never a non-finite estimate (every path that sets x̂ checks it, the restart too), never
// an entry beyond the plausibility bound max_abs_value (value_bound.h).
// With noise_sigma_auto, σ of the auto floor is estimated online from the C-UIO's residual
// y - C x̂ once the transient is over (noise_estimate.h); the floor is 0 until the estimate
// is valid and then follows it (re-resolved at most every kNoiseFloorUpdatePeriod).
// The certified interval (hull_interval.h) per accepted sample: x ∈ x̂ - conv{e_vi}, exact
// on the continuous path, widened by what sampling and noise add (interval_inflation.h):
// the R-UIO's from the supervisor's jumping vertices, the C-UIO's from the same initial
// vertices flowed without jumps (baselineVertices()); doc/interval.md.
#include <optional>
#include <string>
#include <vector>

#include "reset_uio/core/observer/hull_interval.h"
#include "reset_uio/core/runtime/interval_inflation.h"
#include "reset_uio/core/runtime/noise_estimate.h"
#include "reset_uio/core/runtime/noise_floor.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/observer/output_initialization.h"
#include "reset_uio/core/observer/reset_event.h"
#include "reset_uio/core/observer/reset_observer.h"
#include "reset_uio/core/input/sample_check.h"
#include "reset_uio/core/observer/vertex_supervisor.h"

namespace reset_uio {

constexpr double kDefaultMaxGap = 1.0;  // seconds between samples before a restart
// Relative: a discrete design's period tolerance beyond its certified jitter, the stamps'
// rounding only (nanosecond stamps of a 100 Hz stream: 1e-7); real stamps need sample_jitter.
constexpr double kOffRateSlack = 1e-6;
constexpr double kNoiseFloorUpdatePeriod = 1.0;  // s between floor updates from σ̂ (auto)

struct EstimatorOptions {
  Vector x_hat0;                  // x̂(0); empty = 0 (unused when from_output)
  // given: x̂(0) = x_hat0 and the box corners; from_output: from each start's y
  InitialEstimate x_hat0_mode = InitialEstimate::kGiven;
  double slab_k = kDefaultSlabK;  // from_output: the slab |C x - y(0)| ≤ slab_k · σ (noiseSigmaInUse)
  Vector box_lower, box_upper;    // the known box of x(0) (Assumption 1), n entries each
  SupervisorOptions supervisor;   // its v_floor is set by SampledEstimator from the three below
  double max_gap = kDefaultMaxGap;  // seconds; a longer gap between samples reinitialises
  double noise_sigma = 0.0;       // std of the white noise on each y (units of y); 0 = none declared
  bool noise_sigma_auto = false;  // σ estimated online (noise_estimate.h); noise_sigma is then unused
  double noise_sigma_window = kDefaultNoiseSigmaWindow;  // s, T_w of the estimate (auto only)
  std::optional<double> reset_floor;  // V_floor; empty = auto: κ trace(P Σ) (noise_floor.h); 0 = off
  double reset_floor_kappa = kDefaultResetFloorKappa;  // κ of the auto floor
  std::optional<double> max_abs_value;  // |y|, |u|, |x̂(0)|, |box| ≤ it; empty = auto (value_bound.h)
  double interval_noise_k = kDefaultIntervalNoiseK;  // k of the interval's noise term k σ √Σ_jj; 0 = off
  void validate(int n) const;     // Error(kConfig/kSize/kNonFinite) naming the option
};

// Sample, SampleStatus and RejectReason: sample_check.h (one check for every consumer).

struct EstimatorStep {
  SampleStatus status = SampleStatus::kRejected;
  RejectReason reason = RejectReason::kNone;
  std::string detail;               // human-readable reason ("y has 3 entries, expected 2")
  double dt = 0.0;                  // seconds flowed (0 on (re)initialisation)
  SupervisorDecision decision;      // the law and (lyap-trm2) at t_k
  std::vector<ResetRecord> resets;  // the jumps inside (t_{k-1}, t_k], in order (usually 0 or 1)
  std::vector<Matrix> vertices_before;  // e_vi(t_j^-) as columns, per jump
  int suppressed_by_floor = 0;      // onsets of resets blocked only by the floor in this interval
};

class SampledEstimator {
 public:
  SampledEstimator(const ObserverConfig& config, const EstimatorOptions& options);

  EstimatorStep process(const Sample& sample);
  // The next accepted sample restarts the observers and the vertex set (reset count 0),
  // with a new x̂(0) and/or box where given (non-empty); validated, Error(kConfig) if bad
  // (naming x_hat0 or initial_state_box/lower, /upper beyond max_abs_value too).
  // A given x̂(0) also sets x_hat0_mode to given; without one the mode is kept.
  void reinitialize(const Vector& x_hat0 = Vector(), const Vector& box_lower = Vector(),
                    const Vector& box_upper = Vector());
  // Every change of the options goes through here (reinitialize and the setters below, the
  // node's dynamic_reconfigure and ~reinitialize): `next` is validated whole, the values
  // derived from it included (M of value_bound.h, from_output's work limit, the noise
  // estimate it needs, the resolved V_floor, e.g. κ trace(P Σ) overflowing to inf), before
  // anything is committed. A refused change throws Error naming the option, or "reset_floor"
  // with the derived value and what it came from, and leaves the estimator exactly as it
  // was. next.supervisor.v_floor is not used (the floor is derived). noise_sigma_auto on
  // starts a fresh estimate (the floor 0 until it is valid), a new noise_sigma_window too;
  // x̂(0), the box and x_hat0_mode are used from the next (re)start, the rest from the next sample.
  void setOptions(const EstimatorOptions& next);
  void setSupervisorOptions(const SupervisorOptions& options);  // setOptions with these
  // noise_sigma, reset_floor (empty = auto) and κ as in EstimatorOptions (setOptions).
  void setNoiseOptions(double noise_sigma, std::optional<double> reset_floor, double kappa);
  // noise_sigma_auto on or off (setOptions). Error(kConfig, "noise_sigma") if the design's
  // residual has no direct noise.
  void setNoiseSigmaAuto(bool on);
  double resetFloor() const { return options_.supervisor.v_floor; }  // V_floor in force
  double maxAbsValue() const { return max_abs_value_; }  // M of value_bound.h (resolved)
  // The online σ̂ (auto): 0 until valid and whenever auto is off.
  double noiseSigmaEstimate() const { return noise_ ? noise_->sigma() : 0.0; }
  bool noiseSigmaEstimateValid() const { return noise_ && noise_->valid(); }
  // σ the auto floor uses: σ̂ with auto (0 until valid), else noise_sigma.
  double noiseSigmaInUse() const {
    return options_.noise_sigma_auto ? noiseSigmaEstimate() : options_.noise_sigma;
  }
  const NoiseEstimator* noiseEstimator() const { return noise_ ? &*noise_ : nullptr; }
  int suppressedByFloor() const { return supervisor_.suppressedByFloor(); }  // since the (re)start

  bool initialized() const { return initialized_; }
  bool needsInput() const;               // B ≠ 0: u is required to flow
  double lastTime() const { return t_last_; }  // t_k of the last accepted sample
  double timeSinceStart() const { return supervisor_.time(); }  // t - t_0 (seconds)
  double startTime() const { return t_start_; }   // t_0 of the last (re)initialisation
  double lastResetTime() const { return t_last_reset_; }        // NaN before the first
  const Vector& estimate() const { return x_hat_; }             // x̂(t_k) of the R-UIO
  const Vector& baselineEstimate() const { return x_hat_baseline_; }  // x̂(t_k), C-UIO
  const VertexSupervisor& supervisor() const { return supervisor_; }
  const InitialVertexSet& initialSet() const { return initial_set_; }  // of the last (re)start
  const SupervisorDecision& lastDecision() const { return decision_; }
  // The certified interval at t_k (x_lower ≤ x ≤ x_upper): the vertex hull widened entry-wise
  // by the sampling bound and the noise bound (interval_inflation.h). Before the first
  // sample (and after a numerical failure, until the restart), the box. Never throws, finite.
  StateInterval interval() const;          // R-UIO: the supervisor's (jumping) vertices
  StateInterval baselineInterval() const;  // C-UIO: baselineVertices()
  StateInterval hull() const;              // the bare hulls x̂ - conv{e_vi} (exact on the
  StateInterval baselineHull() const;      // continuous path only)
  // The C-UIO's vertex errors e^{N (t_k - t_0)} e_vi(0), as columns (the initial set's).
  const Matrix& baselineVertices() const { return baseline_vertices_; }
  // Bounds on |ζ|, the x̂ error the sampling adds (n entries, units of x), R-UIO and C-UIO.
  Vector samplingErrorBound() const { return sampling_.reset(); }
  Vector baselineSamplingErrorBound() const { return sampling_.baseline(); }
  // The same with the median step bound (interval_inflation.h, kRobustSteps): for the
  // residual detector, where a jump of y is a fault to see, not curvature to allow.
  Vector residualSamplingErrorBound() const { return sampling_.residualReset(); }
  // k σ √Σ_jj with k = interval_noise_k, σ = noiseSigmaInUse() (0 without noise), both observers.
  Vector noiseErrorBound() const { return noise_term_.bound(noiseSigmaInUse(), options_.interval_noise_k); }
  const SamplingErrorBound& samplingBound() const { return sampling_; }
  const EstimatorOptions& options() const { return options_; }
  const ObserverConfig& config() const { return config_; }
  int n() const { return config_.plant.n(); }
  int p() const { return config_.plant.p(); }
  int q() const { return config_.plant.q(); }

 private:
  // What `sample` must satisfy (sample_check.h): y always; u when it flows (not at a start or
  // after a gap); the bounds runTimeBound(M, auto, the last accepted y / u).
  SampleRules rules(const Sample& sample) const;
  EstimatorStep start(const Sample& sample, RejectReason why);  // detail: initial_set_.note
  void checkStart(const EstimatorOptions& options) const;        // from_output's work limit
  std::string offRate(double h) const;  // why h is off a discrete design's periods ("" when on)
  double checkMagnitudes(const EstimatorOptions& options) const; // M; x̂(0), box within it
  EstimatorStep advance(const Sample& sample, const Vector& u);
  // What setOptions derives from `next` before it commits anything (throws Error if refused).
  struct Derived {
    double max_abs_value = 0.0, v_floor = 0.0, unit_floor = 0.0;
    std::optional<NoiseEstimator> fresh_noise;  // a new estimate to take (auto turned on)
  };
  Derived derive(const EstimatorOptions& next) const;
  void commit(const EstimatorOptions& next, Derived derived);  // never throws
  // V_floor `options` ask for, with σ̂ from `noise` (auto) and trace(P Σ₁) = unit_floor
  double resolveFloor(const EstimatorOptions& options, const NoiseEstimator* noise, double unit_floor) const;
  void updateNoiseEstimate(double dt, const Vector& y);        // after an accepted flow
  StateInterval bareHull(const Vector& x_hat, const Matrix& vertices) const;  // the box before a start
  StateInterval widened(const Vector& x_hat, const Matrix& vertices, const Vector& sampling) const;

  ObserverConfig config_;
  EstimatorOptions options_;
  ResetObserver observer_, baseline_;
  VertexSupervisor supervisor_;
  SupervisorDecision decision_;
  InitialVertexSet initial_set_;
  bool initialized_ = false, restart_pending_ = true;
  double t_last_ = 0.0, t_start_ = 0.0, t_last_reset_;
  Vector y_last_, u_last_, x_hat_, x_hat_baseline_;
  double max_abs_value_ = 0.0;            // M (value_bound.h) for the options in force
  std::optional<NoiseEstimator> noise_;   // with noise_sigma_auto
  double unit_floor_ = 0.0;               // trace(P Σ) at σ = 1: V_floor = κ σ̂² unit_floor_
  double t_floor_update_ = 0.0;
  bool floor_from_estimate_ = false;      // v_floor was set from σ̂ (at t_floor_update_)
  ObserverFlow vertex_flow_;              // of N: the C-UIO's vertices, in the design's domain
  Matrix baseline_vertices_, vertex_work_;
  SamplingErrorBound sampling_;
  NoiseIntervalTerm noise_term_;
  Vector y_before_;                       // y_{k-2} for the second difference (empty: none)
  double dt_last_ = 0.0;                  // t_{k-1} - t_{k-2}
};

}  // namespace reset_uio
