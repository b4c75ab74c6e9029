#include "reset_uio/ros/deadline_timer.h"

#include <algorithm>

namespace reset_uio::ros_io {

namespace {
constexpr double kMinWait = 1e-4;  // s: a timer that fired early re-arms, never spins
}

double steadyNow() { return ros::SteadyTime::now().toSec(); }

void DeadlineTimer::arm(std::optional<double> deadline) {
  if (!deadline) {
    if (timer_) timer_.stop();
    armed_ = -1.0;
    return;
  }
  if (*deadline == armed_) return;  // already armed for it
  const ros::WallDuration wait(std::max(*deadline - steadyNow(), kMinWait));
  if (!timer_) timer_ = nh_.createSteadyTimer(wait, &DeadlineTimer::fire, this, true, false);  // one-shot
  timer_.stop();
  timer_.setPeriod(wait);
  timer_.start();
  armed_ = *deadline;
}

void DeadlineTimer::fire(const ros::SteadyTimerEvent&) {
  armed_ = -1.0;  // fired: the next arm restarts it
  on_deadline_();
}

}  // namespace reset_uio::ros_io
