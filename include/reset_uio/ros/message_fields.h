#pragma once
// The standard messages an input source may be (input_sources.h, doc/input_sources.md) and
// their numeric fields as dotted paths, resolved once into accessors (FieldReader), not per
// message:
//   geometry types        the message's own names: pose.pose.position.x, twist.twist.angular.z,
//                         wrench.force.y, vector.x, ...; a quaternion also gives roll, pitch,
//                         yaw (ZYX Euler angles, rad, by tf2's getRPY, which normalises q):
//                         pose.pose.orientation.yaw
//   sensor_msgs/JointState   position.<joint>, velocity.<joint>, effort.<joint>: the joint
//                         looked up by name in each message (the order may change)
//   std_msgs/Float64MultiArray, reset_uio/Signal   data[<index>], 0-based
// A message that lacks a field (a JointState without the joint or its velocity array, a
// short data array) is no sample: read() says which field (source_missing). Nor is, counted
// apart, a message whose values would be a guess:
//   orientation_invalid     an orientation field read from a quaternion of norm < 1e-6 or not
//                           finite, or from an Imu saying it has none (REP 145:
//                           orientation_covariance[0] = -1)
//   joint_state_malformed   a JointState with a joint name twice, or a position/velocity/effort
//                           array neither empty nor one entry per name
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
#include "reset_uio/core/input/sample_check.h"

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

constexpr double kMinQuaternionNorm = 1e-6;  // below it a quaternion is no orientation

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
  // The fields of msg into out[0..size()): kNone, or why the message is no sample with
  // `detail` saying what (kSourceMissing "has no field 'velocity.left'", kOrientationInvalid,
  // kJointStateMalformed). Never throws.
  RejectReason read(const M& msg, Vector& out, std::string& detail) const;
  int size() const { return static_cast<int>(getters_.size()); }

 private:
  using Getter = std::function<bool(const M&, double&)>;  // false: not in this message
  std::vector<Getter> getters_;
  std::vector<std::string> paths_;
  bool reads_orientation_ = false;  // a path under an orientation: checked per message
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
