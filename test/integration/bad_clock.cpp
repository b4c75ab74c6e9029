// The hardening of stamps (bad_clock.test): stamps at ROS time 0 (/use_sim_time, no /clock yet).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"

namespace {

TEST(BadClock, StampsAtRosTimeZeroNeitherCrashNorWedgeTheNode) {
  ros::NodeHandle nh;
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto u_pub = nh.advertise<reset_uio::Signal>("/u", 1000);
  auto y_pub = nh.advertise<reset_uio::Signal>("/y", 1000);
  int estimates = 0;
  bool non_finite = false;
  std::map<std::string, std::string> counts;
  auto est_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 1000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) {
        ++estimates;
        for (double v : m->x_hat) non_finite |= !std::isfinite(v);
      });
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& status : m->status)
          if (status.name.find("reset_uio: inputs") != std::string::npos)
            for (const auto& kv : status.values) counts[kv.key] = kv.value;
      });
  auto waitFor = [&](auto done, double seconds) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < deadline && !done()) {
      ros::WallDuration(0.02).sleep();
      ros::spinOnce();
    }
  };
  auto count = [&](const std::string& key) {
    const auto it = counts.find(key);
    return it == counts.end() ? -1 : std::stoi(it->second);
  };
  auto send = [&](ros::Publisher& pub, ros::Time stamp, std::vector<double> data) {
    reset_uio::Signal m;
    m.header.stamp = stamp;
    m.data = std::move(data);
    pub.publish(m);
  };
  auto clock = [&](double t) {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t);
    clock_pub.publish(c);
  };
  waitFor([&] { return y_pub.getNumSubscribers() > 0 && u_pub.getNumSubscribers() > 0 &&
                       clock_pub.getNumSubscribers() > 0 && est_sub.getNumPublishers() > 0; }, 60.0);
  ASSERT_GT(y_pub.getNumSubscribers(), 0u) << "reset_uio_node did not come up";
  ASSERT_TRUE(ros::Time::now().isZero());
  const std::vector<double> y{-5.0, 10.0}, u{0.0};
  ros::Time last;
  last.sec = 4294967295u;
  last.nsec = 999999999u;
  send(y_pub, last, y);                         // the largest stamp: used to abort the node
  send(y_pub, ros::Time(1e9), y);               // a far-future stamp: used to be trusted, then wedge
  ros::WallDuration(0.5).sleep();
  ASSERT_TRUE(ros::service::exists("/reset_uio/reinitialize", false)) << "the node died on the stamp";
  clock(100.0);                                 // the node sees ROS time 100 s before the first y
  waitFor([] { return false; }, 0.5);
  for (int k = 0; k < 300; ++k) {               // 300 valid samples at clock 100-103 s
    const double t = 100.0 + 0.01 * k;
    clock(t);
    send(u_pub, ros::Time(t), u);
    send(y_pub, ros::Time(t), y);
    ros::WallDuration(0.002).sleep();
  }
  for (int k = 0; k < 400 && (estimates < 300 || count("stamp_in_future") < 2); ++k) {  // diagnostics run on ROS time
    clock(103.0 + 0.01 * k);
    waitFor([] { return false; }, 0.02);
  }
  // every one: a y that overtakes its u (two connections) waits for it (the u/y wait), or
  // flows after sync_timeout counted late_input; none is rejected
  EXPECT_EQ(estimates, 300) << count("rejected input_missing") << " rejected input_missing";
  EXPECT_FALSE(non_finite);
  EXPECT_EQ(count("rejected stamp_in_future"), 2);
  EXPECT_EQ(count("rejected stamp_not_increasing"), 0);
  EXPECT_TRUE(ros::service::exists("/reset_uio/reinitialize", false)) << "the node must still be up";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bad_clock");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
