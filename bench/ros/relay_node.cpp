// relay_node: the bare roscpp floor of the node benchmark. Subscribes y (reset_uio/Signal,
// tcpNoDelay, queue ~queue_size/input) and publishes the same message on ~y (queue
// ~queue_size/output), both 1000 by default as reset_uio_node's: one deserialise + one
// serialise + two hops. With ~subscribe_u: true it also subscribes u and drops it, as the
// node receives u beside y: the floor of a process fed both inputs (bench/node_bench.sh's
// relay_uy, for the CPU and latency the second message costs roscpp).
#include <ros/ros.h>

#include "reset_uio/Signal.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "relay");
  ros::NodeHandle nh, pnh("~");
  const int in_queue = pnh.param("queue_size/input", 1000);
  const int out_queue = pnh.param("queue_size/output", 1000);
  ros::Publisher pub = pnh.advertise<reset_uio::Signal>("y", out_queue);
  ros::Subscriber sub = nh.subscribe<reset_uio::Signal>(
      "y", in_queue, [&pub](const reset_uio::Signal::ConstPtr& m) { pub.publish(m); },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::Subscriber u_sub;
  if (pnh.param("subscribe_u", false))
    u_sub = nh.subscribe<reset_uio::Signal>(
        "u", in_queue, [](const reset_uio::Signal::ConstPtr&) {}, ros::VoidConstPtr(),
        ros::TransportHints().tcpNoDelay());
  ros::spin();
  return 0;
}
