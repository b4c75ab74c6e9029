// Observers beside each other (two_namespaces.test: two reset_uio_node in two namespaces on
// one plant; nodelet.test: the nodelet in a manager). For each name of ~observers: ~estimate
// arrives in frame odom (REP 105), its tf is odom -> NAME_estimate and its vertex markers are
// in NAME_error (NAME: the node name without '/'), and it converges, ‖x̂ - x‖ < 0.05 after
// 8 s of the plant's ROS time against /plant_sim/true_state. With ~manager (nodelet.test): a
// second nodelet with a bad param is FATAL naming the key, and the manager lives on.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ros/master.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <rosgraph_msgs/Log.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "spin_until.h"

namespace {

constexpr double kSettle = 8.0;   // s of plant time before ‖x̂ - x‖ < kTolerance is asserted
constexpr double kTolerance = 0.05;
constexpr double kRun = 11.5;     // s of plant time the test waits for

struct Observer {
  std::string name, frame;   // "/obs_law1/reset_uio", "obs_law1/reset_uio"
  std::map<int64_t, std::vector<double>> x_hat;
  std::set<std::string> estimate_frames, marker_frames, box_frames;
  bool tf_seen = false;
  ros::Subscriber estimate_sub, marker_sub;
};

// The publishers of `topic` registered with the master (getSystemState).
int publisherCount(const std::string& topic) {
  XmlRpc::XmlRpcValue request(topic), response, payload;
  if (!ros::master::execute("getSystemState", request, response, payload, true)) return 1 << 20;
  for (int i = 0; i < payload[0].size(); ++i)
    if (static_cast<std::string>(payload[0][i][0]) == topic) return payload[0][i][1].size();
  return 0;
}

std::vector<std::string> observerNames() {
  std::vector<std::string> names;
  ros::NodeHandle("~").getParam("observers", names);
  return names;
}

TEST(Observers, EachConvergesInItsOwnFrames) {
  ros::NodeHandle nh;
  const std::vector<std::string> names = observerNames();
  ASSERT_FALSE(names.empty()) << "~observers: the node names to check";
  std::vector<Observer> observers(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    Observer& o = observers[i];
    o.name = names[i];
    o.frame = o.name.substr(1);
    o.estimate_sub = nh.subscribe<reset_uio::StateEstimate>(o.name + "/estimate", 5000,
        [&o](const reset_uio::StateEstimate::ConstPtr& m) {
          o.x_hat[m->header.stamp.toNSec()] = m->x_hat;
          o.estimate_frames.insert(m->header.frame_id);
        });
    o.marker_sub = nh.subscribe<visualization_msgs::MarkerArray>(o.name + "/markers", 10,
        [&o](const visualization_msgs::MarkerArray::ConstPtr& m) {
          for (const auto& marker : m->markers)  // (a DELETEALL has no frame)
            if (marker.action == visualization_msgs::Marker::ADD)
              (marker.ns == "interval_box" ? o.box_frames : o.marker_frames).insert(marker.header.frame_id);
        });
  }
  std::map<int64_t, std::vector<double>> truth;
  auto state_sub = nh.subscribe<reset_uio::Signal>("/plant_sim/true_state", 5000,
      [&](const reset_uio::Signal::ConstPtr& m) { truth[m->header.stamp.toNSec()] = m->data; });
  auto tf_sub = nh.subscribe<tf2_msgs::TFMessage>("/tf", 1000, [&](const tf2_msgs::TFMessage::ConstPtr& m) {
    for (const auto& t : m->transforms)
      for (Observer& o : observers)
        o.tf_seen |= t.header.frame_id == "odom" && t.child_frame_id == o.frame + "_estimate";
  });
  // The plant starts once this node listens on /y too (wait_for_subscribers): only after its
  // estimate and state links are up (a link made late, under load, lost the run's start).
  ASSERT_TRUE(reset_uio::test::spinUntil([&] {
    for (const Observer& o : observers)
      if (o.estimate_sub.getNumPublishers() == 0) return false;
    return state_sub.getNumPublishers() > 0;
  }, 30.0)) << "no link to the observers' ~estimate or /plant_sim/true_state";
  auto y_sub = nh.subscribe<reset_uio::Signal>("/y", 10, [&](const reset_uio::Signal::ConstPtr&) { (void)nh; });
  const bool done = reset_uio::test::spinUntil([&] {
    if (truth.empty()) return false;
    for (const Observer& o : observers)
      if (o.x_hat.empty() || (o.x_hat.rbegin()->first - truth.begin()->first) * 1e-9 < kRun) return false;
    return true;
  }, 60.0);
  ros::WallDuration(0.2).sleep();
  ros::spinOnce();
  ASSERT_TRUE(done) << "the observers did not publish " << kRun << " s of estimates";
  const int64_t t_settled = truth.begin()->first + static_cast<int64_t>(kSettle * 1e9);
  for (const Observer& o : observers) {
    EXPECT_EQ(o.estimate_frames, std::set<std::string>{"odom"}) << o.name;
    EXPECT_EQ(o.marker_frames, std::set<std::string>{o.frame + "_error"}) << o.name;
    EXPECT_EQ(o.box_frames, std::set<std::string>{"odom"}) << o.name;
    EXPECT_TRUE(o.tf_seen) << o.name << ": no tf odom -> " << o.frame << "_estimate";
    double worst = 0.0, t_worst = 0.0;
    size_t matched = 0;
    for (const auto& [t, x_hat] : o.x_hat) {
      const auto x = truth.find(t);
      if (t < t_settled || x == truth.end()) continue;
      double e2 = 0.0;
      for (size_t j = 0; j < x_hat.size(); ++j) e2 += (x_hat[j] - x->second[j]) * (x_hat[j] - x->second[j]);
      if (std::sqrt(e2) > worst) t_worst = (t - truth.begin()->first) * 1e-9;
      worst = std::max(worst, std::sqrt(e2));
      ++matched;
    }
    EXPECT_GT(matched, 300u) << o.name;
    EXPECT_LT(worst, kTolerance) << o.name;
    ROS_INFO("two_namespaces: %s: %zu estimates, %zu after %.0f s, max |e| %.5f at %.2f s", o.name.c_str(),
             o.x_hat.size(), matched, kSettle, worst, t_worst);
  }
}

// The manager's services: a nodelet whose params are bad must not end the process.
TEST(Nodelet, BadParamsAreFatalAndTheManagerLivesOn) {
  std::string manager, observer_file, params_file;
  ros::NodeHandle pnh("~");
  if (!pnh.getParam("manager", manager)) GTEST_SKIP() << "no ~manager: not the nodelet test";
  ASSERT_TRUE(pnh.getParam("observer_file", observer_file) && pnh.getParam("params_file", params_file));
  ros::NodeHandle nh;
  std::vector<rosgraph_msgs::Log> fatal;
  auto log_sub = nh.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [&](const rosgraph_msgs::Log::ConstPtr& m) {
    if (m->level == rosgraph_msgs::Log::FATAL) fatal.push_back(*m);
  });
  // connected to every /rosout publisher the master knows, the manager's among them
  ASSERT_TRUE(reset_uio::test::spinUntil([&] {
    return static_cast<int>(log_sub.getNumPublishers()) >= publisherCount("/rosout"); }, 10.0));
  nh.setParam("/bad_ruio/observer_file", observer_file);
  nh.setParam("/bad_ruio/params_file", params_file);
  nh.setParam("/bad_ruio/reset_law", 9);
  nodelet::NodeletLoad load;
  load.request.name = "/bad_ruio";
  load.request.type = "reset_uio/ResetUioNodelet";
  ASSERT_TRUE(ros::service::call(manager + "/load_nodelet", load)) << "the manager did not answer";
  EXPECT_TRUE(load.response.success);
  ASSERT_TRUE(reset_uio::test::spinUntil([&] {
    for (const auto& m : fatal)
      if (m.msg.find("~reset_law") != std::string::npos && m.msg.find("bad_ruio") != std::string::npos) return true;
    return false;
  }, 10.0)) << "no FATAL naming ~reset_law from the bad nodelet (" << fatal.size() << " FATAL messages)";
  nodelet::NodeletList list;  // the manager still serves, the good nodelet still in it
  ASSERT_TRUE(ros::service::call(manager + "/list", list));
  const std::set<std::string> loaded(list.response.nodelets.begin(), list.response.nodelets.end());
  for (const std::string& name : observerNames()) EXPECT_EQ(loaded.count(name), 1u) << name;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "two_namespaces_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
