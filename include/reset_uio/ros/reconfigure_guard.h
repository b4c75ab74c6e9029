#pragma once
// dynamic_reconfigure without silent clamping or NaN: cfg/ResetUIO.cfg declares no ranges
// (the server would clamp an out-of-range value before the node sees it), the core's own
// checks decide (resetLawFromInt, SupervisorOptions::validate, EstimatorOptions::validate),
// and a field they refuse keeps the value the node runs with. The server publishes the
// config the callback leaves (~parameter_updates, the param server), so the effective
// config goes back to the client. ROS-free apart from the generated ResetUIOConfig.
#include <string>
#include <vector>

#include "reset_uio/ResetUIOConfig.h"
#include "reset_uio/core/runtime/sampled_estimator.h"

namespace reset_uio::ros_io {

// The reconfigurable values the estimator runs with (publish_baseline is the node's).
ResetUIOConfig effectiveConfig(const SampledEstimator& est, bool publish_baseline);

// Applies `requested` to `est`; each field the core refuses is put back to its effective
// value in `requested`, and named in the returned messages ("epsilon = nan refused: must
// lie in (0, 1) ..."). Empty: everything applied. Never throws.
std::vector<std::string> applyReconfigure(ResetUIOConfig& requested, SampledEstimator& est);

}  // namespace reset_uio::ros_io
