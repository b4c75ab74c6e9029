#pragma once
// The rostests' wait: spin the global callback queue until done() holds or wall_seconds of
// wall time pass (wall time: the tests also run under /use_sim_time, and under valgrind).
#include <ros/ros.h>

#include <initializer_list>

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

// The first-sample rostests: true once every subscriber of `links` has its publisher. The
// plant (wait_for_subscribers: the node and this test on y) starts when the test subscribes to
// y, so a test subscribes to y only after this: a link made late, under load, lost the start.
inline bool linksUp(std::initializer_list<const ros::Subscriber*> links, double wall_seconds) {
  return spinUntil([&] {
    for (const ros::Subscriber* s : links)
      if (s->getNumPublishers() == 0) return false;
    return true;
  }, wall_seconds);
}

}  // namespace reset_uio::test
