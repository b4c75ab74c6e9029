#include "reset_uio/ros/message_fields.h"

#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>

#include <ros/message_traits.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include "reset_uio/core/common/errors.h"

namespace reset_uio::ros_io {

namespace {

constexpr MessageType kAllTypes[] = {
    MessageType::kSignal,        MessageType::kFloat64MultiArray, MessageType::kJointState,
    MessageType::kPointStamped,  MessageType::kVector3Stamped,    MessageType::kTwistStamped,
    MessageType::kPoseStamped,   MessageType::kWrenchStamped,     MessageType::kTwist,
    MessageType::kOdometry,      MessageType::kImu};

template <class M>
using Table = std::vector<std::pair<std::string, std::function<double(const M&)>>>;

// Inner's fields under `prefix.` as fields of Outer (the member holding an Inner).
template <class Outer, class Inner>
void nest(Table<Outer>& out, const std::string& prefix, Inner Outer::*member, const Table<Inner>& inner) {
  for (const auto& entry : inner)
    out.emplace_back(prefix + "." + entry.first,
                     [member, get = entry.second](const Outer& m) { return get(m.*member); });
}

// Inner's fields under `prefix.`, the whole table of Outer.
template <class Outer, class Inner>
Table<Outer> under(const std::string& prefix, Inner Outer::*member, const Table<Inner>& inner) {
  Table<Outer> t;
  nest(t, prefix, member, inner);
  return t;
}

template <class V>
Table<V> xyz() {
  return {{"x", [](const V& v) { return v.x; }},
          {"y", [](const V& v) { return v.y; }},
          {"z", [](const V& v) { return v.z; }}};
}

// The ZYX Euler angle `which` (0 roll, 1 pitch, 2 yaw) of q by tf2 itself: Matrix3x3(q) scales
// by 2 / |q|², so a quaternion of any norm > 0 gives its rotation's angles (zero and near-zero
// norms never get here: orientationProblem()).
double eulerAngle(const geometry_msgs::Quaternion& q, int which) {
  double rpy[3];
  tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(rpy[0], rpy[1], rpy[2]);
  return rpy[which];
}

// x, y, z, w as sent and the ZYX Euler angles (tf2 Matrix3x3::getRPY)
Table<geometry_msgs::Quaternion> quaternion() {
  using Q = geometry_msgs::Quaternion;
  Table<Q> t = xyz<Q>();
  t.emplace_back("w", [](const Q& q) { return q.w; });
  t.emplace_back("roll", [](const Q& q) { return eulerAngle(q, 0); });
  t.emplace_back("pitch", [](const Q& q) { return eulerAngle(q, 1); });
  t.emplace_back("yaw", [](const Q& q) { return eulerAngle(q, 2); });
  return t;
}

// Why q is no orientation: a norm not finite or below kMinQuaternionNorm (a zero quaternion has no
// rotation; tf2 would divide by 0); empty if it is one.
std::string quaternionProblem(const geometry_msgs::Quaternion& q) {
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::isfinite(norm) && norm >= kMinQuaternionNorm) return {};
  std::ostringstream out;
  out << "orientation (" << q.x << ", " << q.y << ", " << q.z << ", " << q.w << ") has norm " << norm
      << (std::isfinite(norm) ? ", no rotation" : "") << " (needs a finite norm >= " << kMinQuaternionNorm << ")";
  return out.str();
}

template <class M>
constexpr bool kHasOrientation = std::is_same_v<M, geometry_msgs::PoseStamped> ||
                                 std::is_same_v<M, nav_msgs::Odometry> || std::is_same_v<M, sensor_msgs::Imu>;

// The orientation of M, for the types that carry one (nullptr otherwise).
template <class M>
const geometry_msgs::Quaternion* orientationOf(const M& m) {
  if constexpr (std::is_same_v<M, geometry_msgs::PoseStamped>) return &m.pose.orientation;
  else if constexpr (std::is_same_v<M, nav_msgs::Odometry>) return &m.pose.pose.orientation;
  else if constexpr (std::is_same_v<M, sensor_msgs::Imu>) return &m.orientation;
  else return nullptr;
}

// kOrientationInvalid for a message whose orientation is read but is none: REP 145's "no
// orientation" Imu (orientation_covariance[0] = -1), a zero/near-zero or non-finite quaternion.
template <class M>
RejectReason orientationProblem(const M& m, std::string& detail) {
  if constexpr (std::is_same_v<M, sensor_msgs::Imu>) {
    if (m.orientation_covariance[0] == -1.0) {
      detail = "Imu without orientation (orientation_covariance[0] = -1, REP 145)";
      return RejectReason::kOrientationInvalid;
    }
  }
  const geometry_msgs::Quaternion* q = orientationOf(m);
  if (!q) return RejectReason::kNone;
  detail = quaternionProblem(*q);
  return detail.empty() ? RejectReason::kNone : RejectReason::kOrientationInvalid;
}

// kJointStateMalformed for a JointState whose fields cannot be looked up by name without a guess:
// a joint name twice, or a position/velocity/effort array neither empty nor one per name (the
// message's own rule: "all arrays ... should have the same size, or be empty").
RejectReason jointStateProblem(const sensor_msgs::JointState& m, std::string& detail) {
  std::ostringstream out;
  for (size_t i = 0; i < m.name.size(); ++i)
    for (size_t j = i + 1; j < m.name.size(); ++j)
      if (m.name[i] == m.name[j]) {
        out << "joint '" << m.name[i] << "' named twice (entries " << i << " and " << j << ")";
        detail = out.str();
        return RejectReason::kJointStateMalformed;
      }
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"position", &m.position}, {"velocity", &m.velocity}, {"effort", &m.effort}};
  for (const auto& [what, values] : arrays)
    if (!values->empty() && values->size() != m.name.size()) {
      out << what << " has " << values->size() << " entries for " << m.name.size() << " names";
      detail = out.str();
      return RejectReason::kJointStateMalformed;
    }
  return RejectReason::kNone;
}

Table<geometry_msgs::Pose> pose() {
  Table<geometry_msgs::Pose> t = under("position", &geometry_msgs::Pose::position, xyz<geometry_msgs::Point>());
  nest(t, "orientation", &geometry_msgs::Pose::orientation, quaternion());
  return t;
}

Table<geometry_msgs::Twist> twist() {
  Table<geometry_msgs::Twist> t = under("linear", &geometry_msgs::Twist::linear, xyz<geometry_msgs::Vector3>());
  nest(t, "angular", &geometry_msgs::Twist::angular, xyz<geometry_msgs::Vector3>());
  return t;
}

Table<geometry_msgs::Wrench> wrench() {
  Table<geometry_msgs::Wrench> t = under("force", &geometry_msgs::Wrench::force, xyz<geometry_msgs::Vector3>());
  nest(t, "torque", &geometry_msgs::Wrench::torque, xyz<geometry_msgs::Vector3>());
  return t;
}

template <class M>
Table<M> tableOf();  // the fixed-layout types only

template <>
Table<geometry_msgs::PointStamped> tableOf() {
  return under("point", &geometry_msgs::PointStamped::point, xyz<geometry_msgs::Point>());
}
template <>
Table<geometry_msgs::Vector3Stamped> tableOf() {
  return under("vector", &geometry_msgs::Vector3Stamped::vector, xyz<geometry_msgs::Vector3>());
}
template <>
Table<geometry_msgs::TwistStamped> tableOf() {
  return under("twist", &geometry_msgs::TwistStamped::twist, twist());
}
template <>
Table<geometry_msgs::PoseStamped> tableOf() {
  return under("pose", &geometry_msgs::PoseStamped::pose, pose());
}
template <>
Table<geometry_msgs::WrenchStamped> tableOf() {
  return under("wrench", &geometry_msgs::WrenchStamped::wrench, wrench());
}
template <>
Table<geometry_msgs::Twist> tableOf() {
  return twist();
}
template <>
Table<nav_msgs::Odometry> tableOf() {
  Table<nav_msgs::Odometry> t =
      under("pose", &nav_msgs::Odometry::pose, under("pose", &geometry_msgs::PoseWithCovariance::pose, pose()));
  nest(t, "twist", &nav_msgs::Odometry::twist,
       under("twist", &geometry_msgs::TwistWithCovariance::twist, twist()));
  return t;
}
template <>
Table<sensor_msgs::Imu> tableOf() {
  Table<sensor_msgs::Imu> t = under("orientation", &sensor_msgs::Imu::orientation, quaternion());
  nest(t, "angular_velocity", &sensor_msgs::Imu::angular_velocity, xyz<geometry_msgs::Vector3>());
  nest(t, "linear_acceleration", &sensor_msgs::Imu::linear_acceleration, xyz<geometry_msgs::Vector3>());
  return t;
}

template <class M>
constexpr bool kHasData = std::is_same_v<M, Signal> || std::is_same_v<M, std_msgs::Float64MultiArray>;

template <class M>
using Getter = std::function<bool(const M&, double&)>;

// "data[7]" → 7; -1 if the path is no such index
long dataIndex(const std::string& path) {
  const std::string head = "data[";
  if (path.size() <= head.size() + 1 || path.compare(0, head.size(), head) != 0 || path.back() != ']')
    return -1;
  const std::string digits = path.substr(head.size(), path.size() - head.size() - 1);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stol(digits);
}

// "velocity.left_wheel" → the velocity of the joint named left_wheel, looked up per message
Getter<sensor_msgs::JointState> jointField(const std::string& path) {
  using J = sensor_msgs::JointState;
  const size_t dot = path.find('.');
  if (dot == std::string::npos || dot + 1 == path.size()) return {};
  const std::string part = path.substr(0, dot), joint = path.substr(dot + 1);
  std::vector<double> J::*array = part == "position" ? &J::position
                                  : part == "velocity" ? &J::velocity
                                  : part == "effort"   ? &J::effort
                                                       : nullptr;
  if (!array) return {};
  return [array, joint](const J& m, double& value) {
    for (size_t i = 0; i < m.name.size(); ++i)
      if (m.name[i] == joint) {
        const std::vector<double>& values = m.*array;
        if (i >= values.size()) return false;  // JointState may leave velocity/effort empty
        value = values[i];
        return true;
      }
    return false;
  };
}

template <class M>
Getter<M> resolve(const std::string& path) {
  if constexpr (std::is_same_v<M, sensor_msgs::JointState>) {
    return jointField(path);
  } else if constexpr (kHasData<M>) {
    const long index = dataIndex(path);
    if (index < 0) return {};
    return [index](const M& m, double& value) {
      if (static_cast<size_t>(index) >= m.data.size()) return false;
      value = m.data[index];
      return true;
    };
  } else {
    static const Table<M> table = tableOf<M>();
    for (const auto& entry : table)
      if (entry.first == path)
        return [get = entry.second](const M& m, double& value) {
          value = get(m);
          return true;
        };
    return {};
  }
}

template <class M>
std::string validNames() {
  if constexpr (std::is_same_v<M, sensor_msgs::JointState>) {
    return "position.<joint>, velocity.<joint>, effort.<joint> (a joint name of the message)";
  } else if constexpr (kHasData<M>) {
    return "data[<index>] (0-based)";
  } else {
    std::string names;
    for (const auto& entry : tableOf<M>()) names += (names.empty() ? "" : ", ") + entry.first;
    return names;
  }
}

}  // namespace

const char* toString(MessageType type) {
  return visitMessageType(type, [](auto tag) {
    return ros::message_traits::DataType<typename decltype(tag)::type>::value();
  });
}

std::optional<MessageType> parseMessageType(const std::string& name) {
  for (MessageType type : kAllTypes)
    if (name == toString(type)) return type;
  return std::nullopt;
}

std::string messageTypeNames() {
  std::string names;
  for (MessageType type : kAllTypes) names += (names.empty() ? "" : ", ") + std::string(toString(type));
  return names;
}

std::string validFields(MessageType type) {
  return visitMessageType(type, [](auto tag) { return validNames<typename decltype(tag)::type>(); });
}

template <class M>
FieldReader<M>::FieldReader(const std::vector<std::string>& paths, const std::string& key) : paths_(paths) {
  for (size_t i = 0; i < paths.size(); ++i) {
    if (kHasOrientation<M> && paths[i].find("orientation.") != std::string::npos) reads_orientation_ = true;
    Getter getter = resolve<M>(paths[i]);
    if (!getter)
      throw Error(ErrorKind::kConfig, key + "[" + std::to_string(i) + "]",
                  "unknown field '" + paths[i] + "' of " + ros::message_traits::DataType<M>::value() +
                      "; valid: " + validNames<M>());
    getters_.push_back(std::move(getter));
  }
}

template <class M>
RejectReason FieldReader<M>::read(const M& msg, Vector& out, std::string& detail) const {
  if constexpr (std::is_same_v<M, sensor_msgs::JointState>) {
    if (const RejectReason why = jointStateProblem(msg, detail); why != RejectReason::kNone) return why;
  }
  if (reads_orientation_)
    if (const RejectReason why = orientationProblem(msg, detail); why != RejectReason::kNone) return why;
  for (size_t i = 0; i < getters_.size(); ++i)
    if (!getters_[i](msg, out(static_cast<long>(i)))) {
      detail = "has no field '" + paths_[i] + "'";
      return RejectReason::kSourceMissing;
    }
  return RejectReason::kNone;
}

void checkFields(MessageType type, const std::vector<std::string>& paths, const std::string& key) {
  visitMessageType(type, [&](auto tag) { FieldReader<typename decltype(tag)::type>(paths, key); });
}

template class FieldReader<Signal>;
template class FieldReader<std_msgs::Float64MultiArray>;
template class FieldReader<sensor_msgs::JointState>;
template class FieldReader<geometry_msgs::PointStamped>;
template class FieldReader<geometry_msgs::Vector3Stamped>;
template class FieldReader<geometry_msgs::TwistStamped>;
template class FieldReader<geometry_msgs::PoseStamped>;
template class FieldReader<geometry_msgs::WrenchStamped>;
template class FieldReader<geometry_msgs::Twist>;
template class FieldReader<nav_msgs::Odometry>;
template class FieldReader<sensor_msgs::Imu>;

}  // namespace reset_uio::ros_io
