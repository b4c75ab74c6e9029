#include "reset_uio/ros/reset_uio_node.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include <boost/make_shared.hpp>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/model/initial_box.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/model/reset_law.h"
#include "reset_uio/core/input/stamp_check.h"
#include "reset_uio/ros/msg_conversions.h"
#include "reset_uio/ros/param_tree.h"
#include "reset_uio/ros/reconfigure_guard.h"

namespace reset_uio::ros_io {

namespace {
constexpr double kTimeJumpTolerance = 1e-3;  // s of ROS time going back before we restart
constexpr double kLogPeriod = 2.0;           // s between throttled warnings
// Resets are DEBUG (law 3 resets hundreds of times a second: one INFO line each flooded
// /rosout); an INFO summary at most every kResetSummaryPeriod wall seconds, the first at once.
constexpr double kResetSummaryPeriod = 10.0;
constexpr size_t kMaxRefusalKinds = 32;     // distinct reconfigure refusals summarised apart

Vector toVector(const std::vector<double>& data) {
  return Eigen::Map<const Vector>(data.data(), static_cast<long>(data.size()));
}

// ros::Time(double) throws outside [0, 2^32 - 1] s; accepted stamps are inside (checkStamp),
// the clamp keeps derived times (t_0 + t_j) from ever throwing on rounding.
ros::Time rosTime(double t) { return ros::Time(std::clamp(t, 0.0, kMaxStampSeconds)); }

// No exception may leave a callback: roscpp would end the node, and
// observer.launch marks it required. Everything the callbacks call reports by value;
// this is the last line, logged, the node carries on.
template <class Body>
void guarded(const char* what, Body body) {
  try {
    body();
  } catch (const std::exception& err) {
    ROS_ERROR_STREAM_THROTTLE(kLogPeriod, "reset_uio_node: " << what << " failed: " << err.what());
  }
}

// guarded() holding the node's state mutex (the timers' thread reads the same state)
template <class Body>
void lockedGuarded(std::mutex& mutex, const char* what, Body body) {
  const std::lock_guard<std::mutex> lock(mutex);
  guarded(what, body);
}
}  // namespace

ResetUioNode::ResetUioNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      config_(parseNodeConfig(paramTree(pnh), nodeFrameName(pnh.getNamespace()))),
      pipeline_(config_.observer, config_.estimator,
                PipelineOptions{config_.input_history, config_.sync_timeout, config_.kalman, config_.diagnosis}),
      publish_baseline_(config_.publish_baseline),
      diagnostics_(nh_, pnh_, estimator_, diagnosis_),
      tf_(config_.tf),
      markers_(config_.markers) {
  if (!config_.design_check_failures.empty()) {
    ROS_ERROR_STREAM("reset_uio_node: running an observer that fails `ruio_design check` "
                     "(allow_unchecked_design: true): " << config_.design_check_failures);
    diagnostics_.setDesignCheckFailures(config_.design_check_failures);
  }
  ROS_INFO_STREAM("reset_uio_node: frames: messages in " << config_.frame_id << ", tf "
                  << config_.tf.parent_frame << " -> " << config_.tf.child_frame
                  << (config_.tf.enabled ? "" : " (off)") << ", markers in " << config_.markers.frame_id);
  pipeline_.setSinks([this](const ProcessedSample& s) { guarded("y sample", [&] { onEstimated(s); }); },
                     [this](const ProcessedSample& s) { guarded("y sample", [&] { onFollowed(s); }); });
  restartViews();
  const int out_queue = config_.output_queue_size, in_queue = config_.input_queue_size;
  estimate_pub_ = pnh_.advertise<StateEstimate>("estimate", out_queue);
  baseline_pub_ = pnh_.advertise<StateEstimate>("baseline_estimate", out_queue);
  reset_pub_ = pnh_.advertise<ResetEvent>("reset_events", out_queue);
  lyapunov_pub_ = pnh_.advertise<LyapunovValues>("lyapunov", out_queue);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1);
  unknown_input_pub_ = pnh_.advertise<Signal>("unknown_input_estimate", out_queue);
  residual_pub_ = pnh_.advertise<Signal>("residual", out_queue);
  fault_pub_ = pnh_.advertise<FaultStatus>("fault", out_queue, true);  // latched: the alarm's state
  if (config_.kalman.mode != KalmanMode::kNone) {
    kalman_pub_ = pnh_.advertise<StateEstimate>("kalman_estimate", out_queue);
    gdm_pub_ = pnh_.advertise<StateEstimate>("gdm_estimate", out_queue);
  }
  // dynamic_reconfigure starts from these params ("auto" is no double; κ's default is the core's)
  pnh_.setParam("noise_sigma_auto", config_.estimator.noise_sigma_auto);
  pnh_.setParam("noise_sigma", config_.estimator.noise_sigma);
  pnh_.setParam("reset_floor_auto", !config_.estimator.reset_floor.has_value());
  pnh_.setParam("reset_floor", config_.estimator.reset_floor.value_or(0.0));
  pnh_.setParam("reset_floor_kappa", config_.estimator.reset_floor_kappa);
  // setCallback() calls onReconfigure right away; ~design is advertised only after it, so
  // that call publishes nothing and the summary goes out once, below (latched).
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ResetUIOConfig>>(pnh_);
  reconfigure_->setCallback([this](ResetUIOConfig& c, uint32_t level) { onReconfigure(c, level); });
  design_pub_ = pnh_.advertise<DesignSummary>("design", 1, true);
  reinit_srv_ = pnh_.advertiseService("reinitialize", &ResetUioNode::onReinitialize, this);
  publishDesign();
  startTimers();
  const auto hints = ros::TransportHints().tcpNoDelay();
  if (config_.u_sources.empty())
    u_sub_ = nh_.subscribe<Signal>("u", in_queue, &ResetUioNode::onU, this, hints);
  else  // standard messages (input_sources.h)
    u_sources_ = std::make_unique<InputSources>(nh_, config_.u_sources, in_queue, sourceSinks(false));
  if (config_.y_sources.empty())
    y_sub_ = nh_.subscribe("y", in_queue, &ResetUioNode::onYEvent, this, hints);
  else
    y_sources_ = std::make_unique<InputSources>(nh_, config_.y_sources, in_queue, sourceSinks(true));
  ROS_INFO_STREAM("reset_uio_node: n=" << estimator_.n() << " p=" << estimator_.p() << " q="
                  << estimator_.q() << ", law " << describe(config_.estimator.supervisor.law)
                  << ", epsilon " << config_.estimator.supervisor.epsilon << ", x_hat0 "
                  << (config_.estimator.x_hat0_mode == InitialEstimate::kFromOutput
                          ? std::string("from_output (x_hat(0) and the vertices from the first y)")
                          : std::to_string(InitialBox{config_.estimator.box_lower, config_.estimator.box_upper}
                                               .vertexCount()) + " box corners")
                  << "; listening on " << yTopics() << " and " << uTopics()
                  << (config_.kalman.mode != KalmanMode::kNone ? "; Kalman baselines on ~kalman_estimate, ~gdm_estimate" : ""));
}

ResetUioNode::~ResetUioNode() {
  if (timer_spinner_) timer_spinner_->stop();
  guarded("shutdown flush", [&] { flushHeld(); });
}

int ResetUioNode::flushHeld() {
  // The sources first (their sinks take state_mutex_): u before y, so a y finds its u
  if (u_sources_) u_sources_->flushWaiting();
  const int from_sources = y_sources_ ? y_sources_->flushWaiting() : 0;
  const std::lock_guard<std::mutex> lock(state_mutex_);
  const std::size_t waiting_for_u = pipeline_.held();
  const int flushed = pipeline_.flush(steadyNow());
  afterRelease();
  if (flushed > 0 || from_sources > 0)
    ROS_INFO_STREAM("reset_uio_node: shutting down: " << flushed << " held y processed (" << waiting_for_u
                    << " waiting for their u, " << from_sources << " for another y source) [late_input]");
  return flushed;
}

void ResetUioNode::startTimers() {
  ros::NodeHandle timer_nh(nh_);
  timer_nh.setCallbackQueue(&timer_queue_);
  if (config_.markers.enabled)
    marker_timer_ = timer_nh.createTimer(ros::Duration(config_.markers.period), &ResetUioNode::onMarkerTimer, this);
  // wall time: diagnostics go on whatever ROS time does (EstimatorDiagnostics::update)
  diagnostics_timer_ = timer_nh.createWallTimer(ros::WallDuration(0.1), &ResetUioNode::onDiagnosticsTimer, this);
  timer_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &timer_queue_);
  timer_spinner_->start();
}

std::string ResetUioNode::uTopics() const { return u_sources_ ? u_sources_->topics() : u_sub_.getTopic(); }
std::string ResetUioNode::yTopics() const { return y_sources_ ? y_sources_->topics() : y_sub_.getTopic(); }

double ResetUioNode::stampOf(const Signal& msg) {
  return msg.header.stamp.isZero() ? arrivalStamp() : msg.header.stamp.toSec();
}

double ResetUioNode::arrivalStamp() {
  diagnostics_.countStampedOnArrival();
  return arrival_.stamp(ros::Time::now().toSec(), steadyNow());
}

bool ResetUioNode::stampInFuture(double t, const char* topic) {
  // ROS time 0 (no /clock yet) is checked too: a stamp no clock has reached is not trusted
  const std::optional<SampleRejection> bad = checkStamp(t, ros::Time::now().toSec(), config_.max_future);
  if (bad) reject(rejectedStep<EstimatorStep>(*bad), topic);
  return bad.has_value();
}

void ResetUioNode::checkTimeJump() {
  const double now = ros::Time::now().toSec();
  // back: the pipeline flows what it holds on the old time line, then restarts
  const std::optional<double> before = pipeline_.observeClock(now, steadyNow(), kTimeJumpTolerance);
  if (!before) return;
  std::ostringstream text;
  text << "reset_uio_node: ROS time jumped back from " << std::fixed << std::setprecision(6)
       << *before << " to " << now << " s: reinitialising at the next y [time_jump_back in /diagnostics]";
  logSummarised(time_jump_log_, text.str());
  diagnostics_.countTimeJumpBack();
  restartViews();
  afterRelease();
}

void ResetUioNode::reject(const EstimatorStep& step, const char* topic) {
  diagnostics_.countRejected(step.reason);
  // Summarised on the wall clock: ROS_*_THROTTLE runs on ROS time, and two /clock sources
  // sending it back and forth let every line through.
  logSummarised(reject_log_, std::string("reset_uio_node: rejected a ") + topic + " sample (" +
                                 toString(step.reason) + "): " + step.detail + " [counts in /diagnostics]");
}

void ResetUioNode::onU(const Signal::ConstPtr& msg) {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  guarded("u callback", [&] { handleU(stampOf(*msg), toVector(msg->data)); });
}
void ResetUioNode::onY(const Signal::ConstPtr& msg) {
  guarded("y callback", [&] { handleY(stampOf(*msg), toVector(msg->data)); });
}

SourceSinks ResetUioNode::sourceSinks(bool is_y) {
  // Each sink takes state_mutex_ as onU/onYEvent do: the marker and diagnostics timers run on
  // their own thread (startTimers) and read the estimator and the counters.
  SourceSinks sinks;
  if (is_y)
    sinks.sample = [this](double t, const Vector& y) { lockedGuarded(state_mutex_, "y callback", [&] { handleY(t, y); }); };
  else
    sinks.sample = [this](double t, const Vector& u) { lockedGuarded(state_mutex_, "u callback", [&] { handleU(t, u); }); };
  sinks.reject = [this, is_y](const EstimatorStep& step) { lockedGuarded(state_mutex_, "reject", [&] { reject(step, is_y ? "y" : "u"); }); };
  sinks.arrival_stamp = [this] {
    double t = ros::Time::now().toSec();
    lockedGuarded(state_mutex_, "arrival stamp", [&] { t = arrivalStamp(); });
    return t;
  };
  sinks.ahead = [this](const std::string& detail) {
    lockedGuarded(state_mutex_, "count", [&] { diagnostics_.countSourceAhead(); });
    ROS_WARN_STREAM_THROTTLE(kLogPeriod, "reset_uio_node: a held source sample not used: " << detail
                             << " [source_ahead in /diagnostics]");
  };
  sinks.wait_timed_out = [this] { lockedGuarded(state_mutex_, "count", [&] { diagnostics_.countSourceTimeout(); }); };
  if (is_y)  // "y dropped", as for the Signal y (onYEvent)
    sinks.sequence = [this](const std::string& key, uint32_t seq) {
      lockedGuarded(state_mutex_, "count", [&] { diagnostics_.countSequence(key, seq); });
    };
  return sinks;
}

void ResetUioNode::handleU(double t, const Vector& u) {
  checkTimeJump();
  diagnostics_.countU();
  if (const std::optional<EstimatorStep> bad = pipeline_.checkU(t, u)) return reject(*bad, "u");
  if (stampInFuture(t, "u")) return;
  // a duplicate or older u stamp is refused; else the y's that waited for this u go through
  if (const std::optional<EstimatorStep> bad = pipeline_.pushU(t, u, steadyNow())) return reject(*bad, "u");
  afterRelease();
}

void ResetUioNode::handleY(double t, const Vector& y) {
  checkTimeJump();
  diagnostics_.countY(ros::Time::now());
  if (stampInFuture(t, "y")) return;
  pipeline_.pushY(t, y, steadyNow());
  afterRelease();
}

void ResetUioNode::afterRelease() {
  diagnostics_.setHeldOutputs(pipeline_.held());
  sync_timer_.arm(pipeline_.nextDeadline());
}

void ResetUioNode::onSyncTimer() {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  guarded("sync timer", [&] {
    pipeline_.poll(steadyNow());
    afterRelease();
  });
}

void ResetUioNode::onEstimated(const ProcessedSample& s) {
  if (s.release.late()) {
    diagnostics_.countLateInput();
    ROS_WARN_THROTTLE(kLogPeriod, "reset_uio_node: y at %.6f s waited %.3f s for its u on %s (%s): "
                      "flowed with the u held so far [late_input in /diagnostics]",
                      s.sample.t, s.release.waited, uTopics().c_str(), toString(s.release.reason));
  }
  const EstimatorStep& step = s.step;
  t_prev_ = s.t_prev;
  if (step.status == SampleStatus::kRejected) {
    if (step.reason == RejectReason::kInputMissing)
      ROS_WARN_THROTTLE(kLogPeriod, "reset_uio_node: waiting for u on %s (B != 0)", uTopics().c_str());
    return reject(step, "y");
  }
  if (step.reason == RejectReason::kGap || step.reason == RejectReason::kOffRate) {
    diagnostics_.countRejected(step.reason);
    ROS_WARN_STREAM_THROTTLE(kLogPeriod, "reset_uio_node: " << step.detail << ": reinitialised");
  }
  // First, before anything else is built: the output the node's latency is about. A shared
  // pointer, so an intra-process (nodelet) subscriber gets it without a copy.
  estimate_pub_.publish(boost::make_shared<StateEstimate>(toEstimateMsg(estimator_, headerAt(s.sample.t))));
}

void ResetUioNode::logResetSummary(const ResetRecord& last, int new_resets) {
  resets_since_summary_ += new_resets;
  const ros::WallTime now = ros::WallTime::now();
  if (!last_reset_summary_.isZero() && (now - last_reset_summary_).toSec() < kResetSummaryPeriod) return;
  ROS_INFO_STREAM("reset_uio_node: " << resets_since_summary_ << " reset(s)"
                  << (last_reset_summary_.isZero() ? "" : " in the last " + formatShort((now - last_reset_summary_).toSec()) + " s")
                  << "; the last, k = " << last.index << " since the (re)start, at t = " << last.t
                  << " s since it, max V " << last.V_before.maxCoeff() << " -> "
                  << last.V_after.maxCoeff() << " (each reset: DEBUG)");
  resets_since_summary_ = 0;
  last_reset_summary_ = now;
}

std_msgs::Header ResetUioNode::headerAt(double t) const {
  std_msgs::Header header;
  header.stamp = rosTime(t);
  header.frame_id = config_.frame_id;
  return header;
}

// After the pipeline's followers (Kalman, diagnosis) ran on the sample onEstimated published.
void ResetUioNode::onFollowed(const ProcessedSample& s) {
  const EstimatorStep& step = s.step;
  if (step.status == SampleStatus::kRejected) return;
  const std_msgs::Header header = headerAt(s.sample.t);
  const ros::Time stamp = header.stamp;
  if (step.status == SampleStatus::kInitialized) {
    restartViews();
    const InitialVertexSet& start = estimator_.initialSet();
    std::ostringstream text;
    text << "reset_uio_node: observer (re)started at t = " << std::fixed << std::setprecision(6)
         << stamp.toSec() << std::defaultfloat << " s, x_hat(0) = " << start.x_hat0.transpose() << " ("
         << toString(estimator_.options().x_hat0_mode) << "), " << start.vertices.cols() << " vertices";
    logSummarised(restart_log_, text.str());
    if (!start.note.empty()) logSummarised(restart_note_log_, "reset_uio_node: " + start.note);
  }
  publishResets(step, header);
  // Not latched: a message nobody subscribes is dropped by publish(), so it is not built
  if (publish_baseline_ && baseline_pub_.getNumSubscribers() > 0)
    baseline_pub_.publish(toBaselineMsg(estimator_, header));
  if (kalman_.augmented() && kalman_pub_.getNumSubscribers() > 0)
    kalman_pub_.publish(toFilterMsg(kalman_.augmented()->estimate(), estimator_, header));
  if (kalman_.gdm() && gdm_pub_.getNumSubscribers() > 0)
    gdm_pub_.publish(toFilterMsg(kalman_.gdm()->estimate(), estimator_, header));
  if (lyapunov_pub_.getNumSubscribers() > 0) lyapunov_pub_.publish(toLyapunovMsg(estimator_, header));
  publishDiagnosis(step, header);
  tf_.publish(estimator_.estimate(), stamp);
  if (config_.markers.enabled) markers_.add(stamp, estimator_.supervisor().vertices());
}

void ResetUioNode::publishResets(const EstimatorStep& step, const std_msgs::Header& header) {
  for (size_t j = 0; j < step.resets.size(); ++j) {
    const ResetRecord& r = step.resets[j];
    std_msgs::Header at_reset = header;
    at_reset.stamp = rosTime(estimator_.startTime() + r.t);  // located inside the interval
    reset_pub_.publish(toResetEventMsg(r, estimator_.options().supervisor, at_reset));
    markers_.addReset(step.vertices_before[j]);
    ROS_DEBUG_STREAM("reset_uio_node: reset k = " << r.index << " at t = " << r.t
                     << " s since start, max V " << r.V_before.maxCoeff() << " -> " << r.V_after.maxCoeff());
  }
  if (!step.resets.empty()) logResetSummary(step.resets.back(), static_cast<int>(step.resets.size()));
}

void ResetUioNode::publishDiagnosis(const EstimatorStep& step, const std_msgs::Header& header) {
  const ResidualStatus& alarm = diagnosis_.detector().status();
  const bool changed = alarm.active != fault_published_active_ || !fault_published_;
  if (changed && (alarm.active || fault_published_)) {  // an alarm toggling at the sample rate: summarised
    std::ostringstream text;
    text << std::fixed << std::setprecision(6);
    if (alarm.active)
      text << "reset_uio_node: fault alarm at t = " << alarm.since << std::defaultfloat << " s: ||r|| = "
           << alarm.residual_norm << " > threshold " << alarm.threshold << " (bound " << diagnosis_.residualBound() << ")";
    else
      text << "reset_uio_node: fault alarm cleared at t = " << estimator_.lastTime() << " s";
    logSummarised(alarm_log_, text.str(), alarm.active ? ros::console::levels::Warn : ros::console::levels::Info);
  }
  // The detector runs on every sample; its messages are built only for a subscriber (three
  // more publishes per sample would be the node's largest new cost), but every change of the
  // alarm goes out on the latched ~fault, so a late subscriber still gets the current state.
  if (changed || fault_pub_.getNumSubscribers() > 0) {
    fault_pub_.publish(toFaultMsg(diagnosis_, header));
    fault_published_ = true;
    fault_published_active_ = alarm.active;
  }
  if (residual_pub_.getNumSubscribers() > 0) residual_pub_.publish(toSignalMsg(diagnosis_.residual(), header));
  const UnknownInputEstimator& v_hat = diagnosis_.unknownInput();
  if (unknown_input_pub_.getNumSubscribers() > 0 && step.status != SampleStatus::kInitialized &&
      v_hat.valid() && v_hat.status() == UnknownInputStatus::kUpdated) {
    std_msgs::Header at_start = header;  // v̂ holds over [t_{k-1}, t_k], as the plant's v_{k-1}
    at_start.stamp = rosTime(t_prev_);
    unknown_input_pub_.publish(toSignalMsg(v_hat.estimate(), at_start));
  }
}

void ResetUioNode::onMarkerTimer(const ros::TimerEvent&) {
  if (marker_pub_.getNumSubscribers() == 0) return;
  guarded("markers", [&] {
    auto array = boost::make_shared<visualization_msgs::MarkerArray>();
    {
      const std::lock_guard<std::mutex> lock(state_mutex_);
      if (estimator_.initialized()) markers_.setInterval(estimator_.interval());  // at the marker rate
      *array = markers_.build(ros::Time::now());
    }
    marker_pub_.publish(array);  // serialised and sent outside the lock: y waits for none of it
  });
}

void ResetUioNode::onDiagnosticsTimer(const ros::WallTimerEvent&) {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  guarded("diagnostics", [&] {
    diagnostics_.update();
    flushLogs();
  });
}

void ResetUioNode::logSummarised(SummarisedLog& log, const std::string& text,
                                 std::optional<ros::console::levels::Level> level) {
  if (const std::optional<std::string> line = log.summary.add(ros::WallTime::now().toSec(), text))
    ROS_LOG_STREAM(level.value_or(log.level), ROSCONSOLE_DEFAULT_NAME, *line);
}

void ResetUioNode::flushLogs() {
  const double now = ros::WallTime::now().toSec();
  for (SummarisedLog* log : {&time_jump_log_, &restart_log_, &restart_note_log_, &alarm_log_, &reject_log_,
                             &reinit_log_, &reconfigure_log_})
    if (const std::optional<std::string> line = log->summary.flush(now))
      ROS_LOG_STREAM(log->level, ROSCONSOLE_DEFAULT_NAME, *line);
  for (auto& [kind, log] : refusal_logs_)
    if (const std::optional<std::string> line = log.summary.flush(now)) ROS_LOG_STREAM(log.level, ROSCONSOLE_DEFAULT_NAME, *line);
}

void ResetUioNode::onReconfigure(ResetUIOConfig& c, uint32_t) {
  // (also called from the constructor, in setCallback: the timer thread has not started)
  const std::lock_guard<std::mutex> lock(state_mutex_);
  // A refused field keeps its effective value in c, which the server then publishes back.
  // Each distinct refusal ("reset_law = 5 refused") is told at once, a repeat of it summarised
  // (a flood of the same bad request); past kMaxRefusalKinds kinds they share one summary.
  for (const std::string& refusal : applyReconfigure(c, estimator_)) {
    std::string kind = refusal.substr(0, refusal.find(':'));
    if (refusal_logs_.size() >= kMaxRefusalKinds && !refusal_logs_.count(kind)) kind.clear();
    SummarisedLog& log = refusal_logs_.try_emplace(kind, SummarisedLog{ros::console::levels::Warn, LogSummary()}).first->second;
    logSummarised(log, "reset_uio_node: reconfigure: " + refusal);
  }
  const SupervisorOptions& options = estimator_.options().supervisor;
  publish_baseline_ = c.publish_baseline;
  std::ostringstream text;
  text << "reset_uio_node: from the next sample: law " << describe(options.law) << ", epsilon "
       << options.epsilon << ", enable_reset " << options.enable_reset << ", rearm_on_fresh_entry "
       << c.rearm_on_fresh_entry << ", publish_baseline " << publish_baseline_ << ", reset floor "
       << estimator_.resetFloor() << (c.noise_sigma_auto ? " (noise sigma auto)" : "")
       << ", min_reset_interval " << options.min_reset_interval;
  logSummarised(reconfigure_log_, text.str());
  if (design_pub_) publishDesign();  // not yet advertised during the start-up call
}

bool ResetUioNode::onReinitialize(Reinitialize::Request& req, Reinitialize::Response& res) {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  try {
    estimator_.reinitialize(toVector(req.x_hat0), toVector(req.box_lower), toVector(req.box_upper));
  } catch (const std::exception& err) {  // Error naming the field; nothing may leave a callback
    res.success = false;
    res.message = err.what();
    return true;
  }
  publishDesign();
  res.success = true;
  res.message = "the observer restarts at the next y sample";
  logSummarised(reinit_log_, "reset_uio_node: ~reinitialize: " + res.message);
  return true;
}

void ResetUioNode::publishDesign() {
  std_msgs::Header header;
  header.stamp = ros::Time::now();
  header.frame_id = config_.frame_id;
  design_pub_.publish(toDesignSummaryMsg(estimator_.config(), estimator_.options(), header));
}

void ResetUioNode::restartViews() {
  markers_.restart(estimator_.initialSet().edges);
}

void ResetUioNode::onYEvent(const ros::MessageEvent<const Signal>& event) {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  // roscpp numbers header.seq per publisher: a hole is a y lost before this callback
  diagnostics_.countSequence(event.getPublisherName(), event.getMessage()->header.seq);
  onY(event.getMessage());
}

}  // namespace reset_uio::ros_io
