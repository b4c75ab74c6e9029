#pragma once
// /diagnostics of reset_uio_node (diagnostic_updater), four statuses, named "NODE: inputs",
// "NODE: observer", "NODE: design", "NODE: fault" (the updater prefixes the node's name; "reset_uio: ..."
// for the default name):
//   "reset_uio: inputs"    y and u rates (Hz, ROS time), rejected samples by reason
//                          (RejectReason names, plus time_jump_back), "y dropped" (holes in
//                          header.seq: lost before the callback, sequence_gaps.h),
//                          stamped_on_arrival, source_wait_timeouts, source_ahead
//                          (input_sources.h); WARN
//                          while samples are being rejected or dropped or no y arrived for
//                          2 s, OK otherwise; late_input (y's that flowed after waiting
//                          sync_timeout for their u: WARN while it grows) and "y held for
//                          u" (waiting now), input_sync.h
//   "reset_uio: observer"  initialised, reset count, time since last reset, law, epsilon
//   "reset_uio: design"    lambda_f, lambda_j, tau_j, margin, max Re eig(N), vertex count;
//                          ERROR naming the failed checks when the observer fails
//                          `ruio_design check` and runs by allow_unchecked_design
//   "reset_uio: fault"     the residual detector (diagnosis_outputs.h): ||r||, threshold,
//                          bound, alarms; ERROR while the alarm is on, WARN while ||r||
//                          is above the threshold but not yet for the hold time, OK else
// update() publishes at the updater's period of ROS time and keeps doing so when ROS time
// goes back (rosbag play --loop): diagnostic_updater alone would wait for the old time.
#include <array>
#include <string>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include "reset_uio/core/diagnosis/diagnosis_outputs.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/ros/sequence_gaps.h"

namespace reset_uio::ros_io {

class EstimatorDiagnostics {
 public:
  EstimatorDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& pnh, const SampledEstimator& est,
                       const DiagnosisOutputs& diagnosis);

  void countY(const ros::Time& now) { ++y_count_; last_y_ = now; }
  void countU() { ++u_count_; }
  void countRejected(RejectReason reason) { ++rejected_[static_cast<int>(reason)]; }
  void countTimeJumpBack() { ++time_jumps_back_; }
  // input_sources.h: samples stamped with their arrival time, y waits that timed out
  void countStampedOnArrival() { ++stamped_on_arrival_; }
  void countSourceTimeout() { ++source_timeouts_; }
  void countSourceAhead() { ++source_ahead_; }  // a held source sample beyond max_future
  void countLateInput() { ++late_input_; }
  void setHeldOutputs(std::size_t held) { held_outputs_ = static_cast<long>(held); }
  long lateInput() const { return late_input_; }
  // Holes in y's header.seq, per publishing node (MessageEvent::getPublisherName).
  void countSequence(const std::string& publisher, uint32_t seq) { y_gaps_.observe(publisher, seq); }
  void setDesignCheckFailures(const std::string& failures) { design_check_failures_ = failures; }
  int rejected(RejectReason reason) const { return rejected_[static_cast<int>(reason)]; }
  void update();
  void forceUpdate() { updater_.force_update(); }

 private:
  void inputs(diagnostic_updater::DiagnosticStatusWrapper& status);
  void observer(diagnostic_updater::DiagnosticStatusWrapper& status);
  void design(diagnostic_updater::DiagnosticStatusWrapper& status);
  void fault(diagnostic_updater::DiagnosticStatusWrapper& status);

  const SampledEstimator& est_;
  const DiagnosisOutputs& diagnosis_;
  diagnostic_updater::Updater updater_;
  std::array<int, kRejectReasonCount> rejected_{};
  int time_jumps_back_ = 0;
  long stamped_on_arrival_ = 0, source_timeouts_ = 0, source_ahead_ = 0;
  long late_input_ = 0, late_input_prev_ = 0, held_outputs_ = 0;
  long y_count_ = 0, u_count_ = 0, y_count_prev_ = 0, u_count_prev_ = 0;
  int rejected_total_prev_ = 0;
  SequenceGaps y_gaps_;
  long y_dropped_prev_ = 0;
  std::string design_check_failures_;
  ros::Time last_y_, last_report_, last_update_;
};

}  // namespace reset_uio::ros_io
