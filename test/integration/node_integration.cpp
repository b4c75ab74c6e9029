// Convergence: on the paper example the node's R-UIO converges (‖x̂ - x‖ < 0.05 after 8 s of ROS
// time), resets at least once, lowers every vertex V_i at every reset, and its ‖e‖₂ is
// below the C-UIO baseline's on the same samples.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <map>

#include "reset_uio/ResetEvent.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "spin_until.h"

namespace {

struct Recorder {
  std::map<double, std::vector<double>> x, x_hat, x_hat_baseline;
  std::vector<reset_uio::ResetEvent> resets;
  bool non_finite = false;
  void check(const std::vector<double>& v) {
    for (double e : v) non_finite |= !std::isfinite(e);
  }
};

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

TEST(NodeIntegration, PaperExampleConvergesResetsAndBeatsTheBaseline) {
  ros::NodeHandle nh;
  Recorder rec;
  auto state_sub = nh.subscribe<reset_uio::Signal>("/plant_sim/true_state", 2000,
      [&](const reset_uio::Signal::ConstPtr& m) { rec.x[m->header.stamp.toSec()] = m->data; });
  auto est_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { rec.check(m->x_hat); rec.x_hat[m->header.stamp.toSec()] = m->x_hat; });
  auto base_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/baseline_estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { rec.check(m->x_hat); rec.x_hat_baseline[m->header.stamp.toSec()] = m->x_hat; });
  auto reset_sub = nh.subscribe<reset_uio::ResetEvent>("/reset_uio/reset_events", 100,
      [&](const reset_uio::ResetEvent::ConstPtr& m) { rec.resets.push_back(*m); });
  // the plant waits for the node and this test on /y: only once every link above is up
  ASSERT_TRUE(reset_uio::test::linksUp({&state_sub, &est_sub, &base_sub, &reset_sub}, 30.0))
      << "no link to /plant_sim/true_state or the node's estimates";
  auto y_sub = nh.subscribe<reset_uio::Signal>("/y", 10, [&](const reset_uio::Signal::ConstPtr&) { (void)nh; });

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  double t_first = NAN;
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
    if (!rec.x.empty()) t_first = rec.x.begin()->first;
    if (!rec.x_hat.empty() && rec.x_hat.rbegin()->first >= t_first + 11.5) break;
  }
  ros::WallDuration(0.2).sleep();
  ros::spinOnce();
  ASSERT_FALSE(rec.x_hat.empty()) << "no estimate received";
  ASSERT_GE(rec.x_hat.rbegin()->first, t_first + 11.5) << "the run did not last 11.5 s of ROS time";
  EXPECT_FALSE(rec.non_finite);
  EXPECT_NEAR(rec.x_hat.begin()->first, t_first, 1e-9) << "the node must start on the plant's first y";

  double l2_reset = 0.0, l2_baseline = 0.0, worst_after_8s = 0.0, dt = 0.01;
  size_t matched = 0;
  for (const auto& [t, x] : rec.x) {
    const auto est = rec.x_hat.find(t), base = rec.x_hat_baseline.find(t);
    if (est == rec.x_hat.end() || base == rec.x_hat_baseline.end()) continue;
    ++matched;
    const double e = distance(est->second, x), e_base = distance(base->second, x);
    l2_reset += e * e * dt;          // ‖e‖₂² by the rectangle rule at the sample period
    l2_baseline += e_base * e_base * dt;
    if (t >= t_first + 8.0) worst_after_8s = std::max(worst_after_8s, e);
  }
  EXPECT_GT(matched, 1100u);
  EXPECT_LT(worst_after_8s, 0.05);
  EXPECT_LT(std::sqrt(l2_reset), std::sqrt(l2_baseline));
  ROS_INFO("node_integration: %zu samples, %zu resets, ||e||_2 R-UIO %.4f vs C-UIO %.4f, max |e| after 8 s %.5f",
           matched, rec.resets.size(), std::sqrt(l2_reset), std::sqrt(l2_baseline), worst_after_8s);

  ASSERT_GE(rec.resets.size(), 1u);
  for (const auto& r : rec.resets) {
    ASSERT_EQ(r.V_before.size(), r.V_after.size());
    ASSERT_EQ(r.V_before.size(), 2u);  // x2 ∈ [-5, 5]: two vertices
    for (size_t i = 0; i < r.V_before.size(); ++i)
      EXPECT_LT(r.V_after[i], r.V_before[i]) << "reset " << r.index << " vertex " << i;
    EXPECT_EQ(r.law, 1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "node_integration_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
