// reset_uio_node: the R-UIO estimator node (include/reset_uio/ros/reset_uio_node.h).
#include <ros/ros.h>

#include <iostream>

#include "reset_uio/core/errors.h"
#include "reset_uio/ros/reset_uio_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "reset_uio");
  try {
    reset_uio::ros_io::ResetUioNode node{ros::NodeHandle(), ros::NodeHandle("~")};
    ros::spin();
  } catch (const reset_uio::Error& err) {
    ROS_FATAL_STREAM("reset_uio_node: bad parameters: " << err.what());
    std::cerr << "reset_uio_node: bad parameters: " << err.what() << std::endl;  // also without rosout
    return 1;
  }
  return 0;
}
