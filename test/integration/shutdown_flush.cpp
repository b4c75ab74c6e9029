// Held y at shutdown (shutdown_flush.test): u stops, y goes on; the y waiting for their u
// (sync_timeout 10 s) must all come out as ~estimate when the node stops, on nodelet unload
// and on SIGINT to reset_uio_node. Before, they were lost unseen (5 of 200 at the default
// sync_timeout, 49 at 0.5 s).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>

#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "spin_until.h"

namespace {

constexpr int kWithU = 50, kWithoutU = 20;  // y samples with u, then after u stopped
constexpr double kH = 0.01;                 // s between samples (stamps and wall time)

reset_uio::Signal signal(const ros::Time& t, std::vector<double> values) {
  reset_uio::Signal m;
  m.header.stamp = t;
  m.data = std::move(values);
  return m;
}

std::string param(const char* name) {
  std::string value;
  EXPECT_TRUE(ros::NodeHandle("~").getParam(name, value)) << name;
  return value;
}

// Publishes kWithU (u, y) pairs and then kWithoutU y alone to /u, /y (the node's and the
// nodelet's u and y, in their parent namespace); counts NAME/estimate.
struct Feed {
  explicit Feed(const std::string& name) {
    ros::NodeHandle nh;
    u = nh.advertise<reset_uio::Signal>("/u", 1000);
    y = nh.advertise<reset_uio::Signal>("/y", 1000);
    estimates = nh.subscribe<reset_uio::StateEstimate>(name + "/estimate", 1000,
        [this](const reset_uio::StateEstimate::ConstPtr&) { ++received; });
  }
  bool connected() const {
    return u.getNumSubscribers() > 0 && y.getNumSubscribers() > 0 && estimates.getNumPublishers() > 0;
  }
  void run() {
    const ros::Time t0 = ros::Time::now();
    for (int k = 0; k < kWithU + kWithoutU; ++k) {
      const ros::Time t = t0 + ros::Duration(k * kH);
      if (k < kWithU) u.publish(signal(t, {std::sin(0.4 * M_PI * k * kH)}));  // q = 1
      y.publish(signal(t, {-5.0 + 0.01 * k, 10.0}));  // p = 2 (the paper example)
      reset_uio::test::spinUntil([] { return false; }, kH);
    }
    // the y with u are out; the last kWithoutU (and the one before: its u is the last) wait
    reset_uio::test::spinUntil([this] { return received >= kWithU - 1; }, 10.0);
    reset_uio::test::spinUntil([] { return false; }, 0.5);
    before_stop = received;
  }
  ros::Publisher u, y;
  ros::Subscriber estimates;
  int received = 0, before_stop = 0;
};

void setNodeParams(const std::string& name) {
  ros::NodeHandle nh;
  nh.setParam(name + "/observer_file", param("observer_file"));
  nh.setParam(name + "/params_file", param("params_file"));
  nh.setParam(name + "/sync_timeout", 10.0);
  nh.setParam(name + "/markers/enabled", false);
}

TEST(ShutdownFlush, NodeletUnloadProcessesTheHeldY) {
  const std::string manager = param("manager"), name = "/flush_nodelet";
  setNodeParams(name);
  Feed feed(name);
  nodelet::NodeletLoad load;
  load.request.name = name;
  load.request.type = "reset_uio/ResetUioNodelet";
  ASSERT_TRUE(ros::service::waitForService(manager + "/load_nodelet", 30000));
  ASSERT_TRUE(ros::service::call(manager + "/load_nodelet", load) && load.response.success);
  ASSERT_TRUE(reset_uio::test::spinUntil([&] { return feed.connected(); }, 30.0));
  feed.run();
  EXPECT_LT(feed.before_stop, kWithU + kWithoutU) << "the last y did not wait for their u";
  nodelet::NodeletUnload unload;
  unload.request.name = name;
  ASSERT_TRUE(ros::service::call(manager + "/unload_nodelet", unload) && unload.response.success);
  reset_uio::test::spinUntil([&] { return feed.received >= kWithU + kWithoutU; }, 10.0);
  EXPECT_EQ(feed.received, kWithU + kWithoutU) << feed.before_stop << " before the unload";
  ROS_INFO("shutdown_flush: nodelet: %d estimates before the unload, %d after (of %d y)", feed.before_stop,
           feed.received, kWithU + kWithoutU);
}

TEST(ShutdownFlush, SigintProcessesTheHeldY) {
  const std::string name = "/flush_node";
  setNodeParams(name);
  Feed feed(name);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // rosrun execs the node: this pid is the node's
    execlp("rosrun", "rosrun", "reset_uio", "reset_uio_node", ("__name:=" + name.substr(1)).c_str(),
           static_cast<char*>(nullptr));
    _exit(127);
  }
  const bool up = reset_uio::test::spinUntil([&] { return feed.connected(); }, 30.0);
  if (up) feed.run();
  kill(pid, SIGINT);
  int status = 0;
  reset_uio::test::spinUntil([&] { return waitpid(pid, &status, WNOHANG) == pid; }, 20.0);
  reset_uio::test::spinUntil([&] { return feed.received >= kWithU + kWithoutU; }, 2.0);
  ASSERT_TRUE(up) << "reset_uio_node did not connect";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  EXPECT_LT(feed.before_stop, kWithU + kWithoutU) << "the last y did not wait for their u";
  EXPECT_EQ(feed.received, kWithU + kWithoutU) << feed.before_stop << " before SIGINT";
  ROS_INFO("shutdown_flush: SIGINT: %d estimates before, %d after (of %d y)", feed.before_stop, feed.received,
           kWithU + kWithoutU);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "shutdown_flush_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
