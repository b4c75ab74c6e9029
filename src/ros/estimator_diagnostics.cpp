#include "reset_uio/ros/estimator_diagnostics.h"

#include <cmath>
#include <numeric>

#include "reset_uio/core/model/reset_law.h"
#include "reset_uio/core/observer/vertex_supervisor.h"

namespace reset_uio::ros_io {

namespace {
constexpr double kStaleSeconds = 2.0;
}

EstimatorDiagnostics::EstimatorDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                                           const SampledEstimator& est,
                                           const DiagnosisOutputs& diagnosis)
    : est_(est), diagnosis_(diagnosis), updater_(nh, pnh) {
  updater_.setHardwareID("none");
  // diagnostic_updater prefixes the node's name ("reset_uio: inputs" for the node reset_uio).
  updater_.add("inputs", this, &EstimatorDiagnostics::inputs);
  updater_.add("observer", this, &EstimatorDiagnostics::observer);
  updater_.add("design", this, &EstimatorDiagnostics::design);
  updater_.add("fault", this, &EstimatorDiagnostics::fault);
}

void EstimatorDiagnostics::update() {
  const ros::Time now = ros::Time::now();
  // Updater::update() waits for its next slot in ROS time, which after a jump back lies
  // up to a whole bag pass ahead: publish now, and the slots restart from the new time.
  if (now < last_update_)
    updater_.force_update();
  else
    updater_.update();
  last_update_ = now;
}

void EstimatorDiagnostics::inputs(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const ros::Time now = ros::Time::now();
  const double window = last_report_.isZero() ? 0.0 : (now - last_report_).toSec();
  const double y_rate = window > 0.0 ? (y_count_ - y_count_prev_) / window : 0.0;
  const double u_rate = window > 0.0 ? (u_count_ - u_count_prev_) / window : 0.0;
  const int total = std::accumulate(rejected_.begin(), rejected_.end(), 0) -
                    rejected_[static_cast<int>(RejectReason::kGap)] + time_jumps_back_ +
                    static_cast<int>(source_ahead_);
  status.add("y rate (Hz)", y_rate);
  status.add("u rate (Hz)", u_rate);
  status.add("y received", y_count_);
  status.add("u received", u_count_);
  for (int r = 1; r < kRejectReasonCount; ++r)
    status.add(std::string("rejected ") + toString(static_cast<RejectReason>(r)), rejected_[r]);
  status.add("rejected time_jump_back", time_jumps_back_);
  status.add("y dropped", y_gaps_.dropped());
  status.add("stamped_on_arrival", stamped_on_arrival_);
  status.add("source_wait_timeouts", source_timeouts_);
  status.add("source_ahead", source_ahead_);
  status.add("late_input", late_input_);
  status.add("y held for u", held_outputs_);
  const double since_y = (now - last_y_).toSec();  // < 0 after ROS time went back
  if (y_count_ == 0 || std::abs(since_y) > kStaleSeconds)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no y samples");
  else if (total > rejected_total_prev_)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "rejecting samples (see counts)");
  else if (y_gaps_.dropped() > y_dropped_prev_)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   "y samples lost before the node (header.seq gaps: see y dropped)");
  else if (late_input_ > late_input_prev_)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   "u later than sync_timeout: y flowed with the u held so far (see late_input)");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "receiving samples");
  y_count_prev_ = y_count_;
  u_count_prev_ = u_count_;
  rejected_total_prev_ = total;
  y_dropped_prev_ = y_gaps_.dropped();
  late_input_prev_ = late_input_;
  last_report_ = now;
}

void EstimatorDiagnostics::observer(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const SupervisorOptions& o = est_.options().supervisor;
  status.add("initialized", est_.initialized());
  status.add("reset count", est_.supervisor().resetCount());
  const double since = est_.lastTime() - est_.lastResetTime();
  status.add("time since last reset (s)", std::isfinite(since) ? since : -1.0);
  status.add("time since start (s)", est_.timeSinceStart());
  status.add("reset law", describe(o.law));
  status.add("epsilon", o.epsilon);
  status.add("enable_reset", o.enable_reset);
  status.add("rearm on fresh entry", o.rearm == TauRearm::kFreshEntry);
  status.add("noise sigma", est_.options().noise_sigma);
  status.add("noise sigma auto", est_.options().noise_sigma_auto);
  if (const NoiseEstimator* noise = est_.noiseEstimator()) {
    status.add("noise sigma estimate", noise->sigma());  // 0 until valid
    status.add("noise sigma estimate valid", noise->valid());
    status.add("noise sigma transient over", noise->transientOver());
    status.add("noise sigma samples used", noise->samplesUsed());
  }
  status.add("reset floor", o.v_floor);
  status.add("resets suppressed by floor", est_.suppressedByFloor());
  status.add("min reset interval (s)", o.min_reset_interval);
  status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                 est_.initialized() ? "running" : "waiting for the first y");
}

void EstimatorDiagnostics::design(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const ResetDesign& r = est_.config().reset;
  status.add("lambda_f", r.lambda_f);
  status.add("lambda_j", r.lambda_j);
  status.add("tau_j", r.tau_j);
  status.add("LMI margin", r.margin);
  status.add("max Re eig(N)", spectralAbscissa(est_.config().cuio.N));
  status.add("vertices", est_.supervisor().vertices().cols());
  status.add("law proven", isProven(est_.options().supervisor.law));
  if (!design_check_failures_.empty()) {
    status.add("check failures", design_check_failures_);
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "the observer fails ruio_design check (running by allow_unchecked_design)");
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "R-UIO design loaded");
  }
}

void EstimatorDiagnostics::fault(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const ResidualStatus& s = diagnosis_.detector().status();
  status.add("residual norm", s.residual_norm);
  status.add("threshold", s.threshold);
  status.add("certified bound", diagnosis_.residualBound());
  status.add("judged", s.judged);
  status.add("alarm", s.active);
  status.add("alarm since (s)", std::isfinite(s.since) ? s.since : -1.0);
  status.add("alarms", s.alarms);
  if (s.active)
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "fault alarm: the residual exceeds its threshold");
  else if (s.ratio > 1.0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "residual above its threshold (not yet for the hold time)");
  else if (diagnosis_.hasSample() && !s.judged)
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "no fault judged yet: noise sigma not yet estimated");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "no fault");
}

}  // namespace reset_uio::ros_io
