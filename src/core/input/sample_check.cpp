#include "reset_uio/core/input/sample_check.h"

#include <cmath>
#include <sstream>

#include "reset_uio/core/input/value_bound.h"

namespace reset_uio {

namespace {

std::optional<SampleRejection> refuse(RejectReason reason, std::string detail) {
  return SampleRejection{reason, std::move(detail)};
}

// `reason` naming the first entry of v (y or u) beyond bound, or nothing.
std::optional<SampleRejection> beyond(const Vector& v, const char* what, double bound, bool automatic,
                                      RejectReason reason) {
  const long i = firstBeyond(v, bound);
  if (i < 0) return std::nullopt;
  std::ostringstream out;
  out << what << "[" << i << "] = " << v(i) << " is beyond max_abs_value = " << bound
      << (automatic ? " (auto: 1e6 x the box's scale or the last accepted sample's)" : "");
  return refuse(reason, out.str());
}

std::optional<SampleRejection> checkInput(const Vector& u, const SampleRules& r) {
  if (r.input == SampleRules::Input::kUnchecked) return std::nullopt;
  if (u.size() == 0 && r.input == SampleRules::Input::kHeld) {
    if (r.input_needed) return refuse(RejectReason::kInputMissing, "no u held over the interval (B != 0)");
    return std::nullopt;  // u = 0
  }
  if (u.size() != r.q) return refuse(RejectReason::kInputSize, sizeDetail("u", u.size(), r.q));
  if (!u.allFinite()) return refuse(RejectReason::kInputNonFinite, "u has NaN/Inf");
  return beyond(u, "u", r.u_bound, r.bound_auto, RejectReason::kInputTooLarge);
}

}  // namespace

const char* toString(RejectReason reason) {
  switch (reason) {
    case RejectReason::kNone: return "none";
    case RejectReason::kOutputSize: return "output_size";
    case RejectReason::kOutputNonFinite: return "output_non_finite";
    case RejectReason::kOutputTooLarge: return "output_too_large";
    case RejectReason::kInputSize: return "input_size";
    case RejectReason::kInputNonFinite: return "input_non_finite";
    case RejectReason::kInputTooLarge: return "input_too_large";
    case RejectReason::kInputMissing: return "input_missing";
    case RejectReason::kInputStampNotIncreasing: return "input_stamp_not_increasing";
    case RejectReason::kSourceMissing: return "source_missing";
    case RejectReason::kOrientationInvalid: return "orientation_invalid";
    case RejectReason::kJointStateMalformed: return "joint_state_malformed";
    case RejectReason::kStampNonFinite: return "stamp_non_finite";
    case RejectReason::kStampNotIncreasing: return "stamp_not_increasing";
    case RejectReason::kStampInFuture: return "stamp_in_future";
    case RejectReason::kGap: return "gap";
    case RejectReason::kOffRate: return "off_rate";
    case RejectReason::kNumerical: return "numerical";
  }
  return "unknown";
}

std::string sizeDetail(const char* what, long got, long expected) {
  std::ostringstream out;
  out << what << " has " << got << " entries, expected " << expected;
  return out.str();
}

std::optional<SampleRejection> checkSample(const Sample& sample, const SampleRules& r) {
  if (!std::isfinite(sample.t)) return refuse(RejectReason::kStampNonFinite, "stamp is not finite");
  if (r.p >= 0) {
    if (sample.y.size() != r.p) return refuse(RejectReason::kOutputSize, sizeDetail("y", sample.y.size(), r.p));
    if (!sample.y.allFinite()) return refuse(RejectReason::kOutputNonFinite, "y has NaN/Inf");
    if (auto big = beyond(sample.y, "y", r.y_bound, r.bound_auto, RejectReason::kOutputTooLarge)) return big;
  }
  if (r.after && sample.t <= *r.after) {
    std::ostringstream out;
    out << "stamp " << sample.t << " s is not after the last accepted " << *r.after << " s";
    return refuse(RejectReason::kStampNotIncreasing, out.str());
  }
  return checkInput(sample.u, r);
}

}  // namespace reset_uio
