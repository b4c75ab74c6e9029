// applyReconfigure (reconfigure_guard.h), the reconfigure refusal: an out-of-range or non-finite
// dynamic_reconfigure value is refused with a message naming the field, the request is left
// holding the effective value (what the server then publishes back), the estimator keeps
// running with it, and the valid fields of the same request still apply. No ROS master.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/ros/node_config.h"
#include "reset_uio/ros/reconfigure_guard.h"

namespace reset_uio::ros_io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

NodeConfig paperNode() {
  YAML::Node root = YAML::LoadFile(RUIO_SOURCE_DIR "/config/paper_example_observer.yaml");
  const YAML::Node node = YAML::LoadFile(RUIO_SOURCE_DIR "/config/paper_example_node.yaml");
  for (const auto& kv : node) root[kv.first.as<std::string>()] = kv.second;
  return parseNodeConfig(root);
}

class ReconfigureGuard : public testing::Test {
 protected:
  NodeConfig node_ = paperNode();
  SampledEstimator est_{node_.observer, node_.estimator};
  const ResetUIOConfig start_ = effectiveConfig(est_, true);
};

TEST_F(ReconfigureGuard, EffectiveConfigIsTheParams) {
  EXPECT_EQ(start_.reset_law, 1);
  EXPECT_EQ(start_.epsilon, 0.005);
  EXPECT_TRUE(start_.enable_reset);
  EXPECT_TRUE(start_.reset_floor_auto);
  EXPECT_EQ(start_.reset_floor_kappa, 1.0);
  ResetUIOConfig same = start_;
  EXPECT_TRUE(applyReconfigure(same, est_).empty());
}

TEST_F(ReconfigureGuard, ValidChangesApply) {
  ResetUIOConfig c = start_;
  c.reset_law = 2;
  c.epsilon = 0.02;
  c.min_reset_interval = 0.5;
  c.enable_reset = false;
  EXPECT_TRUE(applyReconfigure(c, est_).empty());
  EXPECT_EQ(c.reset_law, 2);
  EXPECT_EQ(c.epsilon, 0.02);
  EXPECT_EQ(static_cast<int>(est_.options().supervisor.law), 2);
  EXPECT_EQ(est_.options().supervisor.epsilon, 0.02);
  EXPECT_EQ(est_.options().supervisor.min_reset_interval, 0.5);
  EXPECT_FALSE(est_.options().supervisor.enable_reset);
}

TEST_F(ReconfigureGuard, OutOfRangeLawIsRefusedNotClamped) {
  for (int law : {0, 5, -1, std::numeric_limits<int>::max()}) {
    ResetUIOConfig c = start_;
    c.reset_law = law;
    const std::vector<std::string> refused = applyReconfigure(c, est_);
    ASSERT_EQ(refused.size(), 1u) << law;
    EXPECT_EQ(refused[0].rfind("reset_law = " + std::to_string(law) + " refused", 0), 0u) << refused[0];
    EXPECT_NE(refused[0].find("keeps 1"), std::string::npos) << refused[0];
    EXPECT_EQ(c.reset_law, 1) << "the effective law goes back to the client";
    EXPECT_EQ(static_cast<int>(est_.options().supervisor.law), 1);
  }
}

TEST_F(ReconfigureGuard, OutOfRangeOrNonFiniteEpsilonIsRefused) {
  for (double eps : {-1.0, 0.0, 1.0, 2.0, kInf, -kInf, kNaN}) {
    ResetUIOConfig c = start_;
    c.epsilon = eps;
    const std::vector<std::string> refused = applyReconfigure(c, est_);
    ASSERT_EQ(refused.size(), 1u) << eps;
    EXPECT_EQ(refused[0].rfind("epsilon = ", 0), 0u) << refused[0];
    EXPECT_NE(refused[0].find("keeps 0.005"), std::string::npos) << refused[0];
    EXPECT_EQ(c.epsilon, 0.005) << eps;  // never NaN back to the server
    EXPECT_EQ(est_.options().supervisor.epsilon, 0.005);
  }
}

TEST_F(ReconfigureGuard, EachBadFieldIsNamedAndTheGoodOnesApply) {
  ResetUIOConfig c = start_;
  c.reset_law = 3;               // good
  c.epsilon = kNaN;              // bad
  c.min_reset_interval = -1.0;   // bad
  c.reset_floor_kappa = 0.0;     // bad
  c.noise_sigma = 0.1;           // good
  const std::vector<std::string> refused = applyReconfigure(c, est_);
  ASSERT_EQ(refused.size(), 3u);
  std::string all;
  for (const std::string& r : refused) all += r + "\n";
  for (const char* field : {"epsilon = nan", "min_reset_interval = -1", "reset_floor_kappa = 0"})
    EXPECT_NE(all.find(field), std::string::npos) << field << " in\n" << all;
  EXPECT_EQ(c.reset_law, 3);
  EXPECT_EQ(c.epsilon, 0.005);
  EXPECT_EQ(c.min_reset_interval, 0.0);
  EXPECT_EQ(c.reset_floor_kappa, 1.0);
  EXPECT_EQ(c.noise_sigma, 0.1);
  EXPECT_EQ(static_cast<int>(est_.options().supervisor.law), 3);
  EXPECT_EQ(est_.options().noise_sigma, 0.1);
  EXPECT_EQ(est_.options().reset_floor_kappa, 1.0);
}

TEST_F(ReconfigureGuard, NoiseAndFloorFields) {
  ResetUIOConfig c = start_;
  c.noise_sigma = -0.5;
  std::vector<std::string> refused = applyReconfigure(c, est_);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].rfind("noise_sigma = -0.5 refused", 0), 0u) << refused[0];
  EXPECT_EQ(c.noise_sigma, 0.0);
  // a NaN number is refused even while reset_floor_auto leaves it unused
  c = start_;
  c.reset_floor = kNaN;
  refused = applyReconfigure(c, est_);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].rfind("reset_floor = nan refused", 0), 0u) << refused[0];
  EXPECT_EQ(c.reset_floor, 0.0);
  c = start_;
  c.reset_floor_auto = false;
  c.reset_floor = -3.0;
  refused = applyReconfigure(c, est_);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].rfind("reset_floor = -3 refused", 0), 0u) << refused[0];
  EXPECT_EQ(c.reset_floor, 0.0);
  EXPECT_FALSE(est_.options().reset_floor.has_value() && *est_.options().reset_floor < 0.0);
}

// The red-team sequence: σ = 0, κ = 1e300 (accepted: the floor is 0), then noise_sigma = 1e5 (or
// σ = 1, then κ = 1e308). Each alone is in range, the auto floor κ trace(P Σ) overflows. Before,
// the floor went to inf and every later request, even noise_sigma 0, was refused. Now the request
// is refused whole, naming the derived floor, the effective config stays, and the next requests apply.
TEST_F(ReconfigureGuard, AnOverflowingAutoFloorIsRefusedAndReconfigureKeepsWorking) {
  ResetUIOConfig c = start_;
  c.noise_sigma = 0.0;
  c.reset_floor_kappa = 1e300;
  EXPECT_TRUE(applyReconfigure(c, est_).empty());
  EXPECT_EQ(est_.resetFloor(), 0.0);
  ResetUIOConfig big = c;
  big.noise_sigma = 1e5;
  big.epsilon = 0.02;  // in the same request: refused with it (one change, one commit)
  const std::vector<std::string> refused = applyReconfigure(big, est_);
  ASSERT_FALSE(refused.empty());
  std::string all;
  for (const std::string& r : refused) all += r + "\n";
  EXPECT_NE(all.find("reset_floor"), std::string::npos) << all;
  EXPECT_NE(all.find("inf"), std::string::npos) << all;
  EXPECT_EQ(big.noise_sigma, 0.0);  // the server publishes back the effective config
  EXPECT_EQ(big.epsilon, c.epsilon);
  EXPECT_EQ(est_.resetFloor(), 0.0);
  EXPECT_TRUE(std::isfinite(est_.resetFloor()));
  EXPECT_EQ(est_.options().noise_sigma, 0.0);
  EXPECT_EQ(est_.options().supervisor.epsilon, c.epsilon);
  // Later requests and ~reinitialize work
  ResetUIOConfig sane = start_;
  sane.noise_sigma = 0.05;
  EXPECT_TRUE(applyReconfigure(sane, est_).empty());
  EXPECT_GT(est_.resetFloor(), 0.0);
  EXPECT_TRUE(std::isfinite(est_.resetFloor()));
  EXPECT_NO_THROW(est_.reinitialize());
  // σ = 1, then κ = 1e308
  ResetUIOConfig one = start_;
  one.noise_sigma = 1.0;
  EXPECT_TRUE(applyReconfigure(one, est_).empty());
  const double floor = est_.resetFloor();
  one.reset_floor_kappa = 1e308;
  EXPECT_FALSE(applyReconfigure(one, est_).empty());
  EXPECT_EQ(one.reset_floor_kappa, 1.0);
  EXPECT_EQ(est_.resetFloor(), floor);
}

}  // namespace
}  // namespace reset_uio::ros_io
