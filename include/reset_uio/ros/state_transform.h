#pragma once
// Optional tf2 transform parent_frame → child_frame with the translation taken from chosen
// entries of x̂ (~tf/position_indices: up to 3, missing axes 0), identity rotation.
#include <geometry_msgs/TransformStamped.h>
#include <tf2_ros/transform_broadcaster.h>

#include "reset_uio/core/model/linear_system.h"
#include "reset_uio/ros/node_config.h"

namespace reset_uio::ros_io {

geometry_msgs::TransformStamped toTransform(const Vector& x_hat, const TfOptions& options,
                                            const ros::Time& stamp);

class StateTransformPublisher {
 public:
  explicit StateTransformPublisher(const TfOptions& options) : options_(options) {}
  void publish(const Vector& x_hat, const ros::Time& stamp);  // no-op unless enabled

 private:
  TfOptions options_;
  tf2_ros::TransformBroadcaster broadcaster_;
};

}  // namespace reset_uio::ros_io
