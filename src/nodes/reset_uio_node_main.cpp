// reset_uio_node: the R-UIO estimator node (include/reset_uio/ros/reset_uio_node.h).
#include <ros/ros.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <ros/callback_queue.h>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/ros/reset_uio_node.h"

namespace {

const char* kUsage =
    "usage: rosrun reset_uio reset_uio_node _observer_file:=observer.yaml [_params_file:=node.yaml]\n"
    "                                       [_NAME:=VALUE ...] [u:=TOPIC] [y:=TOPIC]\n"
    "       roslaunch reset_uio observer.launch observer:=observer.yaml params:=node.yaml\n"
    "The R-UIO estimator node (doc/ros_interface.md, doc/parameters.md). It subscribes u and y (reset_uio/Signal)\n"
    "and publishes ~estimate, ~baseline_estimate, ~reset_events, ~lyapunov, ~design (latched),\n"
    "~markers, /diagnostics; service ~reinitialize; dynamic_reconfigure on ~.\n"
    "The observer (plant, uio, reset: the YAML `ruio_design design` writes) comes from the\n"
    "private params (<rosparam file=... /> in a launch file) or from _observer_file:=FILE;\n"
    "node params (law, epsilon, noise_sigma, x_hat0, ...) from the private params or\n"
    "_params_file:=FILE. Params on the server win over params_file, which wins over\n"
    "observer_file. Paths are absolute or relative to the working directory.\n";

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }  // async-signal-safe: the spin loop below sees it

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::cout << kUsage;
      return 0;
    }
  // Line-buffered: under roslaunch stdout is a pipe, and block buffering held the log back.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // Our own SIGINT/SIGTERM handler: the held y are flushed (processed and published) while
  // ROS is still up, then ROS shuts down (roscpp's handler would shut it down first).
  ros::init(argc, argv, "reset_uio", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    reset_uio::ros_io::ResetUioNode node{ros::NodeHandle(), ros::NodeHandle("~")};
    while (ros::ok() && !g_stop)  // ros::spin(), which also waits at most 0.1 s per call
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.1));
    node.flushHeld();
    ros::WallDuration(0.2).sleep();  // the publishers' queues drain before the sockets close
    ros::shutdown();
  } catch (const reset_uio::Error& err) {
    ROS_FATAL_STREAM("reset_uio_node: bad parameters: " << err.what());
    std::cerr << "reset_uio_node: bad parameters: " << err.what() << std::endl;  // also without rosout
    return 1;
  }
  return 0;
}
