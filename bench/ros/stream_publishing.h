#pragma once
// Sending the paper example stream (paper_stream.h) on ROS topics at wall-clock stamps: the
// node benchmark's signal_publisher and the rostest soak_short publish it the same way.
// Header-only, like paper_stream.h, so the rostest can include it.
#include <ros/ros.h>
#include <time.h>

#include <cmath>
#include <vector>

#include "paper_stream.h"
#include "reset_uio/Signal.h"
#include "reset_uio/ros/msg_conversions.h"

namespace reset_uio::bench {

// Sleeps until wall-clock time t (s since the epoch): absolute, so lateness does not add up.
inline void sleepUntil(double t) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(std::floor(t));
  ts.tv_nsec = static_cast<long>((t - std::floor(t)) * 1e9);
  while (clock_nanosleep(CLOCK_REALTIME, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

// Publishes the stream's current sample stamped t, u_k then y_k (u_k is on its way before
// the y_k that closes its interval), steps the stream and returns x_k (the true state).
inline std::vector<double> publishSample(PaperStream& stream, double t, const ros::Publisher& u_pub,
                                         const ros::Publisher& y_pub, Signal& msg) {
  msg.header.stamp = ros::Time(t);
  const Vector u = stream.u();
  msg.data = ros_io::toStd(u);
  u_pub.publish(msg);
  msg.data = ros_io::toStd(stream.y());
  y_pub.publish(msg);
  std::vector<double> x = ros_io::toStd(stream.x());
  stream.step(u);
  return x;
}

}  // namespace reset_uio::bench
