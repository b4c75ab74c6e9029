#include "reset_uio/core/baselines/kalman_baselines.h"
#include "reset_uio/core/simulation/sampled_simulation.h"

#include <cmath>
#include <random>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/pipeline/sample_pipeline.h"
#include "core/simulation/sampled_metrics.h"
#include "reset_uio/core/simulation/sampled_plant.h"

namespace reset_uio {

void SamplingOptions::validate() const {
  if (!(std::isfinite(sample_rate) && sample_rate >= 0.0))
    throw Error(ErrorKind::kConfig, "sample_rate", "must be a finite rate > 0 (Hz)");
  if (!(std::isfinite(noise_sigma) && noise_sigma >= 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma", "must be a finite std >= 0 (units of y)");
  if (noise_sigma > 0.0 && !sampled())
    throw Error(ErrorKind::kConfig, "noise_sigma",
                "needs a sample rate (the continuous simulation has no samples to add noise to)");
  if (!(std::isfinite(transient) && transient > 0.0))
    throw Error(ErrorKind::kConfig, "transient", "must be a finite number of seconds > 0");
  if (reset_floor && !(std::isfinite(*reset_floor) && *reset_floor >= 0.0))
    throw Error(ErrorKind::kConfig, "reset_floor", "must be a finite V_floor >= 0 (0 = off)");
  if (reset_floor && !sampled())
    throw Error(ErrorKind::kConfig, "reset_floor", "needs a sample rate (the floor is the sampled path's)");
  if (!(std::isfinite(sample_jitter) && sample_jitter >= 0.0 && sample_jitter < 0.5))
    throw Error(ErrorKind::kConfig, "sample_jitter", "must be in [0, 0.5) (relative to the period)");
  kalman.validate();
  if (kalman.mode != KalmanMode::kNone && !sampled())
    throw Error(ErrorKind::kConfig, "kalman", "needs a sample rate (the Kalman baselines are discrete filters)");
}

long sampledSteps(const SimulationOptions& options, const SamplingOptions& sampling, int n) {
  options.validate(n);
  sampling.validate();
  if (!sampling.sampled()) throw Error(ErrorKind::kConfig, "sample_rate", "must be > 0 for the sampled path");
  const long steps = std::lround(options.t_end / (1.0 / sampling.sample_rate));  // t_end / h
  if (steps < 1) throw Error(ErrorKind::kConfig, "sample_rate", "gives no sample before t_end");
  if (steps > 100000000L) throw Error(ErrorKind::kConfig, "sample_rate", "more than 1e8 samples");
  return steps;
}

EstimatorOptions sampledEstimatorOptions(const SimulationOptions& options, const SamplingOptions& sampling,
                                         int n) {
  EstimatorOptions eo;
  eo.x_hat0 = options.x_hat0.size() ? options.x_hat0 : Vector::Zero(n);
  eo.x_hat0_mode = options.x_hat0_mode;  // from_output: δ = slab_k · noise_sigma on the noisy y(0)
  eo.slab_k = options.slab_k;
  eo.box_lower = options.box_lower;
  eo.box_upper = options.box_upper;
  eo.supervisor = options.supervisor;
  eo.max_gap = std::max(kDefaultMaxGap, 2.0 * (1.0 / sampling.sample_rate));  // 2 h: never a restart
  eo.noise_sigma = sampling.noise_sigma;           // the auto reset floor applies
  eo.reset_floor = sampling.reset_floor;           // unless a floor is given
  return eo;
}

namespace {
// The fault-diagnosis outputs of one sample: r, the true v and v̂ of the interval ending at
// it (NaN where there is none: the node publishes none either), the threshold, the alarm.
void recordDiagnosis(Trajectory& tr, const DiagnosisOutputs& diagnosis, const Vector& v_held) {
  const UnknownInputEstimator& v_hat = diagnosis.unknownInput();
  const bool updated = v_hat.valid() && v_hat.status() == UnknownInputStatus::kUpdated;
  const ResidualStatus& alarm = diagnosis.detector().status();
  tr.residual.push_back(diagnosis.residual());
  tr.v.push_back(v_held);
  tr.v_hat.push_back(updated ? v_hat.estimate() : Vector::Constant(v_held.size(), NAN));
  tr.residual_threshold.push_back(Vector::Constant(1, alarm.threshold));
  tr.fault.push_back(Vector::Constant(1, alarm.active ? 1.0 : 0.0));
}
}  // namespace

SimulationResult simulateSampled(const ObserverConfig& config, const SimulationOptions& options,
                                 const SamplingOptions& sampling) {
  const long n = config.plant.n(), q = config.plant.q(), m = config.plant.m();
  const long steps = sampledSteps(options, sampling, static_cast<int>(n));
  const double h = 1.0 / sampling.sample_rate;
  SampledPlant plant(config.plant, h, options.x0, sampling.noise_sigma,
                     static_cast<unsigned long>(sampling.noise_seed));
  PipelineOptions pipeline_options;  // the node's pipeline; in order: no u/y wait
  pipeline_options.kalman = sampling.kalman;
  if (options.record) pipeline_options.diagnosis = DiagnosisOptions();  // as the node with default params
  SamplePipeline pipeline(config, sampledEstimatorOptions(options, sampling, static_cast<int>(n)), pipeline_options);
  const SampledEstimator& estimator = pipeline.estimator();
  const KalmanBaselines& kalman = pipeline.kalman();

  SimulationResult result;
  result.v_floor = estimator.resetFloor();
  SampledMetrics reset_metrics(h, sampling.transient, options.settling);
  SampledMetrics base_metrics(h, sampling.transient, options.settling);
  SampledMetrics kf_metrics(h, sampling.transient, options.settling);
  SampledMetrics gdm_metrics(h, sampling.transient, options.settling);
  Vector u_held = signalAt(options.u, 0.0, q, "u");
  Vector v_held = Vector::Constant(m, NAN);  // v over [t_{k-1}, t_k]; none before the first step
  long k = 0;
  // Each sample, after the pipeline's estimator and followers ran on it
  pipeline.setSinks(nullptr, [&](const ProcessedSample& s) {
    const EstimatorStep& step = s.step;
    const double t = s.sample.t;
    if (step.status == SampleStatus::kRejected)
      throw Error(ErrorKind::kInput, "sample_rate", "sample at t = " + std::to_string(t) +
                                                            " rejected: " + step.detail);
    for (const ResetRecord& r : step.resets) result.resets.push_back(r);
    if (k == 0) {
      result.x_hat0 = estimator.initialSet().x_hat0;
      result.start_note = estimator.initialSet().note;
    }
    const Vector& x = plant.state();
    reset_metrics.addAt(k, t, estimator.estimate() - x);
    base_metrics.addAt(k, t, estimator.baselineEstimate() - x);
    if (kalman.augmented()) kf_metrics.addAt(k, t, kalman.augmented()->estimate() - x);
    if (kalman.gdm()) gdm_metrics.addAt(k, t, kalman.gdm()->estimate() - x);
    if (options.record) {
      Trajectory& tr = result.trajectory;
      tr.t.push_back(t);
      tr.x.push_back(x);
      tr.x_hat.push_back(estimator.estimate());
      tr.x_hat_baseline.push_back(estimator.baselineEstimate());
      tr.e.push_back(estimator.estimate() - x);
      tr.V.push_back(estimator.supervisor().lyapunov());
      tr.s.push_back(estimator.supervisor().sector());
      tr.vertices.push_back(estimator.supervisor().vertices());
      const StateInterval r = estimator.interval(), b = estimator.baselineInterval();  // inflated
      tr.x_lower.push_back(r.lower);
      tr.x_upper.push_back(r.upper);
      tr.x_lower_baseline.push_back(b.lower);
      tr.x_upper_baseline.push_back(b.upper);
      recordDiagnosis(tr, *pipeline.diagnosis(), v_held);
      if (kalman.augmented()) tr.x_hat_kf.push_back(kalman.augmented()->estimate());
      if (kalman.gdm()) {
        tr.x_hat_gdm.push_back(kalman.gdm()->estimate());
        tr.v_hat_gdm.push_back(kalman.gdm()->unknownInputEstimate());
      }
    }
  });
  // The stamps: k h at the fixed rate, else the sums of the jittered periods (own seed stream).
  std::mt19937_64 jitter_rng(sampling.noise_seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> jitter(-sampling.sample_jitter, sampling.sample_jitter);
  double t = 0.0, t_prev = 0.0;
  for (; k <= steps; ++k) {
    if (k > 0) {
      const double h_k = sampling.sample_jitter > 0.0 ? h * (1.0 + jitter(jitter_rng)) : h;
      t_prev = t;
      t = sampling.sample_jitter > 0.0 ? t + h_k : static_cast<double>(k) * h;
      v_held = signalAt(options.v, t_prev, m, "v");
      if (sampling.sample_jitter > 0.0) plant.step(u_held, v_held, h_k);
      else plant.step(u_held, v_held);
    }
    pipeline.pushY(t, plant.output(), 0.0);  // flows with the u pushed at t_{k-1}
    u_held = signalAt(options.u, t, q, "u");  // held over [t_k, t_{k+1}]
    if (const std::optional<EstimatorStep> bad = pipeline.pushU(t, u_held, 0.0))
      throw Error(ErrorKind::kInput, "u", "at t = " + std::to_string(t) + ": " + bad->detail);
  }
  result.reset = reset_metrics.result();
  result.baseline = base_metrics.result();
  if (kalman.augmented()) result.kalman = kf_metrics.result();
  if (kalman.gdm()) result.gdm = gdm_metrics.result();
  return result;
}

}  // namespace reset_uio
