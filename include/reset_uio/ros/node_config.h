#pragma once
// Everything reset_uio_node reads from its private params, parsed from one YAML tree by
// the core loaders (parseObserverConfig, parseEstimatorOptions) plus the ROS-only keys:
// Frames (REP 105; doc/launch_frames.md), NAME the node's (nodelet's) name without the leading
// '/' (nodeFrameName: "reset_uio", "obs_a/reset_uio"), so two instances never share a frame:
//   frame_id: tf/parent_frame      header.frame_id of ~estimate and the other messages
//   max_future: 0.5                s; a y/u stamp further ahead of ROS time is rejected
//   publish_baseline: true         ~baseline_estimate (the C-UIO on the same samples)
//   kalman: false                  ~kalman_estimate, ~gdm_estimate: the Kalman baselines on
//                                  the same samples (kalman_baselines.h, doc/kalman.md)
//   kalman_q_v: 1.0                (units of v)²/s, v's random-walk intensity in the
//                                  augmented Kalman filter (kDefaultKalmanQv)
//   input_history: 5.0             s of u samples kept to pick the held u (held_input.h)
//   sync_timeout: 0.05             wall s a y waits for the u in force at its t_{k-1}
//                                  (the u/y wait of sample_pipeline.h, doc/input_sync.md); 0 = no wait
//   queue_size: {input: 1000, output: 1000}   roscpp queues of u, y (subscribers) and of
//                                  ~estimate, ~baseline_estimate, ~lyapunov, ~reset_events
//                                  (publishers): 1 s at 1 kHz, so a subscriber or the node
//                                  stalled by the scheduler loses nothing (a queue of 10
//                                  dropped samples at 1 kHz on a loaded 2-core machine)
//   tf: {enabled: false, parent_frame: odom, child_frame: NAME_estimate,
//        position_indices: [0, 1, 2]}      x̂ entries used as translation x, y, z
//   markers: {enabled: true, frame_id: NAME_error (the error space e = x̂ - x of the
//             vertex markers), indices: [0, 1, 2], history: 10.0, period: 0.1, scale: 1.0,
//             cone: {enabled: true, radius_factor: 1.5, min_radius: 0.5, segments: 64},
//             interval_box: true}   the certified interval around the tf estimate (in
//                                  tf/parent_frame, entries tf/position_indices)
//   unknown_input_filter: 0        s, time constant of v̂'s low-pass (~unknown_input_estimate)
//   residual_threshold: auto       τ_noise of the fault alarm (units of y), or auto from σ
//   residual_hold_time: 0.1        s above (below) the threshold before the alarm rises (falls)
//   residual_false_alarm_rate: 1e-6   α per sample of the auto threshold (residual_detector.h)
//   allow_unchecked_design: false  the observer sections must pass `ruio_design check`
//                                  (checkObserverDesign, design_check.h) or the node refuses
//                                  to start; true: it runs, with an ERROR diagnostic
//   y_sources, u_sources: []       y, u from standard messages (input_sources.h,
//   source_timeout: 0.05           doc/input_sources.md); absent: the Signal topics y, u
// Errors are reset_uio::Error naming the key ("~tf/position_indices").
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/diagnosis/diagnosis_outputs.h"
#include "reset_uio/core/pipeline/sample_pipeline.h"
#include "reset_uio/core/baselines/kalman_baselines.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/ros/input_sources.h"

namespace reset_uio::ros_io {

struct TfOptions {
  bool enabled = false;
  std::string parent_frame = "odom";            // REP 105: the estimate is continuous, not global
  std::string child_frame = "reset_uio_estimate";  // NAME_estimate (parseNodeConfig)
  std::vector<int> position_indices{0, 1, 2};
};

struct MarkerOptions {
  bool enabled = true;
  std::string frame_id = "reset_uio_error";  // the error-space frame: NAME_error (parseNodeConfig)
  std::vector<int> indices{0, 1, 2};   // which 2-3 error coordinates are drawn as x, y, z
  double history = 10.0;               // seconds of vertex trajectories kept
  double period = 0.1;                 // seconds between ~markers messages (ROS time)
  double scale = 1.0;                  // metres per error unit in rviz
  // The jump cone eᵀFe = 0 of (R-Obs) in the drawn coordinates (vertex_markers.h): its
  // radius is radius_factor × the largest drawn ‖e_vi‖, at least min_radius (error units).
  bool cone = true;
  double cone_radius_factor = 1.5;
  double cone_min_radius = 0.5;
  int cone_segments = 64;
  Matrix jump_F;                       // F of (R-Obs), copied from the observer design
  // ns "interval_box": [x_lower, x_upper] of the tf's position entries, in the tf's parent
  // frame, around the tf estimate (copied from TfOptions)
  bool interval_box = true;
  std::string box_frame = "odom";
  std::vector<int> box_indices{0, 1, 2};
};

struct NodeConfig {
  ObserverConfig observer;
  EstimatorOptions estimator;
  std::string frame_id = "odom";  // of the estimate messages: tf/parent_frame unless given
  double max_future = 0.5;
  double input_history = 5.0;
  double sync_timeout = kDefaultSyncTimeout;  // wall s; finite >= 0
  bool publish_baseline = true;
  KalmanOptions kalman;           // mode both with `kalman: true`, none otherwise
  DiagnosisOptions diagnosis;     // v̂'s filter, the residual detector (diagnosis_outputs.h)
  int input_queue_size = 1000;    // u, y subscribers
  int output_queue_size = 1000;   // per-sample publishers
  TfOptions tf;
  MarkerOptions markers;
  InputSourcesConfig u_sources, y_sources;  // empty: the Signal topics u, y
  bool allow_unchecked_design = false;
  std::string design_check_failures;  // failedChecks() of the observer; empty: all hold
};

// The frame name of a node: its private namespace without the leading '/' ("/obs_a/reset_uio"
// → "obs_a/reset_uio"; "/" → "reset_uio").
std::string nodeFrameName(const std::string& private_namespace);

// params: the private param tree (param_tree.h) with the keys of the files named by
// `params_file` (node params) and `observer_file` (ruio_design design's observer YAML)
// where the tree has none (withParamFiles). node_frame: nodeFrameName of the node, the
// prefix of the default tf child and marker frames. Throws reset_uio::Error naming the key.
NodeConfig parseNodeConfig(const YAML::Node& params, const std::string& node_frame = "reset_uio");

}  // namespace reset_uio::ros_io
