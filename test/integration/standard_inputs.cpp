// y from standard messages (standard_inputs.test, input_sources.h): the node fed y from a
// nav_msgs/Odometry + a sensor_msgs/JointState with the stamps of the Signal y gives the same
// x̂ per stamp (1e-12) and the same number of estimates as the node fed reset_uio/Signal.
// The two messages of each sample go out in alternating order (the assembly waits for the
// JointState at the Odometry's stamp, so the order must not matter), the joint among others
// in a changing order. Then the wait's timeout, a JointState without the joint and one with
// a zero stamp, counted in /diagnostics.
#include <gtest/gtest.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>

#include <cmath>
#include <map>

#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "spin_until.h"

namespace {

constexpr double kT0 = 1.0, kH = 0.01, kTEnd = 4.0;

using Estimates = std::map<uint64_t, std::vector<double>>;

reset_uio::Signal signal(const ros::Time& t, const reset_uio::Vector& v) {
  reset_uio::Signal m;
  m.header.stamp = t;
  m.data.assign(v.data(), v.data() + v.size());
  return m;
}

sensor_msgs::JointState joints(const ros::Time& t, double y2, long k) {
  sensor_msgs::JointState m;
  m.header.stamp = t;
  m.name = {"other", "y2_joint"};
  m.position = {-1.0, y2};
  if (k % 2) {  // the order changes: the joint is looked up by name
    std::swap(m.name[0], m.name[1]);
    std::swap(m.position[0], m.position[1]);
  }
  return m;
}

TEST(StandardInputs, OdometryAndJointStateGiveTheSignalEstimate) {
  ros::NodeHandle nh, pnh("~");
  std::string plant_file;
  ASSERT_TRUE(pnh.getParam("plant", plant_file));
  const reset_uio::LinearSystem sys = reset_uio::loadPlantConfig(plant_file).sys;
  reset_uio::SampledPlant plant(sys, kH, (reset_uio::Vector(3) << -5, -5, 10).finished());

  Estimates from_signal, from_std;
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto u_pub = nh.advertise<reset_uio::Signal>("/u", 10);
  auto y_pub = nh.advertise<reset_uio::Signal>("/y_signal", 10);
  auto odom_pub = nh.advertise<nav_msgs::Odometry>("/odom", 10);
  auto joint_pub = nh.advertise<sensor_msgs::JointState>("/joint_states", 10);
  auto signal_sub = nh.subscribe<reset_uio::StateEstimate>("/ruio_signal/estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { from_signal[m->header.stamp.toNSec()] = m->x_hat; });
  auto std_sub = nh.subscribe<reset_uio::StateEstimate>("/ruio_std/estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { from_std[m->header.stamp.toNSec()] = m->x_hat; });
  std::map<std::string, std::string> diagnostics;  // ruio_std's "inputs" status
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& status : m->status)
          if (status.name.find("ruio_std") != std::string::npos && status.name.find("inputs") != std::string::npos)
            for (const auto& kv : status.values) diagnostics[kv.key] = kv.value;
      });
  ASSERT_TRUE(reset_uio::test::spinUntil([&] {
    return u_pub.getNumSubscribers() >= 2 && y_pub.getNumSubscribers() >= 1 && odom_pub.getNumSubscribers() >= 1 &&
           joint_pub.getNumSubscribers() >= 1 && clock_pub.getNumSubscribers() >= 2 &&
           signal_sub.getNumPublishers() >= 1 && std_sub.getNumPublishers() >= 1;
  }, 20.0)) << "the two nodes did not connect";
  rosgraph_msgs::Clock clock;  // the clock first: stamps ahead of ROS time 0 are refused
  clock.clock = ros::Time(kT0);
  clock_pub.publish(clock);
  ros::WallDuration(0.3).sleep();

  long samples = 0;
  for (long k = 0; k * kH <= kTEnd + 1e-9; ++k, ++samples) {  // lockstep: one sample, both x̂
    const ros::Time t(kT0 + k * kH);
    const reset_uio::Vector u = reset_uio::Vector::Constant(1, std::sin(2 * M_PI * 0.2 * k * kH));
    const reset_uio::Vector v = reset_uio::Vector::Constant(1, 2.0 * std::sin(2 * M_PI * 0.5 * k * kH));
    const reset_uio::Vector y = plant.output();
    clock.clock = t;
    clock_pub.publish(clock);
    u_pub.publish(signal(t, u));
    y_pub.publish(signal(t, y));
    nav_msgs::Odometry odom;
    odom.header.stamp = t;
    odom.pose.pose.position.x = y(0);
    odom.twist.twist.linear.x = 1e3;  // not a field of y
    if (k % 2) joint_pub.publish(joints(t, y(1), k));
    odom_pub.publish(odom);
    if (k % 2 == 0) joint_pub.publish(joints(t, y(1), k));
    plant.step(u, v);
    const uint64_t stamp = t.toNSec();
    ASSERT_TRUE(reset_uio::test::spinUntil([&] { return from_signal.count(stamp) && from_std.count(stamp); }, 3.0))
        << "sample " << k << ": Signal estimate " << from_signal.count(stamp) << ", standard-message estimate "
        << from_std.count(stamp);
  }
  ros::WallDuration(0.2).sleep();
  ros::spinOnce();
  ASSERT_EQ(from_signal.size(), static_cast<size_t>(samples));
  ASSERT_EQ(from_std.size(), from_signal.size());
  double worst = 0.0;
  for (const auto& [stamp, x] : from_signal) {
    const auto it = from_std.find(stamp);
    ASSERT_NE(it, from_std.end()) << "no standard-message estimate at " << stamp << " ns";
    ASSERT_EQ(it->second.size(), x.size());
    for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x[i] - it->second[i]));
  }
  EXPECT_LE(worst, 1e-12);

  // An Odometry with no JointState at its stamp: sent on the wait's timeout (1 s), with the
  // JointState held from before; a JointState without the joint: rejected (source_missing);
  // one with a zero stamp: stamped on arrival. All three counted in /diagnostics.
  const ros::Time t_late(kT0 + kTEnd + 0.25);
  clock.clock = t_late;
  clock_pub.publish(clock);
  nav_msgs::Odometry late;
  late.header.stamp = t_late;
  odom_pub.publish(late);
  EXPECT_TRUE(reset_uio::test::spinUntil([&] { return from_std.count(t_late.toNSec()) > 0; }, 5.0))
      << "no estimate after the wait for the JointState timed out";
  sensor_msgs::JointState bad = joints(ros::Time(kT0 + kTEnd + 0.5), 0.0, 0);
  bad.name[1] = "not_y2";
  joint_pub.publish(bad);
  joint_pub.publish(joints(ros::Time(), 0.0, 0));
  double sim = t_late.toSec();
  const auto counted = [&](const char* key) { return diagnostics.count(key) && diagnostics[key] != "0"; };
  EXPECT_TRUE(reset_uio::test::spinUntil([&] {
    sim += 0.05;  // diagnostic_updater publishes on ROS time: keep it going
    clock.clock = ros::Time(sim);
    clock_pub.publish(clock);
    return counted("rejected source_missing") && counted("source_wait_timeouts") && counted("stamped_on_arrival");
  }, 10.0)) << "rejected source_missing '" << diagnostics["rejected source_missing"] << "', source_wait_timeouts '"
            << diagnostics["source_wait_timeouts"] << "', stamped_on_arrival '" << diagnostics["stamped_on_arrival"] << "'";
  EXPECT_EQ(diagnostics["y dropped"], "0");  // header.seq per publisher and topic: no hole
  ROS_INFO("standard_inputs: %zu estimates from each node, max |x_hat(Odometry + JointState) - "
           "x_hat(Signal)| = %.3g; rejected source_missing %s, source_wait_timeouts %s, stamped_on_arrival %s",
           from_signal.size(), worst, diagnostics["rejected source_missing"].c_str(),
           diagnostics["source_wait_timeouts"].c_str(), diagnostics["stamped_on_arrival"].c_str());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "standard_inputs_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
