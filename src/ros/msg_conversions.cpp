#include "reset_uio/ros/msg_conversions.h"

#include <cmath>

#include "reset_uio/core/model/initial_box.h"
#include "reset_uio/core/model/reset_law.h"
#include "reset_uio/core/observer/vertex_supervisor.h"

namespace reset_uio::ros_io {

std::vector<double> toStd(const Vector& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

namespace {
double maxOrZero(const Vector& v) { return v.size() ? v.maxCoeff() : 0.0; }
}  // namespace

StateEstimate toEstimateMsg(const SampledEstimator& est, const std_msgs::Header& header) {
  StateEstimate msg;
  msg.header = header;
  msg.x_hat = toStd(est.estimate());
  msg.reset_count = static_cast<uint32_t>(est.supervisor().resetCount());
  msg.in_jump_set = est.lastDecision().law.holds();
  msg.tau_armed = est.supervisor().tauArmed();
  msg.max_V = maxOrZero(est.supervisor().lyapunov());  // max_i e_viᵀ P e_vi
  msg.time_since_start = est.timeSinceStart();
  const StateInterval interval = est.interval();  // x̂ - conv{e_vi}, inflated (interval_inflation.h)
  msg.x_lower = toStd(interval.lower);
  msg.x_upper = toStd(interval.upper);
  return msg;
}

StateEstimate toBaselineMsg(const SampledEstimator& est, const std_msgs::Header& header) {
  StateEstimate msg = toFilterMsg(est.baselineEstimate(), est, header);
  const StateInterval interval = est.baselineInterval();  // the C-UIO's own vertex set
  msg.x_lower = toStd(interval.lower);
  msg.x_upper = toStd(interval.upper);
  return msg;
}

Signal toSignalMsg(const Vector& data, const std_msgs::Header& header) {
  Signal msg;
  msg.header = header;
  msg.data = toStd(data);
  return msg;
}

FaultStatus toFaultMsg(const DiagnosisOutputs& diagnosis, const std_msgs::Header& header) {
  const ResidualStatus& s = diagnosis.detector().status();
  FaultStatus msg;
  msg.header = header;
  msg.active = s.active;
  msg.since = std::isfinite(s.since) ? s.since : 0.0;
  msg.residual_norm = s.residual_norm;
  msg.threshold = std::isfinite(s.threshold) ? s.threshold : 0.0;  // 0: not judged (σ unknown)
  msg.bound = diagnosis.residualBound();
  msg.judged = s.judged;
  msg.alarm_count = static_cast<uint32_t>(s.alarms);
  return msg;
}

StateEstimate toFilterMsg(const Vector& x_hat, const SampledEstimator& est, const std_msgs::Header& header) {
  StateEstimate msg;
  msg.header = header;
  msg.x_hat = toStd(x_hat);
  msg.time_since_start = est.timeSinceStart();
  return msg;
}

LyapunovValues toLyapunovMsg(const SampledEstimator& est, const std_msgs::Header& header) {
  LyapunovValues msg;
  msg.header = header;
  const Vector V = est.supervisor().lyapunov();
  msg.V = toStd(V);                                  // V_i = e_viᵀ P e_vi
  msg.max = maxOrZero(V);
  msg.s = toStd(est.supervisor().sector());          // s_i = e_viᵀ F e_vi
  msg.V_tau = toStd(est.supervisor().lyapunovAtTau());
  const LawValue& law = est.lastDecision().law;      // (reset-laws): lhs < rhs
  msg.law_lhs = law.lhs;
  msg.law_rhs = law.rhs;
  msg.law_margin = law.rhs - law.lhs;
  msg.in_jump_set = law.holds();
  msg.floor = est.resetFloor();                      // reset only while max > floor
  msg.suppressed_by_floor = static_cast<uint32_t>(est.suppressedByFloor());
  msg.noise_sigma = est.noiseSigmaInUse();           // declared, or σ̂ (auto; 0 until valid)
  msg.noise_sigma_estimated = est.noiseSigmaEstimateValid();
  const Matrix& e_v = est.supervisor().vertices();   // column-major: vertex after vertex
  msg.vertex_count = static_cast<uint32_t>(e_v.cols());
  msg.e_v.assign(e_v.data(), e_v.data() + e_v.size());
  return msg;
}

ResetEvent toResetEventMsg(const ResetRecord& record, const SupervisorOptions& options,
                           const std_msgs::Header& header) {
  ResetEvent msg;
  msg.header = header;
  msg.index = static_cast<uint32_t>(record.index);
  msg.law = static_cast<uint8_t>(options.law);
  msg.epsilon = options.epsilon;
  msg.t = record.t;
  msg.V_before = toStd(record.V_before);
  msg.V_after = toStd(record.V_after);
  msg.V_tau = toStd(record.V_tau);
  msg.x_hat_before = toStd(record.x_hat_before);
  msg.x_hat_after = toStd(record.x_hat_after);
  return msg;
}

DesignSummary toDesignSummaryMsg(const ObserverConfig& config, const EstimatorOptions& options,
                                 const std_msgs::Header& header) {
  DesignSummary msg;
  msg.header = header;
  msg.n = static_cast<uint32_t>(config.plant.n());
  msg.p = static_cast<uint32_t>(config.plant.p());
  msg.q = static_cast<uint32_t>(config.plant.q());
  msg.m = static_cast<uint32_t>(config.plant.m());
  msg.lambda_f = config.reset.lambda_f;
  msg.lambda_j = config.reset.lambda_j;
  msg.tau_j = config.reset.tau_j;
  msg.margin = config.reset.margin;
  msg.spectral_abscissa_N = spectralAbscissa(config.cuio.N);
  msg.law = static_cast<uint8_t>(options.supervisor.law);
  msg.law_description = describe(options.supervisor.law);
  msg.law_proven = isProven(options.supervisor.law);
  msg.epsilon = options.supervisor.epsilon;
  msg.enable_reset = options.supervisor.enable_reset;
  msg.rearm_on_fresh_entry = options.supervisor.rearm == TauRearm::kFreshEntry;
  msg.noise_sigma = options.noise_sigma;
  msg.noise_sigma_auto = options.noise_sigma_auto;
  msg.noise_sigma_window = options.noise_sigma_window;
  msg.reset_floor = options.supervisor.v_floor;
  msg.reset_floor_auto = !options.reset_floor.has_value();
  msg.reset_floor_kappa = options.reset_floor_kappa;
  msg.min_reset_interval = options.supervisor.min_reset_interval;
  const bool given = options.x_hat0_mode == InitialEstimate::kGiven;
  msg.vertex_count = given ? static_cast<uint32_t>(InitialBox{options.box_lower, options.box_upper}.vertexCount()) : 0;
  msg.x_hat0_mode = toString(options.x_hat0_mode);
  if (given) msg.x_hat0 = toStd(options.x_hat0);
  msg.box_lower = toStd(options.box_lower);
  msg.box_upper = toStd(options.box_upper);
  for (const auto& [key, value] : config.notes) {
    msg.note_keys.push_back(key);
    msg.note_values.push_back(value);
  }
  return msg;
}

}  // namespace reset_uio::ros_io
