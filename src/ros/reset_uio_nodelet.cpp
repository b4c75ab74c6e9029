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

  std::unique_ptr<ros_io::ResetUioNode> node_;
};

}  // namespace reset_uio

PLUGINLIB_EXPORT_CLASS(reset_uio::ResetUioNodelet, nodelet::Nodelet)
