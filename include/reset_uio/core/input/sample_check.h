#pragma once
// One sample, why one is refused, and the one check every consumer of samples runs: the
// estimator (SampledEstimator::process), the Kalman baselines (SampleFilter::step) and the
// node's u messages. A refused sample leaves its consumer untouched: a reason and a
// human-readable detail, never a throw.
#include <limits>
#include <optional>
#include <string>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

// One measurement: y(t) and the known input u held over [t_{k-1}, t_k] (ZOH). u may be
// empty when B = 0 (or q = 0); it is unused on a sample that (re)initialises.
struct Sample {
  double t = 0.0;
  Vector u, y;
};

enum class SampleStatus { kInitialized, kFlowed, kReset, kRejected };

// Why a sample was rejected, or (kGap, kOffRate) why it restarted the observer.
enum class RejectReason {
  kNone,
  kOutputSize,        // y.size() != p
  kOutputNonFinite,   // NaN/Inf in y
  kOutputTooLarge,    // an entry of y beyond max_abs_value (value_bound.h)
  kInputSize,         // u.size() != q
  kInputNonFinite,    // NaN/Inf in u
  kInputTooLarge,     // an entry of u beyond max_abs_value (value_bound.h)
  kInputMissing,      // B ≠ 0 and no u held over the interval (the caller's HeldInput)
  kInputStampNotIncreasing,  // a u stamp not after the newest held one (set by the caller:
                             // HeldInput::push refused it)
  kSourceMissing,     // a standard-message source gave no value: a field absent from its
                      // message, or no sample at the y stamp (set by the caller: input_sources.h)
  kOrientationInvalid,  // a source's orientation is none: a zero/near-zero quaternion, or an Imu
                        // without one (REP 145) (set by the caller: message_fields.h)
  kJointStateMalformed, // a JointState naming a joint twice, or an array neither empty nor one
                        // entry per name (set by the caller: message_fields.h)
  kStampNonFinite,    // t is NaN/Inf
  kStampNotIncreasing,// t ≤ the last accepted t
  kStampInFuture,     // t too far ahead of the caller's clock (set by the caller)
  kGap,               // t - t_{k-1} > max_gap: restarted at this sample (not a rejection)
  kOffRate,           // a discrete design's period outside its certified interval (beyond rounding):
                      // restarted at this sample, the detail naming both rates (sampled_estimator.h)
  kNumerical          // the estimate would turn non-finite: restarted at the next sample
};
constexpr int kRejectReasonCount = static_cast<int>(RejectReason::kNumerical) + 1;
const char* toString(RejectReason reason);  // snake_case: "output_size", "gap", ...

struct SampleRejection {
  RejectReason reason = RejectReason::kNone;
  std::string detail;  // human-readable ("y has 3 entries, expected 2")
};

// What a sample must satisfy. checkSample tests, in this order: the stamp is finite; y has
// p entries, finite, within y_bound; the stamp is after `after`; then u by `input`.
struct SampleRules {
  static constexpr double kNoBound = std::numeric_limits<double>::infinity();
  enum class Input {
    kUnchecked,  // u unused (a sample that (re)starts the consumer)
    kHeld,       // the u held over the interval: empty stands for 0 unless input_needed
                 // (B ≠ 0: kInputMissing); else q entries, finite, within u_bound
    kMessage     // a u message on its own: q entries, finite, within u_bound
  };
  long p = -1;                   // < 0: no y to check (a u message)
  double y_bound = kNoBound;     // |y_i| ≤ it (value_bound.h's run-time bound)
  std::optional<double> after;   // the last accepted stamp, if any
  Input input = Input::kUnchecked;
  long q = 0;
  bool input_needed = true;      // kHeld: B ≠ 0
  double u_bound = kNoBound;
  bool bound_auto = false;       // the bounds are max_abs_value's auto rule (said in the detail)

  // A u message on its own (the node's u topics): a finite stamp, q finite entries.
  static SampleRules inputMessage(long q) {
    SampleRules r;
    r.input = Input::kMessage;
    r.q = q;
    return r;
  }
};

// The first rule `sample` breaks, or nothing.
std::optional<SampleRejection> checkSample(const Sample& sample, const SampleRules& rules);

// A consumer's step (EstimatorStep, FilterStep: reason and detail members) for a rejection.
template <class Step>
Step rejectedStep(SampleRejection rejection) {
  Step step;
  step.reason = rejection.reason;
  step.detail = std::move(rejection.detail);
  return step;
}

// "what has N entries, expected M": the size message of every sample and prior check.
std::string sizeDetail(const char* what, long got, long expected);

}  // namespace reset_uio
