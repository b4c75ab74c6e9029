#pragma once
// The one sample pipeline, ROS-free: what reset_uio_node (and its nodelet), `ruio_design
// replay` and simulateSampled all run, so the four cannot drift apart:
//   u: the node's checks (size, NaN/Inf), then the held input (held_input.h: zero-order
//      hold from each stamp; a stamp that does not advance is refused);
//   y: the u/y wait (input_sync.h: a y waits for the u in force at its t_{k-1}, at most
//      sync_timeout; 0 = none), then, in arrival order, the estimator (SampledEstimator,
//      with the u held over [t_{k-1}, t_k]), then the followers on the same sample: the
//      Kalman baselines (kalman_baselines.h; mode none: none), then the fault-diagnosis
//      outputs (diagnosis_outputs.h; optional);
//   the clock going back (a looping bag): everything held flows first, on the old time
//      line, then the estimator, the held input and the wait restart;
//   the next deadline of the wait, for the caller's one-shot timer; flush() at shutdown.
// Each processed y reaches the caller twice: `estimated` right after the estimator step
// (the node publishes ~estimate there: its latency), `followed` once the followers ran.
// Clocks: stamps are the samples' own (ROS time in the node); `now` is the caller's steady
// clock (the wait's timeout). Never throws on the per-sample calls, unless a sink does.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "reset_uio/core/diagnosis/diagnosis_outputs.h"
#include "reset_uio/core/input/held_input.h"
#include "reset_uio/core/input/input_sync.h"
#include "reset_uio/core/baselines/kalman_baselines.h"
#include "reset_uio/core/runtime/sampled_estimator.h"

namespace reset_uio {

struct PipelineOptions {
  double input_history = 5.0;               // s of u kept behind the newest
  double sync_timeout = 0.0;                // steady s a y waits for its u (0: no wait)
  KalmanOptions kalman;                     // the Kalman followers (mode none: none)
  std::optional<DiagnosisOptions> diagnosis;  // the fault-diagnosis follower (empty: none)
};

// One y through the estimator (a rejected one too: step says so).
struct ProcessedSample {
  const Sample& sample;      // t, the u held over [t_{k-1}, t_k] (empty before a start), y
  const EstimatorStep& step;
  double t_prev;             // t_{k-1}: the estimator's last time before this sample
  const ReleasedOutput& release;  // how it left the u/y wait (late(), reason, waited)
};

class SamplePipeline {
 public:
  using Sink = std::function<void(const ProcessedSample&)>;

  // Errors of the estimator's, the Kalman filters' and the diagnosis options' constructors.
  SamplePipeline(const ObserverConfig& config, const EstimatorOptions& estimator,
                 const PipelineOptions& options);

  // estimated: right after the estimator step; followed: after the followers. Either may be null.
  void setSinks(Sink estimated, Sink followed);

  // The checks of a u message before it is held (checkSample's rules for a u on its own:
  // kStampNonFinite, kInputSize, kInputNonFinite, the value bound); nothing when it fits.
  std::optional<EstimatorStep> checkU(double t, const Vector& u) const;
  // Holds u(t) (checkU first) and releases the y's it makes ready; kInputStampNotIncreasing
  // when the stamp does not advance (nothing held).
  std::optional<EstimatorStep> pushU(double t, const Vector& u, double now);
  // A y stamped t arrived at `now`: into the wait, and every y then released goes through.
  void pushY(double t, const Vector& y, double now);
  // The y's whose wait timed out at `now` go through (the caller's timer).
  void poll(double now);
  // Every y held goes through now (kFlushed, late); returns how many: at shutdown.
  int flush(double now);
  // The caller's clock (ROS time) read at `clock`: when it went back by more than
  // tolerance, flush(now), then restart (the estimator re-initialises at the next y);
  // returns the clock before the jump then, nothing otherwise.
  std::optional<double> observeClock(double clock, double now, double tolerance);

  std::optional<double> nextDeadline() const { return sync_.nextDeadline(); }
  std::size_t held() const { return sync_.held(); }  // y's waiting for their u

  SampledEstimator& estimator() { return estimator_; }
  const SampledEstimator& estimator() const { return estimator_; }
  const KalmanBaselines& kalman() const { return kalman_; }
  // The diagnosis follower; null when PipelineOptions::diagnosis was empty.
  DiagnosisOutputs* diagnosis() { return diagnosis_ ? &*diagnosis_ : nullptr; }
  const DiagnosisOutputs* diagnosis() const { return diagnosis_ ? &*diagnosis_ : nullptr; }

 private:
  void processReleased();
  void process(const ReleasedOutput& released);

  SampledEstimator estimator_;
  KalmanBaselines kalman_;
  std::optional<DiagnosisOutputs> diagnosis_;
  HeldInput held_input_;
  InputSynchronizer sync_;
  std::vector<ReleasedOutput> released_;  // sync_'s output, reused
  std::optional<double> last_clock_;
  Sink estimated_, followed_;
};

}  // namespace reset_uio
