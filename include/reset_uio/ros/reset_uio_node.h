#pragma once
// reset_uio_node (src/nodes/reset_uio_node_main.cpp) and reset_uio/ResetUioNodelet
// (src/ros/reset_uio_nodelet.cpp) both run this class; frames per node name: node_config.h.
// reset_uio_node: the thin ROS face of the sample pipeline (sample_pipeline.h: held input,
// the u/y wait, SampledEstimator and its followers, the time-jump restart: the very code
// `ruio_design replay` and the sampled simulation run). It keeps the subscriptions, the
// timers, the params and the publishing. On each y the pipeline processes, it publishes:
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
// advance (input_stamp_not_increasing); a zero stamp means "on arrival" (arrival_stamp.h:
// strictly increasing, also under sim time). Time is ROS time (/use_sim_time works).
// y and u may come from standard messages instead (y_sources, u_sources: input_sources.h).
// u/y synchronisation (the pipeline's u/y wait, doc/input_sync.md): the flow over [t_{k-1}, t_k] needs
// the u in force at t_{k-1}, known only once a u stamped at or after t_{k-1} has arrived, so
// each y waits for it, in arrival order, at most `sync_timeout` wall seconds (default 0.05;
// a steady clock, whatever ROS time does); then it flows with the u held so far and counts
// as late_input on /diagnostics ("y held for u": how many wait now). No wait when B = 0 or
// sync_timeout is 0. The estimate then does not depend on which topic arrived first.
// y lost before the callback shows as "y dropped" (header.seq holes); /diagnostics keeps
// coming when ROS time goes back; a refused dynamic_reconfigure field keeps its effective
// value (reconfigure_guard.h).
// Latency (doc/latency.md): on each y, ~estimate goes out first, right after the estimator
// step (the pipeline's `estimated` sink); the diagnosis and Kalman followers, the other messages (each built only for a
// subscriber, ~fault also on a change), tf and the marker history come after it. The
// ~markers and /diagnostics timers run on their own callback queue and thread, so they never
// sit in front of a y callback; state_mutex_ serialises them with the callbacks that change
// the estimator (u, y, ~reinitialize, dynamic_reconfigure), and ~markers is serialised and
// sent outside it.
#include <map>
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
#include "reset_uio/core/input/arrival_stamp.h"
#include "reset_uio/core/pipeline/sample_pipeline.h"
#include "reset_uio/ros/deadline_timer.h"
#include "reset_uio/ros/estimator_diagnostics.h"
#include "reset_uio/ros/input_sources.h"
#include "reset_uio/ros/log_summary.h"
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
  ~ResetUioNode();  // stops the timer thread before the members it reads go, then flushHeld()

  // Every y still held (waiting for another source or for its u) goes through the estimator
  // and out now, flagged late: at shutdown (the node's SIGINT handler calls it while ROS is
  // still up) and on nodelet unload (the destructor), so no y that arrived is lost unseen.
  // Logs and returns how many; a second call finds none.
  int flushHeld();

 private:
  void onU(const Signal::ConstPtr& msg);      // handleU/handleY inside a catch-all (no
  void onY(const Signal::ConstPtr& msg);      // exception leaves a callback)
  // t: the sample's stamp in seconds (stampOf: a zero stamp is the arrival time)
  void handleU(double t, const Vector& u);
  void handleY(double t, const Vector& y);    // checks, then into the pipeline
  void onEstimated(const ProcessedSample& s);  // the pipeline's sinks: ~estimate first,
  void onFollowed(const ProcessedSample& s);   // then (followers done) every other output
  void afterRelease();                        // held count, the wait's timer re-armed
  void onSyncTimer();                         // sync_timer_ at the wait's next deadline
  void onReconfigure(ResetUIOConfig& config, uint32_t level);
  bool onReinitialize(Reinitialize::Request& req, Reinitialize::Response& res);
  void onMarkerTimer(const ros::TimerEvent&);          // timer thread
  void onDiagnosticsTimer(const ros::WallTimerEvent&);  // timer thread
  void startTimers();
  void onYEvent(const ros::MessageEvent<const Signal>& event);  // counts seq holes, then onY
  SourceSinks sourceSinks(bool is_y);  // y_sources/u_sources → handleY/handleU, reject, counts

  std::string uTopics() const;  // the u (y) topic, or the source topics (for log lines)
  std::string yTopics() const;
  double stampOf(const Signal& msg);             // seconds; zero stamp → arrivalStamp()
  double arrivalStamp();  // the one stamp of a sample without one (arrival_stamp.h), counted
  bool stampInFuture(double t, const char* topic);
  void checkTimeJump();
  void reject(const EstimatorStep& step, const char* topic);
  std_msgs::Header headerAt(double t) const;  // stamp t, frame_id
  void publishResets(const EstimatorStep& step, const std_msgs::Header& header);  // ~reset_events
  void publishDiagnosis(const EstimatorStep& step, const std_msgs::Header& header);
  void logResetSummary(const ResetRecord& last, int new_resets);  // throttled INFO
  void publishDesign();
  void restartViews();
  // A repeated log line at its level, summarised (log_summary.h); flushLogs() from the
  // diagnostics timer tells the repeats of a flood that stopped.
  struct SummarisedLog {
    ros::console::levels::Level level;
    LogSummary summary;
  };
  // (a line of another level than the log's: `level`, e.g. the alarm's rise WARN, clear INFO)
  void logSummarised(SummarisedLog& log, const std::string& text,
                     std::optional<ros::console::levels::Level> level = std::nullopt);
  void flushLogs();

  ros::NodeHandle nh_, pnh_;
  NodeConfig config_;
  SamplePipeline pipeline_;  // held input, the u/y wait, the estimator, its followers
  SampledEstimator& estimator_ = pipeline_.estimator();
  DiagnosisOutputs& diagnosis_ = *pipeline_.diagnosis();  // always on in the node
  const KalmanBaselines& kalman_ = pipeline_.kalman();     // kalman: false: no filters
  double t_prev_ = 0.0;              // t_{k-1}: the stamp of v̂ over [t_{k-1}, t_k]
  bool fault_published_ = false, fault_published_active_ = false;  // the last ~fault sent
  ArrivalStamps arrival_;  // stamps of the samples that carry none (u and y, every source)
  DeadlineTimer sync_timer_{nh_, [this] { onSyncTimer(); }};  // armed while a y waits
  bool publish_baseline_;
  int resets_since_summary_ = 0;     // resets since the last INFO summary
  ros::WallTime last_reset_summary_;  // zero: none yet
  // The lines a hostile input can repeat at its own rate: two /clock sources (time jumps and
  // restarts), an alarm toggling at the sample rate, ~reinitialize and reconfigure floods.
  SummarisedLog time_jump_log_{ros::console::levels::Warn, LogSummary()};
  SummarisedLog restart_log_{ros::console::levels::Info, LogSummary()};
  SummarisedLog restart_note_log_{ros::console::levels::Warn, LogSummary()};
  SummarisedLog alarm_log_{ros::console::levels::Warn, LogSummary()};  // raised and cleared
  SummarisedLog reject_log_{ros::console::levels::Warn, LogSummary()};  // rejected samples
  SummarisedLog reinit_log_{ros::console::levels::Info, LogSummary()};
  SummarisedLog reconfigure_log_{ros::console::levels::Info, LogSummary()};
  std::map<std::string, SummarisedLog> refusal_logs_;  // per refusal ("epsilon = 2 refused")
  EstimatorDiagnostics diagnostics_;
  StateTransformPublisher tf_;
  VertexMarkers markers_;
  ros::Publisher estimate_pub_, baseline_pub_, reset_pub_, lyapunov_pub_, design_pub_, marker_pub_;
  ros::Publisher kalman_pub_, gdm_pub_;
  ros::Publisher unknown_input_pub_, residual_pub_, fault_pub_;
  ros::Subscriber u_sub_, y_sub_;
  std::unique_ptr<InputSources> u_sources_, y_sources_;  // instead of u_sub_, y_sub_ (input_sources.h)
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
