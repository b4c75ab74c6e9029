#pragma once
// plant_sim_node: the plant (general-sys) simulated by exact discretisation (SampledPlant)
// at ~rate Hz, for demos and tests. Private params:
//   plant_file: path of plant.yaml (loadPlantConfig), or the plant's A, B, C, D as params
//   rate: 100   x0: [..] (default 0)   noise_sigma: 0 (std of white noise on y)   seed: 1
//   u: {type: constant|step|sine|random_walk, ...}   v: {...}   (signal_generator.h)
//   duration: 0 (s of ROS time, 0 = forever)   start_time: 1.0 (s, with publish_clock)
//   publish_clock: false   time_scale: 1.0   (drive /clock itself: sim time at time_scale × wall)
//   wait_for_subscribers: 0   start_delay: 0 (wall s)   wait for that many subscribers on y
//   frame_id: plant
//   actuator_fault: {entry: 0, type: bias|ramp, value: .., start: .., end: ..}
//   sensor_fault:   {entry: 0, type: bias|drift|stuck, value: .., start: .., end: ..}
//     (fault_injection.h; absent = none): entry 0-based into u / y, start and end in s since
//     the first sample (t = k/rate), end optional; value is the bias or the slope per second
//     (ramp, drift), stuck takes none and freezes y_entry at its reading at start.
//     The actuator fault enters the plant's input only: the published u stays the commanded
//     one (the observer does not know f). The sensor fault acts on the published y (the
//     noise is added first, so stuck repeats a noisy reading).
// Publishes u, y (reset_uio/Signal, stamped t_k = t_0 + k/rate), ~true_state (x_k, Signal),
// ~unknown_input (v_k, Signal) and ~fault_active (Signal, data [1] while a fault acts at
// t_k, else [0]: the truth for tests). Sample k carries u_k and y_k = C x_k; u_k, v_k and the
// actuator fault f(t_k) hold over [t_k, t_{k+1}] (ZOH), matching the estimator's held input.
#include <optional>

#include <ros/ros.h>

#include "reset_uio/core/simulation/fault_injection.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/simulation/signal_generator.h"

namespace reset_uio::ros_io {

class PlantSimNode {
 public:
  // Throws reset_uio::Error naming the key on bad params, before advertising.
  PlantSimNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  void run();  // blocks until shutdown or `duration`

 private:
  void waitForSubscribers();
  void publishSample(const ros::Time& stamp, double t, const Vector& u, const Vector& v);
  void publishClock(const ros::Time& stamp);

  ros::NodeHandle nh_, pnh_;
  std::optional<SampledPlant> plant_;
  SignalGenerator u_, v_;
  FaultInjector faults_;
  double rate_ = 100.0, duration_ = 0.0, start_time_ = 1.0, time_scale_ = 1.0, start_delay_ = 0.0;
  bool publish_clock_ = false;
  int wait_for_subscribers_ = 0;
  std::string frame_id_ = "plant";
  ros::Publisher u_pub_, y_pub_, state_pub_, v_pub_, fault_pub_, clock_pub_;
};

}  // namespace reset_uio::ros_io
