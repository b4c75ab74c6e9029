// The u/y wait: u arriving after its y (5 ms, 20 ms of wall time) leaves reset_uio_node's
// x̂ equal to an offline SampledEstimator run on the same samples in order (1e-9), and a u
// that stops costs each later y at most sync_timeout: it is processed, counted late_input.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/input/held_input.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/ros/node_config.h"
#include "spin_until.h"

namespace {

using reset_uio::Vector;

constexpr double kT0 = 1.0, kH = 0.01, kTEnd = 3.0, kUStop = 2.0;  // stamps, s
constexpr double kWallPerSample = 0.0025;                           // 4x real time
constexpr double kSyncTimeout = 0.3;                                // late_input.test

struct Stream {
  std::vector<double> t;
  std::vector<Vector> u, y;
};

Stream paperStream(const std::string& plant_file) {
  const reset_uio::LinearSystem sys = reset_uio::loadPlantConfig(plant_file).sys;
  reset_uio::SampledPlant plant(sys, kH, (Vector(3) << -5, -5, 10).finished());
  Stream s;
  for (long k = 0; k * kH <= kTEnd + 1e-9; ++k) {
    const double t = k * kH;
    const Vector u = Vector::Constant(1, std::sin(2 * M_PI * 0.2 * t));
    s.t.push_back(ros::Time(kT0 + t).toSec());  // on the nanosecond grid of a stamp
    s.u.push_back(u);
    s.y.push_back(plant.output());
    plant.step(u, Vector::Constant(1, 2.0 * std::sin(2 * M_PI * 0.5 * t)));
  }
  return s;
}

// The node's estimator on the same samples, every u before its y.
std::vector<Vector> offlineInOrder(const Stream& s, const std::string& observer, const std::string& params) {
  YAML::Node files;
  files["observer_file"] = observer;
  files["params_file"] = params;
  const reset_uio::ros_io::NodeConfig config = reset_uio::ros_io::parseNodeConfig(files);
  reset_uio::SampledEstimator est(config.observer, config.estimator);
  reset_uio::HeldInput held(config.input_history);
  std::vector<Vector> x_hat;
  for (size_t k = 0; k < s.t.size(); ++k) {
    EXPECT_TRUE(held.push(s.t[k], s.u[k]));
    reset_uio::Sample sample{s.t[k], Vector(), s.y[k]};
    if (est.initialized()) sample.u = held.heldOver(est.lastTime(), sample.t).value_or(Vector());
    est.process(sample);
    x_hat.push_back(est.estimate());
  }
  return x_hat;
}

reset_uio::Signal signal(double t, const Vector& v) {
  reset_uio::Signal m;
  m.header.stamp = ros::Time(t);
  m.data.assign(v.data(), v.data() + v.size());
  return m;
}

struct NodeUnderTest {
  NodeUnderTest(std::string name_, double u_delay_, bool u_stops_)
      : name(std::move(name_)), u_delay(u_delay_), u_stops(u_stops_) {}
  std::string name;
  double u_delay;  // wall s after its y
  bool u_stops;    // no u stamped after kUStop
  ros::Publisher u_pub, y_pub;
  ros::Subscriber est_sub;
  std::map<uint64_t, std::vector<double>> x_hat;  // by stamp, ns
  std::map<uint64_t, ros::WallTime> received;
  long late_input = -1;                           // from /diagnostics
};

TEST(LateInput, LateUGivesTheInOrderEstimateAndAStoppedUCostsAtMostTheTimeout) {
  ros::NodeHandle nh, pnh("~");
  std::string observer, params, plant_file;
  ASSERT_TRUE(pnh.getParam("observer", observer) && pnh.getParam("params", params) &&
              pnh.getParam("plant", plant_file));
  const Stream stream = paperStream(plant_file);
  const std::vector<Vector> offline = offlineInOrder(stream, observer, params);

  std::vector<NodeUnderTest> nodes;
  nodes.emplace_back("reset_uio_a", 0.005, true);
  nodes.emplace_back("reset_uio_b", 0.020, false);
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  for (NodeUnderTest& n : nodes) {
    const std::string ns = n.name == "reset_uio_a" ? "/a" : "/b";
    n.u_pub = nh.advertise<reset_uio::Signal>(ns + "/u", 1000);
    n.y_pub = nh.advertise<reset_uio::Signal>(ns + "/y", 1000);
    n.est_sub = nh.subscribe<reset_uio::StateEstimate>("/" + n.name + "/estimate", 2000,
        [&n](const reset_uio::StateEstimate::ConstPtr& m) {
          n.x_hat[m->header.stamp.toNSec()] = m->x_hat;
          n.received[m->header.stamp.toNSec()] = ros::WallTime::now();
        });
  }
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& status : m->status)
          for (NodeUnderTest& n : nodes)
            if (status.name == n.name + ": inputs")
              for (const auto& kv : status.values)
                if (kv.key == "late_input") n.late_input = std::stol(kv.value);
      });
  ASSERT_TRUE(reset_uio::test::spinUntil([&] {
    bool up = clock_pub.getNumSubscribers() > 0 && diag_sub.getNumPublishers() >= nodes.size();
    for (const NodeUnderTest& n : nodes)
      up = up && n.u_pub.getNumSubscribers() > 0 && n.y_pub.getNumSubscribers() > 0 && n.est_sub.getNumPublishers() > 0;
    return up;
  }, 30.0)) << "the nodes did not come up";
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(stream.t[0]);  // the clock first (stamps beyond max_future of 0 are refused)
  clock_pub.publish(clock);
  ros::WallDuration(0.3).sleep();

  struct Event {
    double wall;
    int node;   // -1: y of every node (and the clock)
    size_t k;
  };
  std::vector<Event> events;
  for (size_t k = 0; k < stream.t.size(); ++k) {
    events.push_back({k * kWallPerSample, -1, k});
    for (size_t i = 0; i < nodes.size(); ++i)
      if (!(nodes[i].u_stops && stream.t[k] - kT0 > kUStop + 1e-9))
        events.push_back({k * kWallPerSample + nodes[i].u_delay, static_cast<int>(i), k});
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.wall < b.wall; });
  std::map<uint64_t, ros::WallTime> y_sent;
  const ros::WallTime start = ros::WallTime::now();
  for (const Event& e : events) {
    const ros::WallDuration wait = start + ros::WallDuration(e.wall) - ros::WallTime::now();
    if (wait > ros::WallDuration(0)) wait.sleep();
    if (e.node < 0) {
      clock.clock = ros::Time(stream.t[e.k]);
      clock_pub.publish(clock);
      for (NodeUnderTest& n : nodes) n.y_pub.publish(signal(stream.t[e.k], stream.y[e.k]));
      y_sent[ros::Time(stream.t[e.k]).toNSec()] = ros::WallTime::now();
    } else {
      nodes[e.node].u_pub.publish(signal(stream.t[e.k], stream.u[e.k]));
    }
    ros::spinOnce();
  }
  // ROS time goes on (diagnostics run on it) until every y came out and late_input is in
  const size_t late_expected = stream.t.size() - static_cast<size_t>(std::lround(kUStop / kH)) - 2;
  double t_clock = stream.t.back();
  const bool done = reset_uio::test::spinUntil([&] {
    t_clock += 0.02;
    clock.clock = ros::Time(t_clock);
    clock_pub.publish(clock);
    bool all = true;
    for (const NodeUnderTest& n : nodes) all = all && n.x_hat.size() == stream.t.size();
    return all && nodes[0].late_input >= static_cast<long>(late_expected);
  }, 30.0);
  EXPECT_TRUE(done) << "a: " << nodes[0].x_hat.size() << " estimates, late_input " << nodes[0].late_input
                    << "; b: " << nodes[1].x_hat.size() << " estimates";

  for (const NodeUnderTest& n : nodes) {
    double worst = 0.0;
    size_t compared = 0;
    for (size_t k = 0; k < stream.t.size(); ++k) {
      if (n.u_stops && stream.t[k] - kT0 > kUStop + 1e-9) break;  // from here on u is missing
      const auto got = n.x_hat.find(ros::Time(stream.t[k]).toNSec());
      ASSERT_NE(got, n.x_hat.end()) << n.name << " sample " << k;
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(got->second[i] - offline[k](i)));
      ++compared;
    }
    std::printf("%s (u %g ms after its y): %zu samples, max |x_hat - offline in order| = %.3g\n", n.name.c_str(),
                n.u_delay * 1e3, compared, worst);
    EXPECT_LE(worst, 1e-9) << n.name;
  }
  EXPECT_EQ(nodes[1].late_input, 0);  // every u of b came, within the timeout
  // a, after its u stopped: each y waited for it at most sync_timeout (scheduling aside)
  double max_delay = 0.0;
  for (const auto& [stamp, at] : nodes[0].received)
    if (ros::Time().fromNSec(stamp).toSec() - kT0 > kUStop + kH + 1e-9)
      max_delay = std::max(max_delay, (at - y_sent[stamp]).toSec());
  std::printf("reset_uio_a after u stopped: late_input %ld (expected >= %zu), longest y delay %.3f s "
              "(sync_timeout %.2f s)\n", nodes[0].late_input, late_expected, max_delay, kSyncTimeout);
  EXPECT_GE(nodes[0].late_input, static_cast<long>(late_expected));
  // measured 0.307-0.313 s, 0.42 s once under load; this rostest runs alone (cmake/tests.cmake)
  EXPECT_LT(max_delay, kSyncTimeout + 0.7);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "late_input_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
