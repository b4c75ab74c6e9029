// y_sources / u_sources (input_sources.h) and the field paths of message_fields.h: every
// message type read by its dotted paths, bad paths, types and counts named by the key, a
// JointState without the joint. No ROS master needed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/ros/input_sources.h"
#include "reset_uio/ros/message_fields.h"
#include "reset_uio/ros/node_config.h"

namespace reset_uio::ros_io {
namespace {

template <class M>
Vector readAll(const M& msg, const std::vector<std::string>& paths) {
  const FieldReader<M> reader(paths, "~y_sources[0]/fields");
  Vector out(reader.size());
  std::string detail;
  EXPECT_EQ(reader.read(msg, out, detail), RejectReason::kNone) << detail;
  return out;
}

// The Error field thrown for `yaml` as ~y_sources of a p = `size` y, with its message.
std::pair<std::string, std::string> errorOf(const std::string& yaml, int size = 2) {
  try {
    parseInputSources(YAML::Load(yaml), "y_sources", size, AssemblyRule::kTrigger);
  } catch (const Error& e) {
    return {e.field(), e.what()};
  }
  return {"", ""};
}

TEST(MessageFields, GeometryTypesByTheirOwnNames) {
  geometry_msgs::PointStamped point;
  point.point.x = 1, point.point.y = 2, point.point.z = 3;
  EXPECT_EQ(readAll(point, {"point.z", "point.x"}), (Vector(2) << 3, 1).finished());
  geometry_msgs::Vector3Stamped vector;
  vector.vector.y = -4;
  EXPECT_EQ(readAll(vector, {"vector.y"})(0), -4);
  geometry_msgs::TwistStamped twist;
  twist.twist.linear.x = 0.5, twist.twist.angular.z = -0.25;
  EXPECT_EQ(readAll(twist, {"twist.linear.x", "twist.angular.z"}), (Vector(2) << 0.5, -0.25).finished());
  geometry_msgs::Twist cmd;
  cmd.linear.x = 7;
  EXPECT_EQ(readAll(cmd, {"linear.x", "angular.x"}), (Vector(2) << 7, 0).finished());
  geometry_msgs::WrenchStamped wrench;
  wrench.wrench.force.y = 9, wrench.wrench.torque.z = 10;
  EXPECT_EQ(readAll(wrench, {"wrench.force.y", "wrench.torque.z"}), (Vector(2) << 9, 10).finished());
  // a rotation of 0.3 rad about z: yaw 0.3, roll = pitch = 0 (independently: q = (0, 0, sin, cos) of 0.15)
  geometry_msgs::PoseStamped pose;
  pose.pose.position.y = 11;
  pose.pose.orientation.z = std::sin(0.15), pose.pose.orientation.w = std::cos(0.15);
  const Vector p = readAll(pose, {"pose.position.y", "pose.orientation.yaw", "pose.orientation.roll",
                                  "pose.orientation.pitch", "pose.orientation.w"});
  EXPECT_EQ(p(0), 11);
  EXPECT_NEAR(p(1), 0.3, 1e-15);
  EXPECT_NEAR(p(2), 0.0, 1e-15);
  EXPECT_NEAR(p(3), 0.0, 1e-15);
  EXPECT_EQ(p(4), std::cos(0.15));
  // roll alone: q = (sin, 0, 0, cos) of 0.2 about x
  geometry_msgs::PoseStamped rolled;
  rolled.pose.orientation.x = std::sin(0.2), rolled.pose.orientation.w = std::cos(0.2);
  EXPECT_NEAR(readAll(rolled, {"pose.orientation.roll"})(0), 0.4, 1e-15);
}

TEST(MessageFields, OdometryImuJointStateArrays) {
  nav_msgs::Odometry odom;
  odom.pose.pose.position.x = 1.5, odom.twist.twist.linear.x = 2.5, odom.twist.twist.angular.z = 3.5;
  EXPECT_EQ(readAll(odom, {"pose.pose.position.x", "twist.twist.linear.x", "twist.twist.angular.z"}),
            (Vector(3) << 1.5, 2.5, 3.5).finished());
  sensor_msgs::Imu imu;
  imu.angular_velocity.z = 0.1, imu.linear_acceleration.x = 9.8, imu.orientation.w = 1;
  EXPECT_EQ(readAll(imu, {"angular_velocity.z", "linear_acceleration.x", "orientation.w"}),
            (Vector(3) << 0.1, 9.8, 1).finished());
  sensor_msgs::JointState joints;  // looked up by name: the order may change per message
  joints.name = {"left", "right"};
  joints.position = {1, 2};
  joints.velocity = {3, 4};
  joints.effort = {5, 6};
  const std::vector<std::string> paths{"position.right", "velocity.left", "effort.right"};
  EXPECT_EQ(readAll(joints, paths), (Vector(3) << 2, 3, 6).finished());
  joints.name = {"right", "left"};
  EXPECT_EQ(readAll(joints, paths), (Vector(3) << 1, 4, 5).finished());
  std_msgs::Float64MultiArray array;
  array.data = {4, 5, 6};
  EXPECT_EQ(readAll(array, {"data[2]", "data[0]"}), (Vector(2) << 6, 4).finished());
  Signal signal;
  signal.data = {7, 8};
  EXPECT_EQ(readAll(signal, {"data[1]"})(0), 8);
}

TEST(MessageFields, AMessageWithoutTheFieldIsNoSample) {
  sensor_msgs::JointState joints;
  joints.name = {"left"};
  joints.position = {1};  // velocity left empty, as JointState allows
  const FieldReader<sensor_msgs::JointState> reader({"position.left", "velocity.left", "position.right"}, "k");
  Vector out(3);
  std::string detail;
  EXPECT_EQ(reader.read(joints, out, detail), RejectReason::kSourceMissing);
  EXPECT_EQ(detail, "has no field 'velocity.left'");
  joints.velocity = {2};
  EXPECT_EQ(reader.read(joints, out, detail), RejectReason::kSourceMissing);
  EXPECT_EQ(detail, "has no field 'position.right'");  // no such joint
  const FieldReader<std_msgs::Float64MultiArray> short_array({"data[3]"}, "k");
  std_msgs::Float64MultiArray array;
  array.data = {1, 2, 3};
  EXPECT_EQ(short_array.read(array, out, detail), RejectReason::kSourceMissing);
  EXPECT_EQ(detail, "has no field 'data[3]'");
}

// The yaw of a rotation by `angle` about the unit axis (ax, ay, az), as a quaternion scaled by `scale`.
geometry_msgs::Quaternion rotation(double angle, double ax, double ay, double az, double scale = 1.0) {
  geometry_msgs::Quaternion q;
  q.x = scale * ax * std::sin(angle / 2), q.y = scale * ay * std::sin(angle / 2);
  q.z = scale * az * std::sin(angle / 2), q.w = scale * std::cos(angle / 2);
  return q;
}

// Quaternions as tf2's getRPY reads them: normalised, so a quaternion scaled by 2 gives its
// rotation's yaw (before: 1.72 rad off for yaw 0.3 scaled by 2, the formula assumed |q| = 1);
// no orientation (a zero quaternion, REP 145's Imu with orientation_covariance[0] = -1) is
// rejected as orientation_invalid (before: yaw 0 taken silently, error 0.88-1.72 rad).
TEST(MessageFields, QuaternionsAreNormalisedAndNoOrientationIsRejected) {
  geometry_msgs::PoseStamped pose;
  pose.pose.orientation = rotation(0.3, 0, 0, 1, 2.0);  // yaw 0.3, |q| = 2
  EXPECT_NEAR(readAll(pose, {"pose.orientation.yaw"})(0), 0.3, 1e-15);
  pose.pose.orientation = rotation(-2.5, 0, 0, 1, 0.01);  // |q| = 0.01, still a rotation
  EXPECT_NEAR(readAll(pose, {"pose.orientation.yaw"})(0), -2.5, 1e-14);
  // a tilted rotation: yaw 1.1 then pitch 0.2 then roll -0.4 (ZYX), scaled by 3; the
  // independent composition q = q_z(yaw) q_y(pitch) q_x(roll)
  const double cy = std::cos(0.55), sy = std::sin(0.55), cp = std::cos(0.1), sp = std::sin(0.1);
  const double cr = std::cos(-0.2), sr = std::sin(-0.2);
  nav_msgs::Odometry odom;
  odom.pose.pose.orientation.w = 3 * (cr * cp * cy + sr * sp * sy);
  odom.pose.pose.orientation.x = 3 * (sr * cp * cy - cr * sp * sy);
  odom.pose.pose.orientation.y = 3 * (cr * sp * cy + sr * cp * sy);
  odom.pose.pose.orientation.z = 3 * (cr * cp * sy - sr * sp * cy);
  const Vector rpy = readAll(odom, {"pose.pose.orientation.roll", "pose.pose.orientation.pitch",
                                    "pose.pose.orientation.yaw", "pose.pose.orientation.w"});
  EXPECT_NEAR(rpy(0), -0.4, 1e-14);
  EXPECT_NEAR(rpy(1), 0.2, 1e-14);
  EXPECT_NEAR(rpy(2), 1.1, 1e-14);
  EXPECT_EQ(rpy(3), odom.pose.pose.orientation.w);  // the components as sent

  const FieldReader<geometry_msgs::PoseStamped> yaw({"pose.position.x", "pose.orientation.yaw"}, "k");
  Vector out(2);
  std::string detail;
  pose.pose.orientation = geometry_msgs::Quaternion();  // all zero
  pose.pose.orientation.w = 0.0;
  EXPECT_EQ(yaw.read(pose, out, detail), RejectReason::kOrientationInvalid);
  EXPECT_NE(detail.find("norm 0"), std::string::npos) << detail;
  pose.pose.orientation.z = 1e-9;  // near zero
  EXPECT_EQ(yaw.read(pose, out, detail), RejectReason::kOrientationInvalid);
  pose.pose.orientation.z = std::nan("");
  EXPECT_EQ(yaw.read(pose, out, detail), RejectReason::kOrientationInvalid);
  // no orientation field read: the zero quaternion does not matter
  const FieldReader<geometry_msgs::PoseStamped> position({"pose.position.x"}, "k");
  EXPECT_EQ(position.read(pose, out, detail), RejectReason::kNone);

  sensor_msgs::Imu imu;  // REP 145: no orientation estimate
  imu.orientation_covariance[0] = -1.0;
  imu.orientation.w = 1.0;  // whatever the quaternion says
  imu.angular_velocity.z = 0.5;
  const FieldReader<sensor_msgs::Imu> imu_yaw({"angular_velocity.z", "orientation.yaw"}, "k");
  EXPECT_EQ(imu_yaw.read(imu, out, detail), RejectReason::kOrientationInvalid);
  EXPECT_NE(detail.find("REP 145"), std::string::npos) << detail;
  imu.orientation.w = 0.0;  // and the usual zero quaternion with it
  EXPECT_EQ(imu_yaw.read(imu, out, detail), RejectReason::kOrientationInvalid);
  const FieldReader<sensor_msgs::Imu> rate({"angular_velocity.z"}, "k");  // the rate is still there
  EXPECT_EQ(rate.read(imu, out, detail), RejectReason::kNone);
  EXPECT_EQ(out(0), 0.5);
  imu.orientation_covariance[0] = 0.01;
  imu.orientation = rotation(0.7, 0, 0, 1);
  EXPECT_EQ(imu_yaw.read(imu, out, detail), RejectReason::kNone);
  EXPECT_NEAR(out(1), 0.7, 1e-15);
  EXPECT_STREQ(toString(RejectReason::kOrientationInvalid), "orientation_invalid");
}

// A JointState whose fields would be a guess is rejected as joint_state_malformed: a joint
// named twice (before: the first taken silently, a junk 999 there gave an x̂ error of 1130),
// an array with more or fewer entries than names (before: more positions than names taken).
TEST(MessageFields, DuplicateJointNamesAndLengthMismatchesAreRejected) {
  const FieldReader<sensor_msgs::JointState> reader({"position.right", "velocity.left"}, "k");
  Vector out(2);
  std::string detail;
  sensor_msgs::JointState joints;
  joints.name = {"left", "right"};
  joints.position = {1, 2};
  joints.velocity = {3, 4};
  EXPECT_EQ(reader.read(joints, out, detail), RejectReason::kNone);
  EXPECT_EQ(out, (Vector(2) << 2, 3).finished());

  sensor_msgs::JointState twice = joints;
  twice.name = {"right", "left", "right"};
  twice.position = {999, 1, 2};
  twice.velocity = {5, 3, 4};
  EXPECT_EQ(reader.read(twice, out, detail), RejectReason::kJointStateMalformed);
  EXPECT_NE(detail.find("'right' named twice"), std::string::npos) << detail;
  twice.name = {"left", "right", "left"};  // a duplicate of a joint read second
  EXPECT_EQ(reader.read(twice, out, detail), RejectReason::kJointStateMalformed);

  sensor_msgs::JointState more = joints;
  more.position = {1, 2, 3};  // more positions than names
  EXPECT_EQ(reader.read(more, out, detail), RejectReason::kJointStateMalformed);
  EXPECT_EQ(detail, "position has 3 entries for 2 names");
  sensor_msgs::JointState fewer = joints;
  fewer.velocity = {3};  // fewer velocities than names (not empty)
  EXPECT_EQ(reader.read(fewer, out, detail), RejectReason::kJointStateMalformed);
  EXPECT_EQ(detail, "velocity has 1 entries for 2 names");
  sensor_msgs::JointState effort = joints;
  effort.effort = {1, 2, 3, 4};  // an array not read is still the message's rule
  EXPECT_EQ(reader.read(effort, out, detail), RejectReason::kJointStateMalformed);
  sensor_msgs::JointState empty_effort = joints;  // an empty array is allowed
  EXPECT_EQ(reader.read(empty_effort, out, detail), RejectReason::kNone);
  EXPECT_STREQ(toString(RejectReason::kJointStateMalformed), "joint_state_malformed");
}

TEST(InputSources, ParsesEveryTypeAndKeepsOrder) {
  const InputSourcesConfig c = parseInputSources(YAML::Load(R"(
    y_sources:
      - {topic: a, type: reset_uio/Signal, fields: ["data[0]"]}
      - {topic: b, type: std_msgs/Float64MultiArray, fields: ["data[1]"]}
      - {topic: c, type: sensor_msgs/JointState, fields: [effort.j]}
      - {topic: d, type: geometry_msgs/PointStamped, fields: [point.x]}
      - {topic: e, type: geometry_msgs/Vector3Stamped, fields: [vector.z]}
      - {topic: f, type: geometry_msgs/TwistStamped, fields: [twist.angular.y]}
      - {topic: g, type: geometry_msgs/PoseStamped, fields: [pose.orientation.yaw]}
      - {topic: h, type: geometry_msgs/WrenchStamped, fields: [wrench.torque.x], trigger: true}
      - {topic: i, type: geometry_msgs/Twist, fields: [linear.y]}
      - {topic: j, type: nav_msgs/Odometry, fields: [twist.twist.linear.x], wait: false}
      - {topic: k, type: sensor_msgs/Imu, fields: [angular_velocity.x, orientation.roll]}
    source_timeout: 0.2
  )"), "y_sources", 12, AssemblyRule::kTrigger);
  ASSERT_EQ(c.sources.size(), 11u);
  EXPECT_EQ(c.rule, AssemblyRule::kTrigger);
  EXPECT_EQ(c.trigger, 7);
  EXPECT_DOUBLE_EQ(c.timeout, 0.2);
  EXPECT_EQ(c.sources[9].type, MessageType::kOdometry);
  EXPECT_FALSE(c.sources[9].wait);
  EXPECT_EQ(c.sources[10].key, "~y_sources[10]");
  EXPECT_EQ(c.sources[10].fields[1], "orientation.roll");
  for (const SourceSpec& s : c.sources) EXPECT_EQ(parseMessageType(toString(s.type)), s.type);
}

TEST(InputSources, AbsentIsSignalAndURuleFollowsTrigger) {
  EXPECT_TRUE(parseInputSources(YAML::Load("{}"), "y_sources", 2, AssemblyRule::kTrigger).empty());
  EXPECT_TRUE(parseInputSources(YAML::Load("{y_sources: []}"), "y_sources", 2, AssemblyRule::kTrigger).empty());
  const char* two = "{u_sources: [{topic: a, type: geometry_msgs/Twist, fields: [linear.x]},"
                    " {topic: b, type: geometry_msgs/Twist, fields: [angular.z]%s}]}";
  char text[256];
  std::snprintf(text, sizeof text, two, "");
  EXPECT_EQ(parseInputSources(YAML::Load(text), "u_sources", 2, AssemblyRule::kUpdate).rule, AssemblyRule::kUpdate);
  std::snprintf(text, sizeof text, two, ", trigger: true");
  const InputSourcesConfig u = parseInputSources(YAML::Load(text), "u_sources", 2, AssemblyRule::kUpdate);
  EXPECT_EQ(u.rule, AssemblyRule::kTrigger);
  EXPECT_EQ(u.trigger, 1);
}

TEST(InputSources, ErrorsNameTheKey) {
  auto [key, what] = errorOf("{y_sources: [{topic: odom, type: nav_msgs/Odometry, fields: [twist.linear.x, twist.twist.linear.y]}]}");
  EXPECT_EQ(key, "~y_sources[0]/fields[0]");
  EXPECT_NE(what.find("unknown field 'twist.linear.x' of nav_msgs/Odometry; valid: pose.pose.position.x"),
            std::string::npos) << what;
  EXPECT_NE(what.find("twist.twist.angular.z"), std::string::npos) << what;
  std::tie(key, what) = errorOf("{y_sources: [{topic: a, type: nav_msgs/Odometry, fields: [pose.pose.position.x]},"
                                " {topic: j, type: sensor_msgs/JointState, fields: [speed.wheel]}]}");
  EXPECT_EQ(key, "~y_sources[1]/fields[0]");
  EXPECT_NE(what.find("position.<joint>"), std::string::npos) << what;
  EXPECT_EQ(errorOf("{y_sources: [{topic: a, type: std_msgs/Float64MultiArray, fields: ['data[-1]', x]}]}").first,
            "~y_sources[0]/fields[0]");
  std::tie(key, what) = errorOf("{y_sources: [{topic: a, type: nav_msgs/Odom, fields: [x]}]}");
  EXPECT_EQ(key, "~y_sources[0]/type");
  EXPECT_NE(what.find("sensor_msgs/Imu"), std::string::npos) << what;
  std::tie(key, what) = errorOf("{y_sources: [{topic: a, type: nav_msgs/Odometry, fields: [pose.pose.position.x]}]}");
  EXPECT_EQ(key, "~y_sources");  // one entry for p = 2
  EXPECT_NE(what.find("the fields give 1 entries; the observer's y has p = 2"), std::string::npos) << what;
  EXPECT_EQ(errorOf("{y_sources: [{type: geometry_msgs/Twist, fields: [linear.x, linear.y]}]}").first,
            "~y_sources[0]/topic");
  EXPECT_EQ(errorOf("{y_sources: [{topic: a, type: geometry_msgs/Twist}]}").first, "~y_sources[0]/fields");
  EXPECT_EQ(errorOf("{y_sources: [{topic: a, type: geometry_msgs/Twist, fields: []}]}").first, "~y_sources[0]/fields");
  EXPECT_EQ(errorOf("{y_sources: [{topic: a, type: geometry_msgs/Twist, fields: [linear.x, linear.y], tigger: true}]}").first,
            "~y_sources[0]");
  EXPECT_EQ(errorOf("{y_sources: [{topic: a, type: geometry_msgs/Twist, fields: [linear.x], trigger: true},"
                    " {topic: b, type: geometry_msgs/Twist, fields: [linear.y], trigger: true}]}").first,
            "~y_sources");
  EXPECT_EQ(errorOf("{y_sources: {topic: a}}").first, "~y_sources");
  EXPECT_EQ(errorOf("{y_sources: [{topic: a, type: geometry_msgs/Twist, fields: [linear.x, linear.y]}],"
                    " source_timeout: -1}").first, "~source_timeout");
}

TEST(InputSources, OdometryExampleAndNodeConfig) {
  const YAML::Node example = YAML::LoadFile(RUIO_SOURCE_DIR "/config/odometry_inputs_example.yaml");
  const InputSourcesConfig y = parseInputSources(example, "y_sources", 3, AssemblyRule::kTrigger);
  ASSERT_EQ(y.sources.size(), 2u);
  EXPECT_EQ(y.sources[0].topic, "odom");
  EXPECT_EQ(y.sources[1].type, MessageType::kJointState);
  EXPECT_EQ(y.trigger, 0);
  const InputSourcesConfig u = parseInputSources(example, "u_sources", 2, AssemblyRule::kUpdate);
  ASSERT_EQ(u.sources.size(), 1u);
  EXPECT_EQ(u.sources[0].type, MessageType::kTwist);
  EXPECT_EQ(u.rule, AssemblyRule::kUpdate);
  // the paper example (p = 2, q = 1) through parseNodeConfig, as the rostest loads it
  YAML::Node root = YAML::LoadFile(RUIO_SOURCE_DIR "/config/paper_example_observer.yaml");
  for (const auto& kv : YAML::LoadFile(RUIO_SOURCE_DIR "/config/paper_example_node.yaml"))
    root[kv.first.as<std::string>()] = kv.second;
  EXPECT_TRUE(parseNodeConfig(root).y_sources.empty());
  root["y_sources"] = YAML::Load("[{topic: odom, type: nav_msgs/Odometry, fields: [pose.pose.position.x]},"
                                 " {topic: joints, type: sensor_msgs/JointState, fields: [position.y2]}]");
  const NodeConfig c = parseNodeConfig(root);
  EXPECT_EQ(c.y_sources.sources.size(), 2u);
  EXPECT_TRUE(c.u_sources.empty());
  root["u_sources"] = YAML::Load("[{topic: u, type: geometry_msgs/Twist, fields: [linear.x, linear.y]}]");
  try {
    parseNodeConfig(root);
    ADD_FAILURE() << "two u entries for q = 1";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "~u_sources");
    EXPECT_NE(std::string(e.what()).find("u has q = 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace reset_uio::ros_io
