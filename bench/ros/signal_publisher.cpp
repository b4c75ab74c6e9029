// signal_publisher: sends the paper example stream (paper_stream.h) as reset_uio/Signal on
// <ns>/u and <ns>/y at ~rate Hz, ~count y samples, plus x on /bench/true_state. Stamps are the
// nominal schedule t_k = t0 + k/rate on the wall clock (= ROS time, no sim time); sample k is
// sent when the wall clock reaches t_k (absolute sleep), so latency measured from the stamp
// includes this process's wake-up lateness (printed here; the same for the node and relay).
// ~episode > 0: every ~episode s of stream the plant restarts at x(0) after a pause of ~gap s
// (> the node's max_gap, so the node reinitialises): identical episodes for the soak.
// Waits for /bench/probe_ready (latched, from latency_probe) and ~min_y_subscribers on y and
// ~min_u_subscribers on u before the first sample.
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "stream_publishing.h"
#include "percentile.h"
#include "reset_uio/Signal.h"
#include "reset_uio/ros/msg_conversions.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "signal_publisher");
  ros::NodeHandle nh, pnh("~");
  const double rate = pnh.param("rate", 1000.0);
  const int count = pnh.param("count", 5000);
  const double episode = pnh.param("episode", 0.0);
  const double gap = pnh.param("gap", 1.5);
  const std::string ns = pnh.param<std::string>("ns", "");
  const std::string plant_file = pnh.param<std::string>("plant_file", "");
  const int min_y = pnh.param("min_y_subscribers", 1), min_u = pnh.param("min_u_subscribers", 0);
  const double h = 1.0 / rate;

  ros::Publisher u_pub = nh.advertise<reset_uio::Signal>(ns + "/u", 1000);
  ros::Publisher y_pub = nh.advertise<reset_uio::Signal>(ns + "/y", 1000);
  ros::Publisher x_pub = nh.advertise<reset_uio::Signal>("/bench/true_state", 1000);
  bool probe_ready = false;
  ros::Subscriber ready_sub = nh.subscribe<std_msgs::Bool>(
      "/bench/probe_ready", 1, [&](const std_msgs::Bool::ConstPtr& m) { probe_ready = m->data; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && ros::WallTime::now() < deadline &&
         (!probe_ready || static_cast<int>(y_pub.getNumSubscribers()) < min_y ||
          static_cast<int>(u_pub.getNumSubscribers()) < min_u)) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  if (!probe_ready || static_cast<int>(y_pub.getNumSubscribers()) < min_y) {
    ROS_FATAL("signal_publisher: probe ready %d, %u y subscribers (need %d)", probe_ready,
              y_pub.getNumSubscribers(), min_y);
    return 2;
  }
  ros::WallDuration(0.3).sleep();  // every connection's header exchange done

  reset_uio::bench::PaperStream stream(plant_file, h);
  const int per_episode = episode > 0.0 ? static_cast<int>(std::lround(episode * rate)) : count;
  double t_base = ros::WallTime::now().toSec() + 0.1;
  std::vector<double> late;
  late.reserve(static_cast<size_t>(count));
  reset_uio::Signal msg;
  const ros::WallTime wall0 = ros::WallTime::now();
  int sent = 0, episodes = 1;
  for (int k = 0; k < count && ros::ok(); ++k) {
    if (k > 0 && k % per_episode == 0) {  // new episode after a pause > max_gap
      t_base = t_base + stream.t() + gap;
      stream.restart();
      ++episodes;
    }
    const double t = t_base + stream.t();
    reset_uio::bench::sleepUntil(t);
    late.push_back(ros::WallTime::now().toSec() - t);
    msg.data = reset_uio::bench::publishSample(stream, t, u_pub, y_pub, msg);
    x_pub.publish(msg);  // the true state, same stamp (the probe matches by stamp)
    ++sent;
  }
  const double wall = (ros::WallTime::now() - wall0).toSec();
  ros::WallDuration(0.5).sleep();  // let the outgoing queues drain before the sockets close
  std::printf("PUBLISHER sent=%d episodes=%d rate=%.1f wall_s=%.3f late_p50_us=%.1f late_p99_us=%.1f late_max_us=%.1f\n",
              sent, episodes, rate, wall, pct(late, 0.5) * 1e6, pct(late, 0.99) * 1e6,
              pct(late, 1.0) * 1e6);
  std::fflush(stdout);
  return 0;
}
