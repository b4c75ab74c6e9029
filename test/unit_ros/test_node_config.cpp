// parseNodeConfig (src/ros/node_config.cpp): the node's private params as one YAML tree.
// Defaults, every ROS-only key, and errors that name the key. No ROS master needed.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/ResetUIOConfig.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/observer/vertex_supervisor.h"
#include "reset_uio/ros/node_config.h"
#include "reset_uio/ros/param_tree.h"

using reset_uio::Error;
using reset_uio::ros_io::NodeConfig;
using reset_uio::ros_io::parseNodeConfig;

namespace {

// The paper example's observer + node params, as <rosparam> would load them.
YAML::Node paperParams() {
  YAML::Node root = YAML::LoadFile(RUIO_SOURCE_DIR "/config/paper_example_observer.yaml");
  const YAML::Node node = YAML::LoadFile(RUIO_SOURCE_DIR "/config/paper_example_node.yaml");
  for (const auto& kv : node) root[kv.first.as<std::string>()] = kv.second;
  return root;
}

// The key named by the Error parseNodeConfig throws for `root`, or "" if none.
std::string errorKey(const YAML::Node& root) {
  try {
    parseNodeConfig(root);
  } catch (const Error& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST(NodeConfig, PaperParamsParse) {
  const NodeConfig c = parseNodeConfig(paperParams());
  EXPECT_EQ(c.observer.plant.n(), 3);
  EXPECT_EQ(c.frame_id, "odom");
  EXPECT_EQ(c.markers.frame_id, "reset_uio_error");  // rviz/reset_uio.rviz's fixed frame
  EXPECT_EQ(c.input_queue_size, 1000);
  EXPECT_EQ(c.output_queue_size, 1000);
  EXPECT_DOUBLE_EQ(c.max_future, 0.5);
  EXPECT_DOUBLE_EQ(c.sync_timeout, 0.05);
  EXPECT_TRUE(c.markers.enabled);
  EXPECT_DOUBLE_EQ(c.markers.scale, 0.2);
  EXPECT_EQ(c.markers.jump_F.rows(), 3);
}

TEST(NodeConfig, DefaultsWithoutNodeKeys) {
  const YAML::Node root = YAML::LoadFile(RUIO_SOURCE_DIR "/config/paper_example_observer.yaml");
  YAML::Node params = YAML::Clone(root);
  params["initial_state_box"]["lower"] = std::vector<double>{-5, -5, 10};
  params["initial_state_box"]["upper"] = std::vector<double>{-5, 5, 10};
  const NodeConfig c = parseNodeConfig(params);
  EXPECT_EQ(c.input_queue_size, 1000);
  EXPECT_EQ(c.output_queue_size, 1000);
  EXPECT_EQ(c.frame_id, "odom");
  EXPECT_EQ(c.tf.parent_frame, "odom");
  EXPECT_EQ(c.tf.child_frame, "reset_uio_estimate");
  EXPECT_EQ(c.markers.frame_id, "reset_uio_error");
  EXPECT_EQ(c.markers.box_frame, "odom");
  EXPECT_TRUE(c.publish_baseline);
  EXPECT_FALSE(c.tf.enabled);
  EXPECT_EQ(c.kalman.mode, reset_uio::KalmanMode::kNone);  // the Kalman baselines are opt-in
  EXPECT_EQ(c.kalman.q_v, reset_uio::kDefaultKalmanQv);
}

TEST(NodeConfig, KalmanParamsAreRead) {
  YAML::Node p = paperParams();
  p["kalman"] = true;
  p["kalman_q_v"] = 2.5;
  const NodeConfig c = parseNodeConfig(p);
  EXPECT_EQ(c.kalman.mode, reset_uio::KalmanMode::kBoth);
  EXPECT_EQ(c.kalman.q_v, 2.5);
  p["kalman_q_v"] = 0.0;
  EXPECT_EQ(errorKey(p), "~kalman_q_v");
  p = paperParams();
  p["kalman"] = "maybe";
  EXPECT_EQ(errorKey(p), "~kalman");
}

TEST(NodeConfig, QueueSizesAreRead) {
  YAML::Node p = paperParams();
  p["queue_size"]["input"] = 50;
  p["queue_size"]["output"] = 20000;
  const NodeConfig c = parseNodeConfig(p);
  EXPECT_EQ(c.input_queue_size, 50);
  EXPECT_EQ(c.output_queue_size, 20000);
}

TEST(NodeConfig, BadQueueSizesNameTheKey) {
  for (const char* bad : {"0", "-3", "2.5", "many", "2000000"}) {
    YAML::Node p = paperParams();
    p["queue_size"]["input"] = YAML::Load(bad);
    EXPECT_EQ(errorKey(p), "~queue_size/input") << bad;
  }
  YAML::Node p = paperParams();
  p["queue_size"]["output"] = 0;
  EXPECT_EQ(errorKey(p), "~queue_size/output");
  p = paperParams();
  p["queue_size"] = 100;
  EXPECT_EQ(errorKey(p), "~queue_size");
}

TEST(NodeConfig, OtherBadKeysNameTheKey) {
  YAML::Node p = paperParams();
  p["tf"]["position_indices"] = std::vector<int>{0, 7};
  EXPECT_EQ(errorKey(p), "~tf/position_indices");
  p = paperParams();
  p["markers"]["period"] = -1.0;
  EXPECT_EQ(errorKey(p), "~markers/period");
  p = paperParams();
  p["max_future"] = ".nan";
  EXPECT_EQ(errorKey(p), "~max_future");
  for (const char* bad : {"-0.01", ".inf", ".nan", "soon"}) {
    p = paperParams();
    p["sync_timeout"] = bad;
    EXPECT_EQ(errorKey(p), "~sync_timeout") << bad;
  }
  p = paperParams();
  p["sync_timeout"] = 0.0;  // no wait for u
  EXPECT_DOUBLE_EQ(parseNodeConfig(p).sync_timeout, 0.0);
  p = paperParams();
  p["publish_baseline"] = "sometimes";
  EXPECT_EQ(errorKey(p), "~publish_baseline");
  p = paperParams();
  p.remove("uio");
  EXPECT_EQ(errorKey(p), "~uio");
  p = paperParams();
  p["tf"]["child_frame"] = "/absolute";  // tf2 refuses a leading '/'
  EXPECT_EQ(errorKey(p), "~tf/child_frame");
  p = paperParams();
  p["markers"]["frame_id"] = "";
  EXPECT_EQ(errorKey(p), "~markers/frame_id");
  p = paperParams();
  p["frame_id"] = "/odom";
  EXPECT_EQ(errorKey(p), "~frame_id");
}

// REP 105 (doc/launch_frames.md): the estimate in the tf parent frame (odom unless given), the
// tf child and the markers' error frame named after the node, so two instances differ.
TEST(NodeConfig, FramesFollowTheNodeNameAndTheParent) {
  EXPECT_EQ(reset_uio::ros_io::nodeFrameName("/obs_a/reset_uio"), "obs_a/reset_uio");
  EXPECT_EQ(reset_uio::ros_io::nodeFrameName("/reset_uio"), "reset_uio");
  EXPECT_EQ(reset_uio::ros_io::nodeFrameName("/"), "reset_uio");
  const NodeConfig a = parseNodeConfig(paperParams(), "obs_a/reset_uio");
  const NodeConfig b = parseNodeConfig(paperParams(), "obs_b/reset_uio");
  EXPECT_EQ(a.tf.child_frame, "obs_a/reset_uio_estimate");
  EXPECT_EQ(b.tf.child_frame, "obs_b/reset_uio_estimate");
  EXPECT_EQ(a.markers.frame_id, "obs_a/reset_uio_error");
  EXPECT_EQ(b.markers.frame_id, "obs_b/reset_uio_error");
  EXPECT_EQ(a.frame_id, "odom");
  YAML::Node p = paperParams();
  p["tf"]["parent_frame"] = "map";  // frame_id and the interval box follow the parent
  NodeConfig c = parseNodeConfig(p, "obs_a/reset_uio");
  EXPECT_EQ(c.frame_id, "map");
  EXPECT_EQ(c.markers.box_frame, "map");
  p["frame_id"] = "base_link";  // an explicit frame_id still wins, for the messages only
  p["markers"]["frame_id"] = "error_space";
  p["tf"]["child_frame"] = "x_hat";
  c = parseNodeConfig(p, "obs_a/reset_uio");
  EXPECT_EQ(c.frame_id, "base_link");
  EXPECT_EQ(c.tf.parent_frame, "map");
  EXPECT_EQ(c.tf.child_frame, "x_hat");
  EXPECT_EQ(c.markers.frame_id, "error_space");
  EXPECT_EQ(c.markers.box_frame, "map");
}

// cfg/ResetUIO.cfg is Python and cannot include the core's defaults: it repeats them, and
// this keeps the two in step.
TEST(NodeConfig, ReconfigureDefaultsAreTheCoresDefaults) {
  const reset_uio::ResetUIOConfig d = reset_uio::ResetUIOConfig::__getDefault__();
  const reset_uio::SupervisorOptions core;
  EXPECT_EQ(d.reset_law, static_cast<int>(core.law));
  EXPECT_EQ(d.epsilon, core.epsilon);
  EXPECT_EQ(d.enable_reset, core.enable_reset);
  EXPECT_EQ(d.rearm_on_fresh_entry, core.rearm == reset_uio::TauRearm::kFreshEntry);
  EXPECT_EQ(d.min_reset_interval, core.min_reset_interval);
  const reset_uio::EstimatorOptions estimator;
  EXPECT_EQ(d.noise_sigma, estimator.noise_sigma);
  EXPECT_EQ(d.noise_sigma_auto, estimator.noise_sigma_auto);
  EXPECT_EQ(d.reset_floor_auto, !estimator.reset_floor.has_value());
  EXPECT_EQ(d.reset_floor_kappa, estimator.reset_floor_kappa);
  // no min/max: the server would clamp before the node could refuse (reconfigure_guard.h)
  EXPECT_EQ(reset_uio::ResetUIOConfig::__getMin__().reset_law, std::numeric_limits<int>::min());
  EXPECT_EQ(reset_uio::ResetUIOConfig::__getMax__().reset_law, std::numeric_limits<int>::max());
  EXPECT_EQ(reset_uio::ResetUIOConfig::__getMin__().epsilon, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(reset_uio::ResetUIOConfig::__getMax__().epsilon, std::numeric_limits<double>::infinity());
}

// The design check at start-up: an observer that `ruio_design check` rejects stops the node at start-up
// (the Error names the opt-out), unless allow_unchecked_design: true, which keeps the
// failed checks for the ERROR diagnostic.
TEST(NodeConfig, ObserverFailingTheCheckIsRefused) {
  const NodeConfig ok = parseNodeConfig(paperParams());
  EXPECT_FALSE(ok.allow_unchecked_design);
  EXPECT_EQ(ok.design_check_failures, "");
  YAML::Node p = paperParams();
  p["uio"]["L"] = std::vector<std::vector<double>>(3, std::vector<double>(2, 0.0));
  EXPECT_EQ(errorKey(p), "~allow_unchecked_design");
  try {
    parseNodeConfig(p);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("error_identity"), std::string::npos) << e.what();
  }
  p["allow_unchecked_design"] = true;
  const NodeConfig unchecked = parseNodeConfig(p);
  EXPECT_TRUE(unchecked.allow_unchecked_design);
  EXPECT_EQ(unchecked.design_check_failures.rfind("error_identity = ", 0), 0u)
      << unchecked.design_check_failures;
  p["allow_unchecked_design"] = "yes please";
  EXPECT_EQ(errorKey(p), "~allow_unchecked_design");
  // F definite and tau_j < 0 stop it as well
  p = paperParams();
  p["reset"]["F"] = std::vector<std::vector<double>>{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_EQ(errorKey(p), "~allow_unchecked_design");
  p = paperParams();
  p["reset"]["tau_j"] = -1.0;
  EXPECT_EQ(errorKey(p), "~allow_unchecked_design");
}

// rosrun with YAML files: rosrun without a launch file: _observer_file:= and _params_file:= give the
// node the files' keys; params on the server win over both, params_file over observer_file.
TEST(NodeConfig, ObserverAndParamsFilesFillWhatTheServerLacks) {
  YAML::Node p(YAML::NodeType::Map);
  p["observer_file"] = RUIO_SOURCE_DIR "/config/paper_example_observer.yaml";
  p["params_file"] = RUIO_SOURCE_DIR "/config/paper_example_node.yaml";
  const NodeConfig from_files = parseNodeConfig(p);
  const NodeConfig loaded = parseNodeConfig(paperParams());  // as <rosparam> loads them
  EXPECT_TRUE(from_files.observer.cuio.N.isApprox(loaded.observer.cuio.N, 0.0));
  EXPECT_EQ(from_files.frame_id, loaded.frame_id);
  EXPECT_EQ(from_files.estimator.supervisor.law, loaded.estimator.supervisor.law);
  p["frame_id"] = "mine";  // the server's value wins
  EXPECT_EQ(parseNodeConfig(p).frame_id, "mine");
  const YAML::Node merged = reset_uio::ros_io::withParamFiles(p, {"params_file", "observer_file"});
  EXPECT_EQ(merged["frame_id"].as<std::string>(), "mine");
  EXPECT_TRUE(merged["reset"].IsMap());
  // Missing observer: the message shows the launch way and the rosrun way.
  try {
    parseNodeConfig(YAML::Node(YAML::NodeType::Map));
    ADD_FAILURE() << "an empty tree was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "~plant");
    EXPECT_NE(std::string(e.what()).find("_observer_file:="), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("<rosparam"), std::string::npos) << e.what();
  }
  YAML::Node bad(YAML::NodeType::Map);
  bad["observer_file"] = "/nonexistent/observer.yaml";
  try {
    parseNodeConfig(bad);
    ADD_FAILURE() << "a missing observer_file was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), reset_uio::ErrorKind::kIo);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/observer.yaml"), std::string::npos) << e.what();
  }
  bad["observer_file"] = RUIO_SOURCE_DIR "/README.md";  // YAML, but not a mapping
  EXPECT_NE(errorKey(bad), "");
}
