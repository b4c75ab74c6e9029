// Arrival-stamped inputs under a 20 Hz /clock (arrival_stamps.test): the Twist u is stamped
// by the node's arrival stamps (arrival_stamp.h), so the five u of each /clock step keep
// five stamps: at most 1 % refused. The errors of the three nodes against the plant are
// printed (doc/input_sources.md quotes them) and bounded.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64MultiArray.h>

#include <cmath>
#include <map>
#include <string>

#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "spin_until.h"

namespace {

using reset_uio::Vector;

constexpr double kT0 = 100.0, kH = 0.01, kTEnd = 10.0, kSettle = 6.0;  // stamps, s
constexpr int kClockEvery = 5;                                        // 20 Hz /clock

struct Observer {
  std::string name;
  std::map<long, std::vector<double>> x_hat;  // by sample index (stamp rounded to the grid)
  std::map<std::string, std::string> inputs;  // the "NAME: inputs" status
  ros::Subscriber estimate_sub;
};

// RMS and max of ‖x̂ - x‖ over the samples after kSettle.
std::pair<double, double> errors(const Observer& o, const std::map<long, Vector>& truth) {
  double sum = 0.0, worst = 0.0;
  int count = 0;
  for (const auto& [k, x_hat] : o.x_hat) {
    const auto x = truth.find(k);
    if (k * kH < kSettle || x == truth.end()) continue;
    double e2 = 0.0;
    for (long j = 0; j < x->second.size(); ++j) e2 += std::pow(x_hat[j] - x->second(j), 2);
    sum += e2;
    worst = std::max(worst, std::sqrt(e2));
    ++count;
  }
  return {count ? std::sqrt(sum / count) : NAN, worst};
}

double count(const Observer& o, const std::string& key) {
  const auto it = o.inputs.find(key);
  return it == o.inputs.end() ? -1.0 : std::stod(it->second);
}

TEST(ArrivalStamps, TwistUnderSimTimeKeepsEveryU) {
  ros::NodeHandle nh, pnh("~");
  std::string plant_file;
  ASSERT_TRUE(pnh.getParam("plant", plant_file));
  const reset_uio::LinearSystem sys = reset_uio::loadPlantConfig(plant_file).sys;
  std::map<std::string, Observer> observers;
  for (const char* name : {"ruio_stamped", "ruio_twist", "ruio_array", "ruio_ahead"}) {
    Observer& o = observers[name];
    o.name = name;
    o.estimate_sub = nh.subscribe<reset_uio::StateEstimate>(std::string("/") + name + "/estimate", 5000,
        [&o](const reset_uio::StateEstimate::ConstPtr& m) {
          o.x_hat[std::lround((m->header.stamp.toSec() - kT0) / kH)] = m->x_hat;
        });
  }
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& status : m->status)
          for (auto& [name, o] : observers)
            if (status.name == name + ": inputs")
              for (const auto& kv : status.values) o.inputs[kv.key] = kv.value;
      });
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto u_pub = nh.advertise<reset_uio::Signal>("/u", 1000);
  auto y_pub = nh.advertise<reset_uio::Signal>("/y", 1000);
  auto twist_pub = nh.advertise<geometry_msgs::Twist>("/twist_u", 1000);
  auto array_pub = nh.advertise<std_msgs::Float64MultiArray>("/array_y", 1000);
  auto ahead_pub = nh.advertise<reset_uio::Signal>("/ahead_y2", 1000);  // y_2 stamped 2 s ahead
  ASSERT_TRUE(reset_uio::test::spinUntil([&] {
    for (const auto& [name, o] : observers)
      if (o.estimate_sub.getNumPublishers() == 0) return false;
    return u_pub.getNumSubscribers() >= 3 && y_pub.getNumSubscribers() >= 3 && ahead_pub.getNumSubscribers() > 0 &&
           twist_pub.getNumSubscribers() > 0 && array_pub.getNumSubscribers() > 0 && clock_pub.getNumSubscribers() >= 3;
  }, 60.0)) << "the nodes did not come up";

  reset_uio::SampledPlant plant(sys, kH, (Vector(3) << -5, -5, 10).finished());
  std::map<long, Vector> truth;
  long u_sent = 0;
  for (long k = 0; k * kH <= kTEnd + 1e-9; ++k) {
    const ros::Time t(kT0 + k * kH);
    if (k % kClockEvery == 0) {
      rosgraph_msgs::Clock clock;
      clock.clock = t;
      clock_pub.publish(clock);
      reset_uio::test::spinUntil([] { return false; }, 0.001);  // the clock first
    }
    const double u = std::sin(2 * M_PI * 0.2 * k * kH);
    reset_uio::Signal u_msg, y_msg;
    u_msg.header.stamp = y_msg.header.stamp = t;
    u_msg.data = {u};
    const Vector y = plant.output();
    y_msg.data.assign(y.data(), y.data() + y.size());
    geometry_msgs::Twist twist;
    twist.linear.x = u;
    std_msgs::Float64MultiArray array;
    array.data = y_msg.data;
    truth[k] = plant.state();
    u_pub.publish(u_msg);
    twist_pub.publish(twist);
    ++u_sent;
    y_pub.publish(y_msg);
    array_pub.publish(array);
    reset_uio::Signal ahead;
    ahead.header.stamp = t + ros::Duration(2.0);
    ahead.data = {y(1)};
    ahead_pub.publish(ahead);
    plant.step(Vector::Constant(1, u), Vector::Constant(1, 2.0 * std::sin(2 * M_PI * 0.5 * k * kH)));
    reset_uio::test::spinUntil([] { return false; }, kH);
  }
  // /clock goes on (diagnostics report at periods of ROS time) until a report has every u
  double t_clock = kT0 + kTEnd;
  reset_uio::test::spinUntil([&] {
    rosgraph_msgs::Clock clock;
    clock.clock = ros::Time(t_clock += 0.005);
    clock_pub.publish(clock);
    return count(observers["ruio_twist"], "u received") >= u_sent &&
           count(observers["ruio_ahead"], "source_ahead") >= 0.99 * u_sent;
  }, 15.0);

  const Observer& twist = observers["ruio_twist"];
  const double refused = count(twist, "rejected input_stamp_not_increasing");
  ASSERT_GE(count(twist, "u received"), u_sent) << "no diagnostics report with every u";
  EXPECT_LE(refused, 0.01 * u_sent) << refused << " of " << u_sent << " Twist u refused";
  EXPECT_GE(count(twist, "stamped_on_arrival"), u_sent);
  const Observer& ahead = observers["ruio_ahead"];  // not one held sample used
  EXPECT_GE(count(ahead, "source_ahead"), 0.99 * u_sent) << "held samples 2 s ahead not counted";
  EXPECT_TRUE(ahead.x_hat.empty()) << ahead.x_hat.size() << " estimates from samples 2 s ahead";
  observers.erase("ruio_ahead");
  for (const auto& [name, o] : observers) {
    const auto [rms, worst] = errors(o, truth);
    EXPECT_GT(o.x_hat.size(), 800u) << name;
    EXPECT_LT(rms, 0.1) << name;
    ROS_INFO("arrival_stamps: %s: %zu estimates, after %.0f s: RMS |e| %.6f, max %.6f; u refused %.0f of %ld",
             name.c_str(), o.x_hat.size(), kSettle, rms, worst, count(o, "rejected input_stamp_not_increasing"),
             u_sent);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "arrival_stamps_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
