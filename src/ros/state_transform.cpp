#include "reset_uio/ros/state_transform.h"

namespace reset_uio::ros_io {

geometry_msgs::TransformStamped toTransform(const Vector& x_hat, const TfOptions& options,
                                            const ros::Time& stamp) {
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = stamp;
  tf.header.frame_id = options.parent_frame;
  tf.child_frame_id = options.child_frame;
  double xyz[3] = {0.0, 0.0, 0.0};
  for (size_t axis = 0; axis < options.position_indices.size() && axis < 3; ++axis)
    xyz[axis] = x_hat(options.position_indices[axis]);
  tf.transform.translation.x = xyz[0];
  tf.transform.translation.y = xyz[1];
  tf.transform.translation.z = xyz[2];
  tf.transform.rotation.w = 1.0;
  return tf;
}

void StateTransformPublisher::publish(const Vector& x_hat, const ros::Time& stamp) {
  if (options_.enabled) broadcaster_.sendTransform(toTransform(x_hat, options_, stamp));
}

}  // namespace reset_uio::ros_io
