// plant_sim_node: the plant simulator (include/reset_uio/ros/plant_sim_node.h).
#include <ros/ros.h>

#include <cstdio>
#include <iostream>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/ros/plant_sim_node.h"

int main(int argc, char** argv) {
  // Line-buffered: under roslaunch stdout is a pipe, and block buffering held the log back.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "plant_sim");
  try {
    reset_uio::ros_io::PlantSimNode node{ros::NodeHandle(), ros::NodeHandle("~")};
    node.run();
  } catch (const reset_uio::Error& err) {
    ROS_FATAL_STREAM("plant_sim_node: bad parameters: " << err.what());
    std::cerr << "plant_sim_node: bad parameters: " << err.what() << std::endl;  // also without rosout
    return 1;
  } catch (const std::exception& err) {  // e.g. a ros::Time out of range: an error, not an abort
    ROS_FATAL_STREAM("plant_sim_node: " << err.what());
    std::cerr << "plant_sim_node: " << err.what() << std::endl;
    return 1;
  }
  return 0;
}
