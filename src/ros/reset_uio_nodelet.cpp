// reset_uio/ResetUioNodelet (nodelet_plugins.xml): the same ResetUioNode as reset_uio_node,
// in a nodelet manager's process beside a driver nodelet (doc/launch_frames.md). Topics and
// params as the node's, under the nodelet's name; its callbacks run on the nodelet's
// single-threaded queue, so the node's one-thread assumption holds.
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/ros/reset_uio_node.h"

namespace reset_uio {

class ResetUioNodelet : public nodelet::Nodelet {
 private:
  // A bad param is FATAL naming the key and leaves this nodelet idle: an exception out of
  // onInit would end the manager and every other nodelet in it.
  void onInit() override {
    try {
      node_ = std::make_unique<ros_io::ResetUioNode>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const Error& err) {
      NODELET_FATAL_STREAM("reset_uio nodelet " << getName() << ": bad parameters: " << err.what());
    } catch (const std::exception& err) {
      NODELET_FATAL_STREAM("reset_uio nodelet " << getName() << ": failed to start: " << err.what());
    }
  }

  // Unload: the held y go out while the publishers still live, and their queues get the
  // time to drain (as reset_uio_node allows on SIGINT) before the node and its sockets go;
  // without the wait the flushed estimates were lost now and then.
  ~ResetUioNodelet() override {
    if (!node_) return;
    try {
      if (node_->flushHeld() > 0) ros::WallDuration(kDrainSeconds).sleep();
    } catch (const std::exception& err) {  // a destructor never throws into the manager
      NODELET_ERROR_STREAM("reset_uio nodelet " << getName() << ": shutdown flush failed: " << err.what());
    }
  }

  static constexpr double kDrainSeconds = 0.3;  // s for the publishers' queues after the flush
  std::unique_ptr<ros_io::ResetUioNode> node_;
};

}  // namespace reset_uio

PLUGINLIB_EXPORT_CLASS(reset_uio::ResetUioNodelet, nodelet::Nodelet)
