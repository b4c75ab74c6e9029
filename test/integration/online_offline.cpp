// Online = offline: the node's x̂ and reset instants on a synthetic stream equal those
// of `ruio_design replay` on the same samples (same SampledEstimator: x̂ to 1e-6, reset
// stamps identical), and its reset instants are within one sample period of the exact
// `ruio_design simulate` (events located inside a step). The node's Kalman baselines
// (~kalman_estimate, ~gdm_estimate) equal replay's x_hat_kf, x_hat_gdm columns (1e-6).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "reset_uio/ResetEvent.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/simulation/sampled_plant.h"

namespace {

constexpr double kT0 = 1.0, kH = 0.01, kTEnd = 10.0;

std::string findTool() {  // devel/lib/reset_uio/ruio_design on the sourced prefix path
  std::stringstream paths(std::getenv("CMAKE_PREFIX_PATH") ? std::getenv("CMAKE_PREFIX_PATH") : "");
  for (std::string p; std::getline(paths, p, ':');) {
    const std::string exe = p + "/lib/reset_uio/ruio_design";
    if (std::ifstream(exe).good()) return exe;
  }
  return "";
}

std::string runCommand(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  EXPECT_EQ(pclose(pipe), 0) << command;
  return out;
}

struct Stream {
  std::vector<double> t;
  std::vector<reset_uio::Vector> u, y;
};

Stream paperStream(const std::string& plant_file) {
  const reset_uio::LinearSystem sys = reset_uio::loadPlantConfig(plant_file).sys;
  reset_uio::SampledPlant plant(sys, kH, (reset_uio::Vector(3) << -5, -5, 10).finished());
  Stream s;
  for (long k = 0; k * kH <= kTEnd + 1e-9; ++k) {
    const double t = k * kH;
    const reset_uio::Vector u = reset_uio::Vector::Constant(1, std::sin(2 * M_PI * 0.2 * t));
    const reset_uio::Vector v = reset_uio::Vector::Constant(1, 2.0 * std::sin(2 * M_PI * 0.5 * t));
    s.t.push_back(ros::Time(kT0 + t).toSec());  // on the nanosecond grid of a stamp
    s.u.push_back(u);
    s.y.push_back(plant.output());
    plant.step(u, v);
  }
  return s;
}

void writeCsv(const Stream& s, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "t,u_1,y_1,y_2\n";
  for (size_t k = 0; k < s.t.size(); ++k)
    out << s.t[k] << "," << s.u[k](0) << "," << s.y[k](0) << "," << s.y[k](1) << "\n";
}

// The replay CSV's columns named `prefix`1..count (doc/design.md "CSV files", 1-based), by the
// row's stamp in ns; v_hat_ (the unknown input over the row's interval [t_{k-1}, t_k]) by
// the previous row's stamp, as the node stamps ~unknown_input_estimate. Empty fields (v̂
// not yet known) leave the row out.
using Series = std::map<uint64_t, std::vector<double>>;
const std::map<std::string, int> kBlocks = {{"x_hat_", 3}, {"x_hat_kf_", 3}, {"x_hat_gdm_", 3}, {"x_lower_", 3},
                                            {"x_upper_", 3}, {"residual_", 2}, {"v_hat_", 1}};
std::map<std::string, Series> readReplayCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::string, size_t> column;
  {
    std::stringstream names(line);
    for (std::string f; std::getline(names, f, ',');) column[f] = column.size();
  }
  for (const auto& [prefix, count] : kBlocks)
    for (int i = 1; i <= count; ++i) EXPECT_TRUE(column.count(prefix + std::to_string(i))) << prefix << i;
  std::map<std::string, Series> out;
  uint64_t previous = 0;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::vector<std::string> row;
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    const uint64_t stamp = ros::Time().fromSec(std::stod(row[0])).toNSec();
    for (const auto& [prefix, count] : kBlocks) {
      std::vector<double> values;
      for (int i = 1; i <= count; ++i) {
        const auto c = column.find(prefix + std::to_string(i));
        if (c == column.end() || c->second >= row.size() || row[c->second].empty()) break;
        values.push_back(std::stod(row[c->second]));
      }
      if (static_cast<int>(values.size()) == count) out[prefix][prefix == "v_hat_" ? previous : stamp] = values;
    }
    previous = stamp;
  }
  return out;
}

reset_uio::Signal signal(double t, const reset_uio::Vector& v) {
  reset_uio::Signal m;
  m.header.stamp = ros::Time(t);
  m.data.assign(v.data(), v.data() + v.size());
  return m;
}

TEST(OnlineOffline, NodeEqualsReplayAndSimulate) {
  ros::NodeHandle nh, pnh("~");
  std::string observer, params, plant_file;
  ASSERT_TRUE(pnh.getParam("observer", observer) && pnh.getParam("params", params) &&
              pnh.getParam("plant", plant_file));
  // A discrete design (online_offline_discrete.test) has no exact path: simulate runs it on the
  // samples (--sample-rate), where its resets fall on the very sample stamps.
  bool sampled = false;
  pnh.param("sampled", sampled, false);
  const std::string tool = findTool();
  ASSERT_FALSE(tool.empty()) << "ruio_design not found on CMAKE_PREFIX_PATH";
  const Stream stream = paperStream(plant_file);
  const std::string csv = "/tmp/reset_uio_online_offline_" + std::to_string(getpid()) + ".csv";
  writeCsv(stream, csv);

  std::map<std::string, Series> online;  // by topic's CSV prefix, then stamp in ns
  std::vector<reset_uio::ResetEvent> resets;
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto u_pub = nh.advertise<reset_uio::Signal>("/u", 10);
  auto y_pub = nh.advertise<reset_uio::Signal>("/y", 10);
  auto est_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) {
        online["x_hat_"][m->header.stamp.toNSec()] = m->x_hat;
        online["x_lower_"][m->header.stamp.toNSec()] = m->x_lower;  // the certified interval
        online["x_upper_"][m->header.stamp.toNSec()] = m->x_upper;
      });
  // the fault-diagnosis outputs (diagnosis_outputs.h): the residual, v̂ (stamped t_{k-1})
  auto r_sub = nh.subscribe<reset_uio::Signal>("/reset_uio/residual", 2000,
      [&](const reset_uio::Signal::ConstPtr& m) { online["residual_"][m->header.stamp.toNSec()] = m->data; });
  auto v_sub = nh.subscribe<reset_uio::Signal>("/reset_uio/unknown_input_estimate", 2000,
      [&](const reset_uio::Signal::ConstPtr& m) { online["v_hat_"][m->header.stamp.toNSec()] = m->data; });
  // the Kalman baselines (the .test sets `kalman: true`), on the same samples
  auto kf_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/kalman_estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { online["x_hat_kf_"][m->header.stamp.toNSec()] = m->x_hat; });
  auto gdm_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/gdm_estimate", 2000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { online["x_hat_gdm_"][m->header.stamp.toNSec()] = m->x_hat; });
  auto reset_sub = nh.subscribe<reset_uio::ResetEvent>("/reset_uio/reset_events", 100,
      [&](const reset_uio::ResetEvent::ConstPtr& m) { resets.push_back(*m); });
  const ros::WallTime ready = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::WallTime::now() < ready && (u_pub.getNumSubscribers() == 0 || y_pub.getNumSubscribers() == 0 ||
                                          clock_pub.getNumSubscribers() == 0 || est_sub.getNumPublishers() == 0 ||
                                          reset_sub.getNumPublishers() == 0 || kf_sub.getNumPublishers() == 0 ||
                                          gdm_sub.getNumPublishers() == 0))
    ros::WallDuration(0.05).sleep();
  ASSERT_GT(y_pub.getNumSubscribers(), 0u);
  // The clock first, as rosbag play --clock does: until the node has a /clock, ROS time is 0
  // and stamps beyond max_future are refused (the hardening of stamps), so a u_0 that overtook the
  // first /clock was dropped and the first flow took u_1 (x_hat off by 2.5e-4, seen once).
  rosgraph_msgs::Clock start;
  start.clock = ros::Time(stream.t[0]);
  clock_pub.publish(start);
  ros::WallDuration(0.3).sleep();

  for (size_t k = 0; k < stream.t.size(); ++k) {  // lockstep: one y, then wait for its x̂
    rosgraph_msgs::Clock clock;
    clock.clock = ros::Time(stream.t[k]);
    clock_pub.publish(clock);
    u_pub.publish(signal(stream.t[k], stream.u[k]));
    y_pub.publish(signal(stream.t[k], stream.y[k]));
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(1.0);
    const uint64_t stamp = ros::Time(stream.t[k]).toNSec();
    const auto got = [&] {
      return online["x_hat_"].count(stamp) && online["x_hat_kf_"].count(stamp) && online["x_hat_gdm_"].count(stamp) &&
             online["residual_"].count(stamp);
    };
    while (ros::WallTime::now() < deadline && !got()) {
      ros::spinOnce();
      ros::WallDuration(0.0002).sleep();
    }
    ASSERT_TRUE(got()) << "no estimate (R-UIO, Kalman, Gillijns-De Moor) or residual for sample " << k;
  }
  ros::WallDuration(0.2).sleep();
  ros::spinOnce();

  // offline, sample-exact: the same SampledEstimator over the same CSV
  const std::string replay_csv = csv + ".replay.csv";
  const nlohmann::json replay = nlohmann::json::parse(runCommand(
      tool + " replay " + observer + " --samples=" + csv + " --params=" + params + " --csv=" + replay_csv + " --json"));
  auto offline = readReplayCsv(replay_csv);
  std::map<std::string, double> worst_of;
  for (const auto& [prefix, count] : kBlocks) {
    ASSERT_EQ(offline[prefix].size(), online[prefix].size()) << prefix;
    // v̂ is given once the vertex bound says the transient is over: 2.7 s into the discrete
    // design's run (its quiet gain is slower), 0.1 s into the continuous one's.
    ASSERT_GT(online[prefix].size(), prefix == "v_hat_" && sampled ? 700u : 900u) << prefix;
    double& w = worst_of[prefix];
    for (const auto& [t, x] : online[prefix]) {
      const auto it = offline[prefix].find(t);
      ASSERT_NE(it, offline[prefix].end()) << prefix << ": replay has no sample at t = " << t;
      ASSERT_EQ(x.size(), static_cast<size_t>(count)) << prefix;
      for (int i = 0; i < count; ++i) w = std::max(w, std::abs(x[i] - it->second[i]));
    }
    EXPECT_LT(w, 1e-6) << prefix;
  }
  const double worst = worst_of["x_hat_"];
  ASSERT_EQ(replay["resets"].size(), resets.size());
  ASSERT_GE(resets.size(), 1u);
  for (size_t k = 0; k < resets.size(); ++k) {
    EXPECT_NEAR(replay["resets"][k]["stamp"].get<double>(), resets[k].header.stamp.toSec(), 1e-9);
    EXPECT_NEAR(replay["resets"][k]["t"].get<double>(), resets[k].t, 1e-9);
  }

  // offline, exact: reset instants located inside a step
  const nlohmann::json sim = nlohmann::json::parse(runCommand(
      tool + " simulate " + observer + " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10"
             " --xhat0=0,0,0 --t-end=10 --dt=0.01 --json" + (sampled ? " --sample-rate=100" : "")));
  const auto& times = sim["reset"]["reset_times"];
  ASSERT_GE(times.size(), 1u);
  ASSERT_EQ(times.size(), resets.size());
  double worst_instant = 0.0;
  for (size_t k = 0; k < resets.size(); ++k) {  // the issue asks for one sample period
    EXPECT_NEAR(resets[k].t, times[k].get<double>(), sampled ? 1e-9 : kH) << "reset " << k + 1;
    worst_instant = std::max(worst_instant, std::abs(resets[k].t - times[k].get<double>()));
  }
  ROS_INFO("online_offline: %zu samples, max |x_hat online - replay| = %.3g (Kalman %.3g, "
           "Gillijns-De Moor %.3g; interval %.3g/%.3g, residual %.3g, v_hat %.3g), %zu resets, "
           "max |t_k online - simulate| = %.3g s, first at %.6f s",
           online["x_hat_"].size(), worst, worst_of["x_hat_kf_"], worst_of["x_hat_gdm_"], worst_of["x_lower_"],
           worst_of["x_upper_"], worst_of["residual_"], worst_of["v_hat_"],
           resets.size(), worst_instant, resets[0].t);
  std::remove(csv.c_str());
  std::remove(replay_csv.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "online_offline_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
