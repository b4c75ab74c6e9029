// The reset floor on the live node (noise_floor.test): with noise_sigma 0.05 declared the
// floor κ trace(P Σ) is published on ~lyapunov and ~design, no reset happens with max_i V_i
// at or below it, and /diagnostics reports the resets it suppressed. Against the truth
// (~true_state, same stamps as y): the R-UIO's steady-state RMS of ||e|| (t > 10 s) is within
// 2 % of the C-UIO baseline's (issue goal: resetting must not cost noise once the transient
// is over) and the R-UIO reset at least once in the first 10 s. With the private param
// ~noise_sigma_auto (noise_sigma_auto.test: the node told noise_sigma auto) the same holds
// with σ estimated online: ~lyapunov/noise_sigma within 15 % of the true 0.05.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "reset_uio/DesignSummary.h"
#include "reset_uio/LyapunovValues.h"
#include "reset_uio/ResetEvent.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "spin_until.h"

namespace {

TEST(NoiseFloor, NoisyPlantResetsOnlyAboveTheFloorAndCountsTheSuppressed) {
  ros::NodeHandle nh;
  const bool sigma_auto = ros::NodeHandle("~").param("noise_sigma_auto", false);
  bool design_auto = false;
  std::string diagnostics_estimate;
  reset_uio::LyapunovValues last;
  size_t lyapunov_count = 0;
  std::vector<reset_uio::ResetEvent> resets;
  double design_floor = NAN, design_sigma = NAN, t_last_state = NAN, t_first_state = NAN;
  double t_estimated = NAN;  // the first sample with a valid estimate (auto)
  int diagnostics_suppressed = -1;
  // Per stamp (ns): the truth, the R-UIO's and the C-UIO's estimates.
  std::map<int64_t, std::vector<double>> truth, reset_est, baseline_est;
  auto est_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { reset_est[m->header.stamp.toNSec()] = m->x_hat; });
  auto base_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/baseline_estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { baseline_est[m->header.stamp.toNSec()] = m->x_hat; });
  auto lyap_sub = nh.subscribe<reset_uio::LyapunovValues>("/reset_uio/lyapunov", 2000,
      [&](const reset_uio::LyapunovValues::ConstPtr& m) {
        last = *m;
        ++lyapunov_count;
        if (m->noise_sigma_estimated && std::isnan(t_estimated)) t_estimated = m->header.stamp.toSec();
      });
  auto reset_sub = nh.subscribe<reset_uio::ResetEvent>("/reset_uio/reset_events", 100,
      [&](const reset_uio::ResetEvent::ConstPtr& m) { resets.push_back(*m); });
  auto design_sub = nh.subscribe<reset_uio::DesignSummary>("/reset_uio/design", 1,
      [&](const reset_uio::DesignSummary::ConstPtr& m) {
        design_floor = m->reset_floor;
        design_sigma = m->noise_sigma;
        design_auto = m->noise_sigma_auto;
      });
  auto state_sub = nh.subscribe<reset_uio::Signal>("/plant_sim/true_state", 2000,
      [&](const reset_uio::Signal::ConstPtr& m) {
        t_last_state = m->header.stamp.toSec();
        truth[m->header.stamp.toNSec()] = m->data;
        if (std::isnan(t_first_state)) t_first_state = t_last_state;
      });
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& status : m->status)
          for (const auto& kv : status.values)
            if (kv.key == "resets suppressed by floor") diagnostics_suppressed = std::stoi(kv.value);
            else if (kv.key == "noise sigma estimate") diagnostics_estimate = kv.value;
      });
  // the plant waits for the node and this test on /y (wait_for_subscribers: 2): only once every
  // link above is up
  ASSERT_TRUE(reset_uio::test::linksUp({&est_sub, &base_sub, &lyap_sub, &reset_sub, &design_sub, &state_sub,
                                        &diag_sub}, 30.0))
      << "no link to /plant_sim/true_state, /diagnostics or the node's outputs";
  auto y_sub = nh.subscribe<reset_uio::Signal>("/y", 10, [&](const reset_uio::Signal::ConstPtr&) { (void)nh; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(70.0);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
    if (!std::isnan(t_first_state) && t_last_state >= t_first_state + 25.0 && diagnostics_suppressed > 0) break;
  }
  ros::WallDuration(0.3).sleep();
  ros::spinOnce();
  ASSERT_GT(lyapunov_count, 1000u);
  if (sigma_auto) {  // the estimate, not a declared σ: the floor moves with it (~design is latched)
    EXPECT_TRUE(design_auto);
    EXPECT_TRUE(last.noise_sigma_estimated);
    EXPECT_NEAR(last.noise_sigma / 0.05, 1.0, 0.15);
    EXPECT_FALSE(diagnostics_estimate.empty());
    ROS_INFO("noise_floor: sigma estimated %.6g (diagnostics %s)", last.noise_sigma, diagnostics_estimate.c_str());
  } else {
    EXPECT_FALSE(design_auto);
    EXPECT_DOUBLE_EQ(design_sigma, 0.05);
    EXPECT_DOUBLE_EQ(last.noise_sigma, 0.05);
    EXPECT_DOUBLE_EQ(design_floor, last.floor);
  }
  ASSERT_GT(last.floor, 0.0) << "noise_sigma 0.05 must give a positive auto floor";
  ASSERT_GE(resets.size(), 1u) << "the transient still resets";
  // With auto the floor is 0 (the paper's rule) until the estimate is valid, and then moves
  // with it by a few %: only the resets after that are checked, against 0.8 × the last floor.
  for (const auto& r : resets) {
    if (sigma_auto && !(r.header.stamp.toSec() > t_estimated)) continue;
    EXPECT_GT(*std::max_element(r.V_before.begin(), r.V_before.end()), (sigma_auto ? 0.8 : 1.0) * last.floor)
        << "reset " << r.index;
  }
  EXPECT_GE(last.suppressed_by_floor, 1u);
  EXPECT_LE(last.max, last.floor);  // after 25 s the vertices are below the floor
  EXPECT_GE(diagnostics_suppressed, 1);

  // Steady state: t > t_0 + 10 s over the samples both observers estimated.
  const int64_t steady_from = static_cast<int64_t>((t_first_state + 10.0) * 1e9);
  double sum_reset = 0.0, sum_baseline = 0.0;
  size_t steady = 0;
  for (const auto& [stamp, x] : truth) {
    const auto r = reset_est.find(stamp), b = baseline_est.find(stamp);
    if (stamp <= steady_from || r == reset_est.end() || b == baseline_est.end()) continue;
    ASSERT_EQ(r->second.size(), x.size());
    for (size_t i = 0; i < x.size(); ++i) {
      sum_reset += (r->second[i] - x[i]) * (r->second[i] - x[i]);
      sum_baseline += (b->second[i] - x[i]) * (b->second[i] - x[i]);
    }
    ++steady;
  }
  ASSERT_GT(steady, 1000u) << "15+ s of steady state at 100 Hz";
  const double rms_reset = std::sqrt(sum_reset / steady), rms_baseline = std::sqrt(sum_baseline / steady);
  EXPECT_GT(rms_baseline, 0.0);
  EXPECT_LE(rms_reset, 1.02 * rms_baseline) << "steady RMS R-UIO " << rms_reset << ", C-UIO " << rms_baseline;
  EXPECT_LT(resets.front().t, 10.0) << "the first reset belongs to the transient";
  ROS_INFO("noise_floor: steady RMS ||e|| over %zu samples: R-UIO %.6g, C-UIO %.6g (ratio %.4f)", steady,
           rms_reset, rms_baseline, rms_reset / rms_baseline);
  ROS_INFO("noise_floor: floor %.6g, %zu resets, %u suppressed (diagnostics %d)", last.floor,
           resets.size(), last.suppressed_by_floor, diagnostics_suppressed);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "noise_floor_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
