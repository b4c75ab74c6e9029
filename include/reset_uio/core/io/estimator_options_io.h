#pragma once
// The run-time options of SampledEstimator read from YAML: the same keys the ROS node takes
// as private params (config/paper_example_node.yaml) and `ruio_design replay --params` reads:
//   x_hat0: from_output | [..]         x̂(0) from the first y (default) or n numbers
//   slab_k: 3                          from_output: the slab |C x - y(0)| ≤ slab_k · noise_sigma
//   initial_state_box: {lower: [..], upper: [..]}   the box of x(0), n entries each (required)
//   reset_law: 1..4   epsilon: 0.005   enable_reset: true   rearm_on_fresh_entry: false
//   max_gap: 1.0                       seconds; a longer gap between y samples reinitialises
//   noise_sigma: 0      std of the white noise on each y (units of y; 0 = none declared), or
//                       auto: estimated online from the C-UIO's residual (noise_estimate.h)
//   noise_sigma_auto: false   the same switch as a bool (dynamic_reconfigure; true wins)
//   noise_sigma_window: 30    seconds, the time constant of the estimate (auto only)
//   reset_floor: auto   V_floor: auto = reset_floor_kappa · trace(P Σ) (noise_floor.h), or V >= 0
//   reset_floor_kappa: 1.0   min_reset_interval: 0   seconds between resets (0 = the paper)
//   max_abs_value: auto   |y|, |u|, |x̂(0)|, |box| beyond it are refused (value_bound.h), or a number > 0
//   interval_noise_k: 4   k of the certified interval's noise term k σ √Σ_jj (interval_inflation.h), >= 0
// Every error names the key (Error kConfig/kSize/kNonFinite).
#include <yaml-cpp/yaml.h>

#include <string>

#include "reset_uio/core/runtime/sampled_estimator.h"

namespace reset_uio {

// path: the key prefix used in error messages ("" for the root, "~" for private params).
// Without x_hat0 the mode is from_output (user plants); the paper's files give x_hat0: [0, 0, 0].
EstimatorOptions parseEstimatorOptions(const YAML::Node& root, int n, const std::string& path);

// The key `key` of `node` as x̂(0): the string from_output, or a list of n numbers (stored in
// *x_hat0); `fallback` when absent. Error(kConfig/kSize/kNonFinite) naming path/key.
InitialEstimate readInitialEstimate(const YAML::Node& node, const std::string& key, const std::string& path,
                                    long n, Vector* x_hat0, InitialEstimate fallback);

}  // namespace reset_uio
