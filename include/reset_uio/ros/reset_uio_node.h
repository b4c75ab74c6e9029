#pragma once
// reset_uio_node: the thin ROS face of SampledEstimator (the very observer + supervisor the
// offline tools run). On each y (reset_uio/Signal) it passes the sample with the u held
// since the previous y (held_input.h) to the estimator and publishes what it did:
//   ~estimate, ~baseline_estimate (StateEstimate), ~reset_events (ResetEvent),
//   ~kalman_estimate, ~gdm_estimate (StateEstimate; with `kalman: true`: the Kalman
//   baselines of kalman_baselines.h on the samples the estimator accepted),
//   ~lyapunov (LyapunovValues, with the vertex errors e_vi), ~design (DesignSummary,
//   latched), ~markers, /diagnostics, optional tf; the fault-diagnosis outputs of
//   diagnosis_outputs.h: ~unknown_input_estimate (Signal, v̂ over [t_{k-1}, t_k], stamped
//   t_{k-1} as the plant's held v_{k-1}), ~residual (Signal, r = y - C x̂ at the y stamp),
//   ~fault (FaultStatus, latched, per sample) and the "fault" status on /diagnostics.
//   ~estimate and ~baseline_estimate carry the certified intervals x_lower, x_upper. Services: ~reinitialize. dynamic_reconfigure: cfg/ResetUIO.cfg.
// Input checks before the estimator's own: stamp far ahead of ROS time (> ~max_future s,
// also while ROS time is 0: stamp_check.h),
// ROS time jumping backwards (reinitialises, e.g. a looping rosbag), a u stamp that does not
// advance (input_stamp_not_increasing); a zero stamp means "now". Time is ROS time (/use_sim_time works).
// y lost before the callback shows as "y dropped" (header.seq holes); /diagnostics keeps
// coming when ROS time goes back; a refused dynamic_reconfigure field keeps its effective
// value (reconfigure_guard.h).
// Latency (issue 17 item 5): on each y, ~estimate goes out first, right after the estimator
// step; the diagnosis and Kalman followers, the other messages (each built only for a
// subscriber, ~fault also on a change), tf and the marker history come after it. The
// ~markers and /diagnostics timers run on their own callback queue and thread, so they never
// sit in front of a y callback; state_mutex_ serialises them with the callbacks that change
// the estimator (u, y, ~reinitialize, dynamic_reconfigure), and ~markers is serialised and
// sent outside it.
#include <memory>
#include <mutex>
#include <optional>

#include <dynamic_reconfigure/server.h>
#include <ros/callback_queue.h>
#include <ros/spinner.h>
#include <ros/ros.h>

#include "reset_uio/Reinitialize.h"
#include "reset_uio/ResetUIOConfig.h"
#include "reset_uio/Signal.h"
#include "reset_uio/core/diagnosis_outputs.h"
#include "reset_uio/core/held_input.h"
#include "reset_uio/core/kalman_baselines.h"
#include "reset_uio/core/sampled_estimator.h"
#include "reset_uio/ros/estimator_diagnostics.h"
#include "reset_uio/ros/node_config.h"
#include "reset_uio/ros/state_transform.h"
#include "reset_uio/ros/vertex_markers.h"

namespace reset_uio::ros_io {

class ResetUioNode {
 public:
  // Loads and checks every param first, and the observer as `ruio_design check` does
  // (unless allow_unchecked_design); throws reset_uio::Error naming the key, before any
  // topic is subscribed or advertised.
  ResetUioNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~ResetUioNode();  // stops the timer thread before the members it reads go

 private:
  void onU(const Signal::ConstPtr& msg);      // handleU/handleY inside a catch-all (no
  void onY(const Signal::ConstPtr& msg);      // exception leaves a callback)
  // t: the sample's stamp in seconds (stampOf: a zero stamp is the arrival time)
  void handleU(double t, const Vector& u);
  void handleY(double t, const Vector& y);
  void onReconfigure(ResetUIOConfig& config, uint32_t level);
  bool onReinitialize(Reinitialize::Request& req, Reinitialize::Response& res);
  void onMarkerTimer(const ros::TimerEvent&);          // timer thread
  void onDiagnosticsTimer(const ros::WallTimerEvent&);  // timer thread
  void startTimers();
  void onYEvent(const ros::MessageEvent<const Signal>& event);  // counts seq holes, then onY

  double stampOf(const Signal& msg) const;       // seconds; zero stamp → now
  bool stampInFuture(double t, const char* topic);
  void checkTimeJump();
  void reject(const EstimatorStep& step, const char* topic);
  // ~estimate first, then the followers (diagnosis, Kalman) and every other output
  void publish(const EstimatorStep& step, const Sample& sample);
  void publishResets(const EstimatorStep& step, const std_msgs::Header& header);  // ~reset_events
  void publishDiagnosis(const EstimatorStep& step, const std_msgs::Header& header);
  void logResetSummary(const ResetRecord& last, int new_resets);  // throttled INFO
  void publishDesign();
  void restartViews();

  ros::NodeHandle nh_, pnh_;
  NodeConfig config_;
  SampledEstimator estimator_;
  DiagnosisOutputs diagnosis_;
  double t_prev_ = 0.0;              // t_{k-1}: the stamp of v̂ over [t_{k-1}, t_k]
  bool fault_published_ = false, fault_published_active_ = false;  // the last ~fault sent
  std::unique_ptr<KalmanBaselines> kalman_;  // null unless `kalman: true`
  HeldInput held_input_;
  bool publish_baseline_;
  ros::Time last_now_;
  int resets_since_summary_ = 0;     // resets since the last INFO summary
  ros::WallTime last_reset_summary_;  // zero: none yet
  EstimatorDiagnostics diagnostics_;
  StateTransformPublisher tf_;
  VertexMarkers markers_;
  ros::Publisher estimate_pub_, baseline_pub_, reset_pub_, lyapunov_pub_, design_pub_, marker_pub_;
  ros::Publisher kalman_pub_, gdm_pub_;
  ros::Publisher unknown_input_pub_, residual_pub_, fault_pub_;
  ros::Subscriber u_sub_, y_sub_;
  ros::ServiceServer reinit_srv_;
  std::unique_ptr<dynamic_reconfigure::Server<ResetUIOConfig>> reconfigure_;
  // Declared last, destroyed first: the thread stops before the timers, the queue and the
  // state it reads.
  std::mutex state_mutex_;  // estimator, diagnosis, diagnostics counters, markers
  ros::CallbackQueue timer_queue_;
  ros::Timer marker_timer_;
  ros::WallTimer diagnostics_timer_;
  std::unique_ptr<ros::AsyncSpinner> timer_spinner_;
};

}  // namespace reset_uio::ros_io
