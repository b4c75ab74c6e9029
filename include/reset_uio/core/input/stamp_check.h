#pragma once
// A receiver's check of a sample stamp t (seconds) against its own clock `now` (the node's
// ROS time), before SampledEstimator::process (the hardening of stamps; the node makes a
// rejection its step with rejectedStep<EstimatorStep>):
//   t is rejected (kStampInFuture) when t > now + max_future, also while now = 0 (ROS time
//   under /use_sim_time before the first /clock): a stamp no clock has reached is not
//   trusted, or one y stamped 1e9 s would be accepted and every later y refused as
//   stamp_not_increasing; and when t > kMaxStampSeconds, whatever max_future says, so that
//   every time derived from an accepted t (t_0 + t_j of a reset) fits ros::Time.
// Never throws.
#include <optional>

#include "reset_uio/core/input/sample_check.h"

namespace reset_uio {

// ros::Time keeps seconds in a uint32: 2^32 - 1 s. A stamp (2^32 - 1 s, 999999999 ns) is
// 4294967296.0 s as a double, which ros::Time(double) refuses with an exception.
constexpr double kMaxStampSeconds = 4294967295.0;

// The rejection (reason kStampInFuture, detail with t, now and max_future), or nothing.
std::optional<SampleRejection> checkStamp(double t, double now, double max_future);

}  // namespace reset_uio
