#include "reset_uio/ros/message_fields.h"

#include <cmath>
#include <type_traits>
#include <utility>

#include <ros/message_traits.h>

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

// x, y, z, w and the ZYX Euler angles (tf2 Matrix3x3::getRPY for a unit quaternion)
Table<geometry_msgs::Quaternion> quaternion() {
  using Q = geometry_msgs::Quaternion;
  Table<Q> t = xyz<Q>();
  t.emplace_back("w", [](const Q& q) { return q.w; });
  t.emplace_back("roll", [](const Q& q) {
    return std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
  });
  t.emplace_back("pitch", [](const Q& q) {
    const double s = 2.0 * (q.w * q.y - q.z * q.x);
    return std::asin(s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s));
  });
  t.emplace_back("yaw", [](const Q& q) {
    return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  });
  return t;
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
    Getter getter = resolve<M>(paths[i]);
    if (!getter)
      throw Error(ErrorKind::kConfig, key + "[" + std::to_string(i) + "]",
                  "unknown field '" + paths[i] + "' of " + ros::message_traits::DataType<M>::value() +
                      "; valid: " + validNames<M>());
    getters_.push_back(std::move(getter));
  }
}

template <class M>
bool FieldReader<M>::read(const M& msg, Vector& out, std::string& missing) const {
  for (size_t i = 0; i < getters_.size(); ++i)
    if (!getters_[i](msg, out(static_cast<long>(i)))) {
      missing = paths_[i];
      return false;
    }
  return true;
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
