#include "reset_uio/ros/node_config.h"

#include <cmath>

#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/design/design_check.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/diagnosis_options_io.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/io/yaml_fields.h"
#include "reset_uio/ros/param_tree.h"

namespace reset_uio::ros_io {

namespace {

const char* kRoot = "~";

std::vector<int> readIndices(const YAML::Node& node, const std::string& key,
                             const std::string& path, int n, std::vector<int> fallback) {
  if (!node[key]) return fallback;
  std::vector<int> indices;
  for (double value : readDoubleList(node, key, path)) {
    if (value != std::floor(value) || value < 0 || value >= n)
      throw Error(ErrorKind::kConfig, path + "/" + key,
                  "entries must be state indices 0.." + std::to_string(n - 1));
    indices.push_back(static_cast<int>(value));
  }
  if (indices.empty() || indices.size() > 3)
    throw Error(ErrorKind::kConfig, path + "/" + key, "expected 1 to 3 state indices");
  return indices;
}

int readQueueSize(const YAML::Node& node, const std::string& key, const std::string& path,
                  int fallback) {
  const int value = readInt(node, key, path, fallback);
  // 0 would be roscpp's "unbounded": a stalled subscriber would grow the node without limit.
  if (value < 1 || value > 1000000)
    throw Error(ErrorKind::kConfig, path + "/" + key, "must be an integer in 1..1000000");
  return value;
}

// The observer.yaml sections only, so node-only keys never reach the core loader.
YAML::Node observerSections(const YAML::Node& root) {
  YAML::Node sections(YAML::NodeType::Map);
  for (const char* key : {"plant", "uio", "reset", "notes", "domain", "sample_rate", "sample_jitter"})
    if (root[key]) sections[key] = root[key];
  return sections;
}

// A tf2 frame id: not empty, no leading '/' (tf2 refuses both).
std::string readFrame(const YAML::Node& node, const std::string& key, const std::string& path,
                      const std::string& fallback) {
  const std::string frame = readString(node, key, path, fallback);
  if (frame.empty() || frame.front() == '/')
    throw Error(ErrorKind::kConfig, joinPath(path, key), "a tf2 frame id: not empty, no leading '/'");
  return frame;
}

TfOptions parseTf(const YAML::Node& root, int n, const std::string& node_frame) {
  TfOptions tf;
  tf.child_frame = node_frame + "_estimate";
  const YAML::Node node = root["tf"];
  if (!node) return tf;
  const std::string path = std::string(kRoot) + "tf";
  tf.enabled = readBool(node, "enabled", path, tf.enabled);
  tf.parent_frame = readFrame(node, "parent_frame", path, tf.parent_frame);
  tf.child_frame = readFrame(node, "child_frame", path, tf.child_frame);
  tf.position_indices = readIndices(node, "position_indices", path, n, {0, 1, 2});
  return tf;
}

MarkerOptions parseMarkers(const YAML::Node& root, int n, const std::string& node_frame) {
  MarkerOptions markers;
  markers.frame_id = node_frame + "_error";
  if (n < 3) markers.indices.resize(n);
  const YAML::Node node = root["markers"];
  if (!node) return markers;
  const std::string path = std::string(kRoot) + "markers";
  markers.enabled = readBool(node, "enabled", path, markers.enabled);
  markers.frame_id = readFrame(node, "frame_id", path, markers.frame_id);
  markers.indices = readIndices(node, "indices", path, n, markers.indices);
  markers.history = readPositive(node, "history", path, markers.history);
  markers.period = readPositive(node, "period", path, markers.period);
  markers.scale = readPositive(node, "scale", path, markers.scale);
  markers.interval_box = readBool(node, "interval_box", path, markers.interval_box);
  if (const YAML::Node cone = node["cone"]) {
    const std::string cone_path = path + "/cone";
    markers.cone = readBool(cone, "enabled", cone_path, markers.cone);
    markers.cone_radius_factor = readPositive(cone, "radius_factor", cone_path, markers.cone_radius_factor);
    markers.cone_min_radius = readPositive(cone, "min_radius", cone_path, markers.cone_min_radius);
    markers.cone_segments = readInt(cone, "segments", cone_path, markers.cone_segments);
    if (markers.cone_segments < 3)
      throw Error(ErrorKind::kConfig, cone_path + "/segments", "must be >= 3");
  }
  return markers;
}

// The checks of `ruio_design check`: a file it rejects (L = 0, N != MA - KC, F definite,
// tau_j <= 0, ...) runs only with an explicit allow_unchecked_design: true.
void checkDesign(const YAML::Node& root, NodeConfig& config) {
  config.allow_unchecked_design =
      readBool(root, "allow_unchecked_design", kRoot, config.allow_unchecked_design);
  config.design_check_failures = failedChecks(checkObserverDesign(config.observer));
  if (!config.design_check_failures.empty() && !config.allow_unchecked_design)
    throw Error(ErrorKind::kConfig, std::string(kRoot) + "allow_unchecked_design",
                "the observer fails `ruio_design check`: " + config.design_check_failures +
                    "; fix the file, or set allow_unchecked_design: true to run it anyway "
                    "(with an ERROR diagnostic)");
}

}  // namespace

std::string nodeFrameName(const std::string& private_namespace) {
  const size_t start = private_namespace.find_first_not_of('/');
  return start == std::string::npos ? "reset_uio" : private_namespace.substr(start);
}

NodeConfig parseNodeConfig(const YAML::Node& params, const std::string& node_frame) {
  NodeConfig config;
  const YAML::Node root = withParamFiles(params, {"params_file", "observer_file"});
  for (const char* key : {"plant", "uio", "reset"})
    if (!root[key])
      throw Error(ErrorKind::kConfig, std::string(kRoot) + key,
                  "missing: give the observer YAML of `ruio_design design` (launch: <rosparam "
                  "file=\"observer.yaml\"/> inside the node tag; rosrun: rosrun reset_uio "
                  "reset_uio_node _observer_file:=observer.yaml)");
  config.observer = parseObserverConfig(observerSections(root));
  const int n = config.observer.plant.n();
  config.estimator = parseEstimatorOptions(root, n, kRoot);
  config.max_future = readPositive(root, "max_future", kRoot, config.max_future);
  config.input_history = readPositive(root, "input_history", kRoot, config.input_history);
  config.sync_timeout = readDouble(root, "sync_timeout", kRoot, config.sync_timeout);
  if (!std::isfinite(config.sync_timeout) || config.sync_timeout < 0.0)
    throw Error(ErrorKind::kConfig, std::string(kRoot) + "sync_timeout",
                "must be finite and >= 0 (seconds of wall time; 0: no wait for u)");
  config.publish_baseline = readBool(root, "publish_baseline", kRoot, config.publish_baseline);
  config.kalman.mode = readBool(root, "kalman", kRoot, false) ? KalmanMode::kBoth : KalmanMode::kNone;
  config.kalman.q_v = readPositive(root, "kalman_q_v", kRoot, config.kalman.q_v);
  config.diagnosis = parseDiagnosisOptions(root, kRoot);
  if (const YAML::Node queues = root["queue_size"]) {
    const std::string path = std::string(kRoot) + "queue_size";
    if (!queues.IsMap()) throw Error(ErrorKind::kConfig, path, "expected a map {input: N, output: N}");
    config.input_queue_size = readQueueSize(queues, "input", path, config.input_queue_size);
    config.output_queue_size = readQueueSize(queues, "output", path, config.output_queue_size);
  }
  config.u_sources = parseInputSources(root, "u_sources", config.observer.plant.q(), AssemblyRule::kUpdate);
  config.y_sources = parseInputSources(root, "y_sources", config.observer.plant.p(), AssemblyRule::kTrigger);
  config.u_sources.max_ahead = config.y_sources.max_ahead = config.max_future;  // held sources' stamps
  config.tf = parseTf(root, n, node_frame);
  config.frame_id = readFrame(root, "frame_id", kRoot, config.tf.parent_frame);  // REP 105: x̂ is in odom
  config.markers = parseMarkers(root, n, node_frame);
  config.markers.jump_F = config.observer.reset.F;
  config.markers.box_frame = config.tf.parent_frame;     // the box sits around the tf estimate
  config.markers.box_indices = config.tf.position_indices;
  checkDesign(root, config);
  return config;
}

}  // namespace reset_uio::ros_io
