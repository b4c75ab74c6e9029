#pragma once
// The rostests' wait: spin the global callback queue until done() holds or wall_seconds of
// wall time pass (wall time: the tests also run under /use_sim_time, and under valgrind).
#include <ros/ros.h>

namespace reset_uio::test {

template <typename Predicate>
bool spinUntil(Predicate done, double wall_seconds) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    if (done()) return true;
    ros::WallDuration(0.005).sleep();
  }
  return false;
}

}  // namespace reset_uio::test
