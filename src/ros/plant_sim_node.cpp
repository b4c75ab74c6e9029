#include "reset_uio/ros/plant_sim_node.h"

#include <rosgraph_msgs/Clock.h>

#include "reset_uio/Signal.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/io/fault_io.h"
#include "reset_uio/core/io/signal_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/input/stamp_check.h"
#include "reset_uio/core/io/yaml_fields.h"
#include "reset_uio/ros/msg_conversions.h"
#include "reset_uio/ros/param_tree.h"

namespace reset_uio::ros_io {

namespace {
const char* kRoot = "~";

// plant.yaml as the tools read it (unknown keys refused), or only A, B, C, D among the params.
LinearSystem plantFrom(const YAML::Node& params) {
  const std::string file = readString(params, "plant_file", kRoot, "");
  return file.empty() ? parseLinearSystem(params, "") : loadPlantConfig(file).sys;
}
}  // namespace

PlantSimNode::PlantSimNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  // _params_file:= (rosrun): the simulation params (u, v, x0, ...) from a file, as a launch file's
  // <rosparam> loads them; params on the server win
  const YAML::Node params = withParamFiles(paramTree(pnh_), {"params_file"});
  const LinearSystem sys = plantFrom(params);
  rate_ = readPositive(params, "rate", kRoot, rate_);
  const Vector x0 = params["x0"] ? readVector(params, "x0", kRoot, sys.n()) : Vector::Zero(sys.n());
  const double sigma = readDouble(params, "noise_sigma", kRoot, 0.0);
  const int seed = readInt(params, "seed", kRoot, 1);
  plant_.emplace(sys, 1.0 / rate_, x0, sigma, static_cast<unsigned long>(seed));
  u_ = parseSignalGenerator(params["u"], "~u", sys.q());
  v_ = parseSignalGenerator(params["v"], "~v", sys.m());
  faults_ = parseFaultInjector(params, kRoot, sys.q(), sys.p());
  duration_ = readDouble(params, "duration", kRoot, 0.0);
  start_time_ = readPositive(params, "start_time", kRoot, start_time_);
  if (!(start_time_ + std::max(0.0, duration_) <= kMaxStampSeconds))  // every stamp fits ros::Time
    throw Error(ErrorKind::kConfig, "~start_time",
                "start_time + duration must be at most " + std::to_string(kMaxStampSeconds) + " s (ros::Time)");
  time_scale_ = readPositive(params, "time_scale", kRoot, time_scale_);
  start_delay_ = readDouble(params, "start_delay", kRoot, 0.0);
  wait_for_subscribers_ = readInt(params, "wait_for_subscribers", kRoot, 0);
  frame_id_ = readString(params, "frame_id", kRoot, frame_id_);
  publish_clock_ = readBool(params, "publish_clock", kRoot, publish_clock_);  // a typo is an error, not false

  if (publish_clock_) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  u_pub_ = nh_.advertise<Signal>("u", 100);
  y_pub_ = nh_.advertise<Signal>("y", 100);
  state_pub_ = pnh_.advertise<Signal>("true_state", 100);
  v_pub_ = pnh_.advertise<Signal>("unknown_input", 100);
  fault_pub_ = pnh_.advertise<Signal>("fault_active", 100);
}

void PlantSimNode::publishClock(const ros::Time& stamp) {
  rosgraph_msgs::Clock clock;
  clock.clock = stamp;
  clock_pub_.publish(clock);
}

void PlantSimNode::waitForSubscribers() {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && static_cast<int>(y_pub_.getNumSubscribers()) < wait_for_subscribers_ &&
         ros::WallTime::now() < deadline) {
    if (publish_clock_) publishClock(ros::Time(start_time_));
    ros::WallDuration(0.05).sleep();
  }
  if (y_pub_.getNumSubscribers() < static_cast<uint32_t>(wait_for_subscribers_))
    ROS_WARN("plant_sim_node: starting with %u < %d subscribers on %s", y_pub_.getNumSubscribers(),
             wait_for_subscribers_, y_pub_.getTopic().c_str());
  const ros::WallTime delay_end = ros::WallTime::now() + ros::WallDuration(std::max(0.0, start_delay_));
  while (ros::ok() && ros::WallTime::now() < delay_end) {
    if (publish_clock_) publishClock(ros::Time(start_time_));
    ros::WallDuration(0.02).sleep();
  }
}

void PlantSimNode::publishSample(const ros::Time& stamp, double t, const Vector& u, const Vector& v) {
  Signal msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame_id_;
  msg.data = toStd(u);
  u_pub_.publish(msg);
  msg.data = toStd(v);
  v_pub_.publish(msg);
  msg.data = toStd(plant_->state());
  state_pub_.publish(msg);
  msg.data = {faults_.activeAt(t) ? 1.0 : 0.0};
  fault_pub_.publish(msg);
  msg.data = toStd(faults_.sensorOutput(t, plant_->output()));
  y_pub_.publish(msg);  // last: u_k is on its way before y_k
}

void PlantSimNode::run() {
  waitForSubscribers();
  const double h = 1.0 / rate_;
  const double t0 = publish_clock_ ? start_time_ : ros::Time::now().toSec();
  const ros::WallTime wall0 = ros::WallTime::now();
  ROS_INFO("plant_sim_node: simulating at %.1f Hz from t0 = %.3f s%s", rate_, t0,
           publish_clock_ ? " (publishing /clock)" : "");
  for (long k = 0; ros::ok(); ++k) {
    const double t = k * h;                          // seconds since t0
    if (duration_ > 0.0 && t > duration_ + 1e-9) break;
    if (!(t0 + t <= kMaxStampSeconds)) {  // ros::Time(double) would throw beyond
      ROS_ERROR("plant_sim_node: t = %.0f s is beyond what ros::Time holds: stopping", t0 + t);
      break;
    }
    const ros::Time stamp(t0 + t);
    if (publish_clock_) {
      publishClock(stamp);
      const ros::WallTime due = wall0 + ros::WallDuration(t / time_scale_);
      if (due > ros::WallTime::now()) (due - ros::WallTime::now()).sleep();
    } else {
      while (ros::ok() && ros::Time::now() < stamp) ros::Duration(std::min(h, (stamp - ros::Time::now()).toSec())).sleep();
    }
    const Vector u = u_.at(t), v = v_.at(t);
    publishSample(stamp, t, u, v);                    // the commanded u, the faulty y
    plant_->step(faults_.actuatorInput(t, u), v);     // x_{k+1} = Φ x_k + Γ₀ [u_k + f(t_k); v_k]
    ros::spinOnce();
  }
}

}  // namespace reset_uio::ros_io
