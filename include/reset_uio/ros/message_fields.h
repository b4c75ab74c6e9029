#pragma once
// The standard messages an input source may be (input_sources.h, doc/input_sources.md) and
// their numeric fields as dotted paths, resolved once into accessors (FieldReader), not per
// message:
//   geometry types        the message's own names: pose.pose.position.x, twist.twist.angular.z,
//                         wrench.force.y, vector.x, ...; a quaternion also gives roll, pitch,
//                         yaw (ZYX Euler angles, rad, as tf2's getRPY): pose.pose.orientation.yaw
//   sensor_msgs/JointState   position.<joint>, velocity.<joint>, effort.<joint>: the joint
//                         looked up by name in each message (the order may change)
//   std_msgs/Float64MultiArray, reset_uio/Signal   data[<index>], 0-based
// A message that lacks a field (a JointState without the joint or its velocity array, a
// short data array) is no sample: read() says which field.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>

#include "reset_uio/Signal.h"
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio::ros_io {

enum class MessageType {
  kSignal,              // reset_uio/Signal
  kFloat64MultiArray,   // std_msgs/Float64MultiArray (no header: stamped on arrival)
  kJointState,          // sensor_msgs/JointState
  kPointStamped,        // geometry_msgs/PointStamped
  kVector3Stamped,      // geometry_msgs/Vector3Stamped
  kTwistStamped,        // geometry_msgs/TwistStamped
  kPoseStamped,         // geometry_msgs/PoseStamped
  kWrenchStamped,       // geometry_msgs/WrenchStamped
  kTwist,               // geometry_msgs/Twist (no header: stamped on arrival, e.g. /cmd_vel)
  kOdometry,            // nav_msgs/Odometry
  kImu                  // sensor_msgs/Imu
};

const char* toString(MessageType type);                       // "nav_msgs/Odometry"
std::optional<MessageType> parseMessageType(const std::string& name);
std::string messageTypeNames();                               // all, comma-separated
std::string validFields(MessageType type);                    // for the error messages

// The accessors of one message type M for the given paths. Error(kConfig, key + "[i]",
// "unknown field 'P' of TYPE; valid: ...") for a path M has no numeric field at.
template <class M>
class FieldReader {
 public:
  FieldReader(const std::vector<std::string>& paths, const std::string& key);
  // The fields of msg into out[0..size()); false with `missing` set to the first path the
  // message lacks. Never throws.
  bool read(const M& msg, Vector& out, std::string& missing) const;
  int size() const { return static_cast<int>(getters_.size()); }

 private:
  using Getter = std::function<bool(const M&, double&)>;  // false: not in this message
  std::vector<Getter> getters_;
  std::vector<std::string> paths_;
};

template <class M>
struct MessageTag {
  using type = M;
};

// f(MessageTag<M>{}) for the message class M of `type`.
template <class F>
decltype(auto) visitMessageType(MessageType type, F&& f) {
  switch (type) {
    case MessageType::kSignal: return f(MessageTag<Signal>{});
    case MessageType::kFloat64MultiArray: return f(MessageTag<std_msgs::Float64MultiArray>{});
    case MessageType::kJointState: return f(MessageTag<sensor_msgs::JointState>{});
    case MessageType::kPointStamped: return f(MessageTag<geometry_msgs::PointStamped>{});
    case MessageType::kVector3Stamped: return f(MessageTag<geometry_msgs::Vector3Stamped>{});
    case MessageType::kTwistStamped: return f(MessageTag<geometry_msgs::TwistStamped>{});
    case MessageType::kPoseStamped: return f(MessageTag<geometry_msgs::PoseStamped>{});
    case MessageType::kWrenchStamped: return f(MessageTag<geometry_msgs::WrenchStamped>{});
    case MessageType::kTwist: return f(MessageTag<geometry_msgs::Twist>{});
    case MessageType::kOdometry: return f(MessageTag<nav_msgs::Odometry>{});
    case MessageType::kImu: break;
  }
  return f(MessageTag<sensor_msgs::Imu>{});
}

// Error(kConfig, key + "[i]", ...) if a path is not a field of `type` (FieldReader's check).
void checkFields(MessageType type, const std::vector<std::string>& paths, const std::string& key);

}  // namespace reset_uio::ros_io
