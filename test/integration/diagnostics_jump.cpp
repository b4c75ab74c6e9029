// Diagnostics after a time jump. (a) diagnostic_updater schedules by ROS time: after /clock went back
// 90 s it published nothing until the clock caught up again (rosbag play --clock --loop:
// 11 messages in 45 s), so time_jump_back was never seen. Now at least one message per
// second of ROS time after the jump, with the jump counted. (b) y lost in roscpp's queues
// (here an input queue of 1 and a burst) showed in no counter: every y sent is now either
// received or dropped (header.seq holes), exactly.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <cstdio>
#include <map>
#include <string>

#include "reset_uio/Signal.h"
#include "spin_until.h"

namespace {

using reset_uio::test::spinUntil;

class DiagnosticsJump : public testing::Test {
 protected:
  void SetUp() override {
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    y_pub_ = nh_.advertise<reset_uio::Signal>("/y", 100000);
    u_pub_ = nh_.advertise<reset_uio::Signal>("/u", 100000);
    diag_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100,
        [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          for (const auto& status : m->status)
            if (status.name.find("reset_uio: inputs") != std::string::npos) {
              ++reports_;
              for (const auto& kv : status.values) counts_[kv.key] = kv.value;
            }
        });
    // /clock at 1x wall time from clock_ on: the node's only time source
    clock_timer_ = nh_.createWallTimer(ros::WallDuration(0.01), [this](const ros::WallTimerEvent&) { tick(); });
    setClock(100.0);
    spinUntil([this] {
      return y_pub_.getNumSubscribers() > 0 && u_pub_.getNumSubscribers() > 0 && reports_ > 0;
    }, 60.0);
    ASSERT_GT(reports_, 0) << "reset_uio_node did not come up";
  }

  void setClock(double t) {
    clock_base_ = t;
    wall_base_ = ros::WallTime::now();
    tick();
  }
  double clock() const { return clock_base_ + (ros::WallTime::now() - wall_base_).toSec(); }
  void tick() {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(clock());
    clock_pub_.publish(c);
  }
  void sendY(double t) {
    reset_uio::Signal m;
    m.header.stamp = ros::Time(t);
    m.data = {-5.0, 10.0};
    y_pub_.publish(m);
    ++y_sent_;
  }
  void sendU(double t) {
    reset_uio::Signal m;
    m.header.stamp = ros::Time(t);
    m.data = {0.0};
    u_pub_.publish(m);
  }
  // y and u at 50 Hz of wall time, stamped with the clock, for `seconds`
  void stream(double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      const double t = clock() - 0.05;  // a little behind: never "in the future"
      sendU(t - 0.001);
      sendY(t);
      ros::WallDuration(0.02).sleep();
      ros::spinOnce();
    }
  }
  long value(const std::string& key) {
    const auto it = counts_.find(key);
    return it == counts_.end() ? -1 : std::stol(it->second);
  }

  ros::NodeHandle nh_;
  ros::Publisher clock_pub_, y_pub_, u_pub_;
  ros::Subscriber diag_sub_;
  ros::WallTimer clock_timer_;
  double clock_base_ = 0.0;
  ros::WallTime wall_base_;
  std::map<std::string, std::string> counts_;
  int reports_ = 0;
  long y_sent_ = 0;
};

TEST_F(DiagnosticsJump, DiagnosticsGoOnAfterTimeGoesBackAndDropsAreCounted) {
  stream(3.0);
  // (b) a burst into an input queue of 1: roscpp drops most of it before the callback
  const double t0 = clock() - 0.5;
  for (int k = 0; k < 5000; ++k) sendY(t0 + 1e-5 * k);
  ros::WallDuration(1.0).sleep();
  stream(1.0);  // the last y goes through: every hole before it is seen
  spinUntil([this] { return value("y received") + value("y dropped") >= y_sent_; }, 10.0);
  EXPECT_EQ(value("y received") + value("y dropped"), y_sent_)
      << "received " << value("y received") << ", dropped " << value("y dropped");
  EXPECT_GT(value("y dropped"), 0) << "an input queue of 1 and a burst of 5000 drop samples";
  EXPECT_EQ(value("rejected time_jump_back"), 0);

  // (a) ROS time goes back 90 s, as at the end of a looping bag; ROS time then advances at
  // 1x: one report per second of it (diagnostic_period 1 s) must keep coming
  setClock(clock() - 90.0);
  const int before = reports_;
  stream(6.0);
  spinUntil([this] { return value("rejected time_jump_back") >= 1; }, 3.0);
  EXPECT_GE(reports_ - before, 4) << "reports in 6 s of ROS time after the jump back";
  EXPECT_EQ(value("rejected time_jump_back"), 1);
  spinUntil([this] { return value("y received") + value("y dropped") >= y_sent_; }, 5.0);
  EXPECT_EQ(value("y received") + value("y dropped"), y_sent_);
  std::printf("y sent %ld, received %ld, dropped %ld; %d reports in 6 s after the jump back\n", y_sent_,
              value("y received"), value("y dropped"), reports_ - before);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "diagnostics_jump_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
