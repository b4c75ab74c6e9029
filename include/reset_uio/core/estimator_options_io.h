#pragma once
// The run-time options of SampledEstimator read from YAML: the same keys the ROS node takes
// as private params (config/paper_example_node.yaml) and `ruio_design replay --params` reads:
//   x_hat0: [..]                       x̂(0), n entries (default 0)
//   initial_state_box: {lower: [..], upper: [..]}   the box of x(0), n entries each (required)
//   reset_law: 1..4   epsilon: 0.005   enable_reset: true   rearm_on_fresh_entry: false
//   max_gap: 1.0                       seconds; a longer gap between y samples reinitialises
//   noise_sigma: 0      std of the white noise on each y (units of y; 0 = none declared), or
//                       auto: estimated online from the C-UIO's residual (noise_estimate.h)
//   noise_sigma_auto: false   the same switch as a bool (dynamic_reconfigure; true wins)
//   noise_sigma_window: 30    seconds, the time constant of the estimate (auto only)
//   reset_floor: auto   V_floor: auto = reset_floor_kappa · trace(P Σ) (noise_floor.h), or V >= 0
//   reset_floor_kappa: 1.0   min_reset_interval: 0   seconds between resets (0 = the paper)
// Every error names the key (Error kConfig/kSize/kNonFinite).
#include <yaml-cpp/yaml.h>

#include <string>

#include "reset_uio/core/sampled_estimator.h"

namespace reset_uio {

// path: the key prefix used in error messages ("" for the root, "~" for private params).
EstimatorOptions parseEstimatorOptions(const YAML::Node& root, int n, const std::string& path);

}  // namespace reset_uio
