// Residuals and fault alarms on the live node (fault_alarm.test, fault_alarm_noisy.test): the
// paper example with v a sine and plant_sim's sensor bias of 0.5 on y_1 from t_f = 20 s (t
// since the plant's first sample). Asserted: ~fault off on every sample of
// [8 s, t_f), on within 1 s after t_f and on at every sample after it (the fault lasts);
// ~fault_active of plant_sim is the truth. Also: ~residual, ~unknown_input_estimate and the
// estimates' x_lower/x_upper arrive, and before the fault the truth lies in the R-UIO's
// interval on (nearly) every sample (interval_inflation.h; the share is printed). With
// ~noisy (σ = 0.05 declared, the auto threshold) the same alarm timing must hold.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "reset_uio/FaultStatus.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "spin_until.h"

namespace {

constexpr double kFaultStart = 20.0;   // s since the plant's first sample (fault_alarm.test)
constexpr double kQuietFrom = 8.0;     // s: no alarm from here to the fault
constexpr double kMaxDelay = 1.0;      // s: the alarm within this after the fault
constexpr double kEnd = 27.0;          // s of plant time the test waits for

TEST(FaultAlarm, SensorBiasRaisesTheAlarmWithinOneSecondAndNoneBefore) {
  ros::NodeHandle nh;
  const bool noisy = ros::NodeHandle("~").param("noisy", false);
  double t0 = NAN, t_last = NAN;
  std::map<int64_t, std::vector<double>> truth;
  std::map<int64_t, reset_uio::FaultStatus> faults;
  std::map<int64_t, reset_uio::StateEstimate> estimates;
  size_t residuals = 0, v_hats = 0, fault_truth_on = 0;
  auto state_sub = nh.subscribe<reset_uio::Signal>("/plant_sim/true_state", 5000,
      [&](const reset_uio::Signal::ConstPtr& m) {
        if (std::isnan(t0)) t0 = m->header.stamp.toSec();
        t_last = m->header.stamp.toSec();
        truth[m->header.stamp.toNSec()] = m->data;
      });
  auto truth_sub = nh.subscribe<reset_uio::Signal>("/plant_sim/fault_active", 5000,
      [&](const reset_uio::Signal::ConstPtr& m) { fault_truth_on += !m->data.empty() && m->data[0] > 0.5; });
  auto fault_sub = nh.subscribe<reset_uio::FaultStatus>("/reset_uio/fault", 5000,
      [&](const reset_uio::FaultStatus::ConstPtr& m) { faults[m->header.stamp.toNSec()] = *m; });
  auto est_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 5000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { estimates[m->header.stamp.toNSec()] = *m; });
  auto r_sub = nh.subscribe<reset_uio::Signal>("/reset_uio/residual", 5000,
      [&](const reset_uio::Signal::ConstPtr& m) { residuals += m->data.size() == 2; });
  auto v_sub = nh.subscribe<reset_uio::Signal>("/reset_uio/unknown_input_estimate", 5000,
      [&](const reset_uio::Signal::ConstPtr& m) { v_hats += m->data.size() == 1 && std::isfinite(m->data[0]); });
  // the plant waits for the node and this test on /y (wait_for_subscribers: 2): only once every
  // link above is up
  ASSERT_TRUE(reset_uio::test::linksUp({&state_sub, &truth_sub, &fault_sub, &est_sub, &r_sub, &v_sub}, 30.0))
      << "no link to /plant_sim or the node's ~fault, ~estimate, ~residual, ~unknown_input_estimate";
  auto y_sub = nh.subscribe<reset_uio::Signal>("/y", 10, [&](const reset_uio::Signal::ConstPtr&) { (void)nh; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(70.0);
  while (ros::ok() && ros::WallTime::now() < deadline && !(t_last >= t0 + kEnd)) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.3).sleep();
  ros::spinOnce();
  ASSERT_TRUE(t_last >= t0 + kEnd) << "the plant did not run " << kEnd << " s";
  ASSERT_GT(faults.size(), 2000u);
  EXPECT_GT(fault_truth_on, 500u) << "plant_sim injected no fault";
  EXPECT_GT(residuals, 2000u);
  EXPECT_GT(v_hats, 2000u);

  int quiet_alarms = 0, before = 0, after_off = 0, after = 0;
  double t_rise = NAN, worst_ratio = 0.0;
  for (const auto& [ns, f] : faults) {
    const double t = f.header.stamp.toSec() - t0;
    if (t >= kQuietFrom && t < kFaultStart) {
      ++before;
      quiet_alarms += f.active;
      if (f.threshold > 0.0) worst_ratio = std::max(worst_ratio, f.residual_norm / f.threshold);
    } else if (t >= kFaultStart) {
      if (f.active && std::isnan(t_rise)) t_rise = t;
      if (!std::isnan(t_rise)) { ++after; after_off += !f.active; }
    }
  }
  std::printf("[fault_alarm%s] samples in [8, 20) s: %d, alarms there: %d, max ||r||/threshold %.3f; "
              "alarm at t = %.3f s (delay %.3f s), off after the rise on %d of %d samples\n",
              noisy ? " noisy" : "", before, quiet_alarms, worst_ratio, t_rise, t_rise - kFaultStart,
              after_off, after);
  EXPECT_GT(before, 1000);
  EXPECT_EQ(quiet_alarms, 0);
  ASSERT_FALSE(std::isnan(t_rise)) << "no alarm after the sensor bias";
  EXPECT_LE(t_rise - kFaultStart, kMaxDelay);
  EXPECT_EQ(after_off, 0) << "the alarm fell while the fault lasted";

  // The certified interval before the fault (the model is exact then): truth inside.
  int inside = 0, judged = 0;
  for (const auto& [ns, e] : estimates) {
    const auto x = truth.find(ns);
    const double t = e.header.stamp.toSec() - t0;
    if (x == truth.end() || t >= kFaultStart || e.x_lower.size() != x->second.size()) continue;
    ++judged;
    bool in = true;
    for (size_t j = 0; j < x->second.size(); ++j)
      in = in && e.x_lower[j] <= x->second[j] && x->second[j] <= e.x_upper[j];
    inside += in;
  }
  std::printf("[fault_alarm%s] truth inside the R-UIO interval on %d of %d samples before the fault\n",
              noisy ? " noisy" : "", inside, judged);
  ASSERT_GT(judged, 1000);
  EXPECT_GE(inside, (noisy ? 0.99 : 0.999) * judged);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fault_alarm");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
