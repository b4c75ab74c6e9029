// latency_probe: subscribes ~topic (~type: "estimate" = reset_uio/StateEstimate, "signal" =
// reset_uio/Signal, e.g. the relay's output) with tcpNoDelay and a 100000 queue, and records
// for each message the wall-clock arrival minus header.stamp. Stops after ~count messages or
// ~timeout s. Publishes /bench/probe_ready (latched) once ~topic (and, with ~check_state,
// /bench/true_state and ~reset_topic) are connected.
// ~check_state (estimates only): matches each x̂ with the true x of the same stamp and tracks
// episodes (time_since_start going back = the node reinitialised): per episode the samples,
// the resets (reset_count; the ResetEvent t's on ~reset_topic), ‖x̂ - x‖ at the end.
// Prints "PROBE key=value ..." and one "EPISODE ..." line per episode on stdout.
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "percentile.h"
#include "reset_uio/ResetEvent.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"

namespace {

struct Episode {
  long n = 0;
  unsigned resets = 0;
  double err_end = NAN, err_max_last_1s = 0.0, last_t = 0.0;
  std::vector<double> reset_t;
};


}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "latency_probe");
  ros::NodeHandle nh, pnh("~");
  const std::string topic = pnh.param<std::string>("topic", "/reset_uio/estimate");
  const std::string type = pnh.param<std::string>("type", "estimate");
  const long count = pnh.param("count", 5000);
  const double timeout = pnh.param("timeout", 60.0);
  const bool check_state = pnh.param("check_state", false);
  const std::string reset_topic = pnh.param<std::string>("reset_topic", "/reset_uio/reset_events");
  const double episode_len = pnh.param("episode", 0.0);

  std::vector<double> lat;
  lat.reserve(static_cast<size_t>(count));
  std::set<int64_t> stamps;
  long received = 0, out_of_order = 0, non_finite = 0;
  int64_t last_stamp = 0;
  std::map<int64_t, std::vector<double>> x_by_stamp;
  std::vector<Episode> episodes;
  std::vector<std::vector<double>> reset_groups;
  double last_tss = -1.0;

  auto on_stamp = [&](const ros::Time& stamp) {
    const double now = ros::WallTime::now().toSec();
    lat.push_back(now - stamp.toSec());
    const int64_t ns = stamp.toNSec();
    if (ns <= last_stamp) ++out_of_order;
    last_stamp = ns;
    stamps.insert(ns);
    ++received;
  };
  const auto hints = ros::TransportHints().tcpNoDelay();
  ros::Subscriber sub, x_sub, r_sub;
  if (type == "estimate") {
    sub = nh.subscribe<reset_uio::StateEstimate>(topic, 100000, [&](const reset_uio::StateEstimate::ConstPtr& m) {
      on_stamp(m->header.stamp);
      for (double v : m->x_hat) non_finite += !std::isfinite(v);
      if (!check_state) return;
      if (episodes.empty() || m->time_since_start < last_tss - 1e-9) episodes.emplace_back();
      last_tss = m->time_since_start;
      Episode& ep = episodes.back();
      ++ep.n;
      ep.resets = m->reset_count;
      ep.last_t = m->time_since_start;
      const int64_t ns = m->header.stamp.toNSec();
      const auto it = x_by_stamp.find(ns);
      if (it != x_by_stamp.end()) {
        double s = 0.0;
        for (size_t i = 0; i < it->second.size() && i < m->x_hat.size(); ++i)
          s += (m->x_hat[i] - it->second[i]) * (m->x_hat[i] - it->second[i]);
        ep.err_end = std::sqrt(s);
        if (episode_len > 0.0 && m->time_since_start >= episode_len - 1.0)
          ep.err_max_last_1s = std::max(ep.err_max_last_1s, ep.err_end);
      }
      x_by_stamp.erase(x_by_stamp.begin(), x_by_stamp.upper_bound(ns));
    }, ros::VoidConstPtr(), hints);
  } else {
    sub = nh.subscribe<reset_uio::Signal>(topic, 100000, [&](const reset_uio::Signal::ConstPtr& m) {
      on_stamp(m->header.stamp);
    }, ros::VoidConstPtr(), hints);
  }
  if (check_state) {
    x_sub = nh.subscribe<reset_uio::Signal>("/bench/true_state", 100000, [&](const reset_uio::Signal::ConstPtr& m) {
      x_by_stamp[m->header.stamp.toNSec()] = m->data;
    }, ros::VoidConstPtr(), hints);
    r_sub = nh.subscribe<reset_uio::ResetEvent>(reset_topic, 10000, [&](const reset_uio::ResetEvent::ConstPtr& m) {
      if (m->index == 1 || reset_groups.empty()) reset_groups.emplace_back();
      reset_groups.back().push_back(m->t);
    }, ros::VoidConstPtr(), hints);
  }
  ros::Publisher ready_pub = nh.advertise<std_msgs::Bool>("/bench/probe_ready", 1, true);

  const ros::WallTime start = ros::WallTime::now();
  bool ready = false;
  ros::WallTimer timer = nh.createWallTimer(ros::WallDuration(0.01), [&](const ros::WallTimerEvent&) {
    if (!ready && sub.getNumPublishers() > 0 &&
        (!check_state || (x_sub.getNumPublishers() > 0 && r_sub.getNumPublishers() > 0))) {
      ready = true;
      std_msgs::Bool b;
      b.data = true;
      ready_pub.publish(b);
    }
    if (received >= count || (ros::WallTime::now() - start).toSec() > timeout) ros::shutdown();
  });
  ros::spin();

  std::printf("PROBE topic=%s received=%ld unique=%zu out_of_order=%ld non_finite=%ld "
              "p50_us=%.1f p90_us=%.1f p99_us=%.1f max_us=%.1f\n",
              topic.c_str(), received, stamps.size(), out_of_order, non_finite, pct(lat, 0.5) * 1e6,
              pct(lat, 0.9) * 1e6, pct(lat, 0.99) * 1e6, pct(lat, 1.0) * 1e6);
  for (size_t i = 0; i < episodes.size(); ++i) {
    const Episode& ep = episodes[i];
    std::string rt;
    if (i < reset_groups.size())
      for (double t : reset_groups[i]) rt += (rt.empty() ? "" : ",") + std::to_string(t);
    std::printf("EPISODE i=%zu n=%ld resets=%u err_end=%.6g err_max_last_1s=%.6g t_end=%.4f reset_t=%s\n", i,
                ep.n, ep.resets, ep.err_end, ep.err_max_last_1s, ep.last_t, rt.empty() ? "-" : rt.c_str());
  }
  std::fflush(stdout);
  return 0;
}
