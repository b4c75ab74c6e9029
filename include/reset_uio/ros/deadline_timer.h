#pragma once
// The timer of the hold queues (hold_queue.h): one one-shot ros::SteadyTimer re-armed at the
// queue's next deadline, on the steady clock the queues are fed (steadyNow()), and stopped
// while nothing waits, so in-order delivery costs no timer work. The node's u/y wait and
// the y-source assembly (input_sources.h) each own one. Callbacks on nh's queue.
#include <functional>
#include <optional>

#include <ros/ros.h>

namespace reset_uio::ros_io {

// Seconds of ros::SteadyTime: the clock of every timeout (sync_timeout, source_timeout).
double steadyNow();

class DeadlineTimer {
 public:
  DeadlineTimer(ros::NodeHandle nh, std::function<void()> on_deadline)
      : nh_(std::move(nh)), on_deadline_(std::move(on_deadline)) {}
  // Fires once at `deadline` (steady s; at once if past); nullopt stops it.
  void arm(std::optional<double> deadline);

 private:
  void fire(const ros::SteadyTimerEvent&);

  ros::NodeHandle nh_;
  std::function<void()> on_deadline_;
  ros::SteadyTimer timer_;  // created at the first wait
  double armed_ = -1.0;     // the deadline it is armed for; < 0: none
};

}  // namespace reset_uio::ros_io
