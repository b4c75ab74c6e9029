#pragma once
// The stamp of a sample that carries none (a type without a header, Float64MultiArray or
// Twist, or a zero header stamp): its arrival time on the receiver's clock (the node's ROS
// time), made strictly increasing. Under /use_sim_time ROS time moves in /clock steps (20 Hz
// for a bag played with --clock at its default rate): several arrivals share one ROS time,
// and a u stamped with it would be refused as input_stamp_not_increasing. So the stamp is
// the last ROS time seen plus the steady time elapsed since that ROS time was first seen
// (the steady clock offset onto ROS time), and at least kMinArrivalStep after the previous
// stamp; under wall time, where ROS time changes at every arrival, it is the ROS time
// itself. ROS time going back (a looping bag) starts over. ROS-free; never throws.
namespace reset_uio {

// 1 µs: above the 1 ns match of held_input.h, below any sample period in use.
constexpr double kMinArrivalStep = 1e-6;

class ArrivalStamps {
 public:
  // ros_now: the receiver's clock (s); steady_now: a monotonic clock (s) read with it.
  double stamp(double ros_now, double steady_now);

 private:
  bool anchored_ = false;
  double ros_anchor_ = 0.0, steady_anchor_ = 0.0;  // a ROS time and when it was first seen
  double last_ = 0.0;                               // the previous stamp given
};

}  // namespace reset_uio
