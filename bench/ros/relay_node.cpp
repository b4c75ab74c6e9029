// relay_node: the bare roscpp floor of the node benchmark. Subscribes y (reset_uio/Signal,
// queue 100, tcpNoDelay, as reset_uio_node does) and publishes the same message on ~y
// (queue 10, as reset_uio_node's ~estimate): one deserialise + one serialise + two hops.
#include <ros/ros.h>

#include "reset_uio/Signal.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "relay");
  ros::NodeHandle nh, pnh("~");
  ros::Publisher pub = pnh.advertise<reset_uio::Signal>("y", 10);
  ros::Subscriber sub = nh.subscribe<reset_uio::Signal>(
      "y", 100, [&pub](const reset_uio::Signal::ConstPtr& m) { pub.publish(m); },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::spin();
  return 0;
}
