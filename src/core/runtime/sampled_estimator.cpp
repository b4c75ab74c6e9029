#include "reset_uio/core/runtime/sampled_estimator.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/model/initial_box.h"
#include "reset_uio/core/input/value_bound.h"

namespace reset_uio {

namespace {

constexpr int kMaxResetsPerSample = 100;  // beyond this the rest of the interval only flows

}  // namespace

void EstimatorOptions::validate(int n) const {
  if (x_hat0.size() != 0) {
    requireShape(x_hat0, n, 1, "x_hat0");
    requireFinite(x_hat0, "x_hat0");
  }
  InitialBox{box_lower, box_upper}.validate(n, "initial_state_box");
  validateSlabK(slab_k);
  if (!(std::isfinite(max_gap) && max_gap > 0.0))
    throw Error(ErrorKind::kConfig, "max_gap", "must be a positive number of seconds");
  supervisor.validate();
  if (!(std::isfinite(noise_sigma) && noise_sigma >= 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma", "must be a finite std >= 0 (units of y) or auto");
  if (!(std::isfinite(noise_sigma_window) && noise_sigma_window > 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma_window", "must be a finite number of seconds > 0");
  if (reset_floor && !(std::isfinite(*reset_floor) && *reset_floor >= 0.0))
    throw Error(ErrorKind::kConfig, "reset_floor", "must be auto or a finite V >= 0 (0 = off)");
  if (!(std::isfinite(reset_floor_kappa) && reset_floor_kappa > 0.0))
    throw Error(ErrorKind::kConfig, "reset_floor_kappa", "must be a finite number > 0");
  if (max_abs_value && !(*max_abs_value > 0.0))  // .inf allowed: the bound off
    throw Error(ErrorKind::kConfig, "max_abs_value", "must be auto or a number > 0");
  if (!(std::isfinite(interval_noise_k) && interval_noise_k >= 0.0))
    throw Error(ErrorKind::kConfig, "interval_noise_k",
                "must be a finite number >= 0 (k of the interval's noise term; 0 = off)");
}

SampledEstimator::SampledEstimator(const ObserverConfig& config, const EstimatorOptions& options)
    : config_(config),
      options_(options),
      observer_(config, true),
      baseline_(config, false),
      supervisor_(config, options.supervisor),
      t_last_reset_(std::numeric_limits<double>::quiet_NaN()) {
  if (options_.x_hat0.size() == 0) options_.x_hat0 = Vector::Zero(n());
  const EstimatorOptions first = options_;
  commit(first, derive(first));  // the start-up options by the same checks as any change
  x_hat_ = options_.x_hat0;
  x_hat_baseline_ = options_.x_hat0;
  vertex_flow_ = ObserverFlow(config_, FlowInputs::kNone);
  sampling_ = SamplingErrorBound(config_);  // N Hurwitz (ObserverConfig::validate)
  noise_term_ = NoiseIntervalTerm(config_);
}

StateInterval SampledEstimator::bareHull(const Vector& x_hat, const Matrix& vertices) const {
  const StateInterval box{options_.box_lower, options_.box_upper};
  if (!initialized_ || vertices.rows() != n() || vertices.cols() == 0) return box;  // x(0) ∈ box
  StateInterval hull = hullInterval(x_hat, vertices);  // the sizes agree: never a throw
  // Non-finite only after a numerical failure (the restart pending, kNumerical): the state is
  // lost; the box keeps the answer finite until the restart.
  return hull.lower.allFinite() && hull.upper.allFinite() ? hull : box;
}

StateInterval SampledEstimator::widened(const Vector& x_hat, const Matrix& vertices,
                                        const Vector& sampling) const {
  StateInterval box = bareHull(x_hat, vertices);
  if (!initialized_) return box;
  Vector widen = sampling + noiseErrorBound();
  if (!widen.allFinite()) widen.setZero();  // never: the bounds are finite by construction
  box.lower -= widen;
  box.upper += widen;
  return box;
}

StateInterval SampledEstimator::interval() const {
  return widened(x_hat_, supervisor_.vertices(), sampling_.reset());
}
StateInterval SampledEstimator::baselineInterval() const {
  return widened(x_hat_baseline_, baseline_vertices_, sampling_.baseline());
}
StateInterval SampledEstimator::hull() const { return bareHull(x_hat_, supervisor_.vertices()); }
StateInterval SampledEstimator::baselineHull() const { return bareHull(x_hat_baseline_, baseline_vertices_); }

bool SampledEstimator::needsInput() const {
  return q() > 0 && config_.plant.B.cwiseAbs().maxCoeff() > 0.0;
}

void SampledEstimator::reinitialize(const Vector& x_hat0, const Vector& box_lower,
                                    const Vector& box_upper) {
  EstimatorOptions next = options_;
  if (x_hat0.size() != 0) {
    next.x_hat0 = x_hat0;
    next.x_hat0_mode = InitialEstimate::kGiven;
  }
  if (box_lower.size() != 0) next.box_lower = box_lower;
  if (box_upper.size() != 0) next.box_upper = box_upper;
  setOptions(next);  // throws before anything changes
  restart_pending_ = true;
}

void SampledEstimator::setSupervisorOptions(const SupervisorOptions& options) {
  options.validate();  // the caller's own v_floor too (then not used: the floor is derived)
  EstimatorOptions next = options_;
  next.supervisor = options;
  setOptions(next);
}

void SampledEstimator::setNoiseOptions(double noise_sigma, std::optional<double> reset_floor,
                                       double kappa) {
  EstimatorOptions next = options_;
  next.noise_sigma = noise_sigma;
  next.reset_floor = reset_floor;
  next.reset_floor_kappa = kappa;
  setOptions(next);
}

void SampledEstimator::setNoiseSigmaAuto(bool on) {
  EstimatorOptions next = options_;
  next.noise_sigma_auto = on;
  setOptions(next);
}

void SampledEstimator::setOptions(const EstimatorOptions& next) { commit(next, derive(next)); }

SampledEstimator::Derived SampledEstimator::derive(const EstimatorOptions& next) const {
  next.validate(n());
  Derived d;
  d.max_abs_value = checkMagnitudes(next);  // x̂(0), the box within M
  checkStart(next);                         // σ (auto: σ̂ > 0) sets from_output's slab: its work limit
  const NoiseEstimator* noise = nullptr;
  d.unit_floor = unit_floor_;
  if (next.noise_sigma_auto) {
    if (noise_ && noise_->window() == next.noise_sigma_window) {
      noise = &*noise_;  // the running estimate goes on
    } else {
      d.fresh_noise.emplace(config_, next.noise_sigma_window);  // Error(noise_sigma) for a blind design
      if (initialized_)  // the C-UIO's vertex trajectories now: e^{N (t - t_0)} e_vi(0)
        d.fresh_noise->restart(baseline_vertices_);
      noise = &*d.fresh_noise;
    }
    if (d.unit_floor == 0.0) d.unit_floor = autoResetFloor(config_, 1.0, 1.0);  // trace(P Σ) at σ = 1
  }
  d.v_floor = resolveFloor(next, noise, d.unit_floor);
  // The derived floor, as the start-up path checks it: κ trace(P Σ) overflows for κ = 1e300 and
  // σ = 1e5 (both in range alone); with auto, κ trace(P Σ₁) must be finite for σ̂ to scale it.
  const bool auto_floor = !next.reset_floor.has_value();
  const double per_unit = next.reset_floor_kappa * d.unit_floor;
  if (auto_floor && !(std::isfinite(d.v_floor) && (!next.noise_sigma_auto || std::isfinite(per_unit)))) {
    std::ostringstream out;
    out << "the auto reset floor kappa trace(P Sigma) = "
        << (next.noise_sigma_auto ? per_unit : d.v_floor) << " with reset_floor_kappa = " << next.reset_floor_kappa
        << (next.noise_sigma_auto ? std::string(" per unit sigma^2 (noise_sigma auto)")
                                  : ", noise_sigma = " + std::to_string(next.noise_sigma))
        << " is no finite V: lower reset_floor_kappa or noise_sigma, or give reset_floor a number";
    throw Error(ErrorKind::kConfig, "reset_floor", out.str());
  }
  SupervisorOptions supervisor = next.supervisor;
  supervisor.v_floor = d.v_floor;
  supervisor.validate();
  return d;
}

void SampledEstimator::commit(const EstimatorOptions& next, Derived d) {
  options_ = next;
  options_.supervisor.v_floor = d.v_floor;
  max_abs_value_ = d.max_abs_value;
  unit_floor_ = d.unit_floor;
  if (!options_.noise_sigma_auto)
    noise_.reset();
  else if (d.fresh_noise)
    noise_ = std::move(d.fresh_noise);
  supervisor_.setOptions(options_.supervisor);  // validated by derive()
  floor_from_estimate_ = false;  // the estimate's floor is re-resolved at the next sample
}

double SampledEstimator::resolveFloor(const EstimatorOptions& o, const NoiseEstimator* noise,
                                      double unit_floor) const {
  if (o.reset_floor) return *o.reset_floor;  // the number given (0 = off)
  if (o.noise_sigma_auto)  // κ σ̂² trace(P Σ₁); 0 (the paper's rule) until σ̂ is valid
    return noise && noise->valid() ? o.reset_floor_kappa * noise->sigma() * noise->sigma() * unit_floor : 0.0;
  return autoResetFloor(config_, o.noise_sigma, o.reset_floor_kappa);  // κ trace(P Σ), 0 for σ = 0
}

void SampledEstimator::updateNoiseEstimate(double dt, const Vector& y) {
  // the C-UIO's residual y - C x̂, judged by the C-UIO's vertex errors at t_k (advance flowed them)
  noise_->add(dt, y - config_.plant.C * x_hat_baseline_, baseline_vertices_);
  if (!options_.noise_sigma_auto || options_.reset_floor || !noise_->valid()) return;
  if (floor_from_estimate_ && t_last_ >= t_floor_update_ &&
      t_last_ - t_floor_update_ < kNoiseFloorUpdatePeriod)
    return;
  const double v_floor = resolveFloor(options_, &*noise_, unit_floor_);
  // κ σ̂² trace(P Σ₁) is finite for the σ̂ of setOptions; should σ̂ grow past what a double
  // holds, the floor in force is kept (process() never throws)
  if (!std::isfinite(v_floor)) return;
  options_.supervisor.v_floor = v_floor;  // from the next sample's decision on
  supervisor_.setOptions(options_.supervisor);
  t_floor_update_ = t_last_;
  floor_from_estimate_ = true;
}

SampleRules SampledEstimator::rules(const Sample& sample) const {
  const bool running = initialized_ && !restart_pending_;
  SampleRules r;
  r.bound_auto = !options_.max_abs_value.has_value();
  r.p = p();
  const Vector none;  // (no copy of y_last_)
  r.y_bound = runTimeBound(max_abs_value_, r.bound_auto, running ? y_last_ : none);
  if (!running) return r;
  r.after = t_last_;
  if (sample.t - t_last_ > options_.max_gap) return r;  // a restart: u unused
  r.input = SampleRules::Input::kHeld;
  r.q = q();
  r.input_needed = needsInput();
  r.u_bound = runTimeBound(max_abs_value_, r.bound_auto, u_last_);
  return r;
}

EstimatorStep SampledEstimator::process(const Sample& sample) {
  if (auto bad = checkSample(sample, rules(sample))) return rejectedStep<EstimatorStep>(std::move(*bad));
  if (!initialized_ || restart_pending_)
    return start(sample, RejectReason::kNone);
  if (sample.t - t_last_ > options_.max_gap) {
    std::ostringstream out;
    out << "gap of " << sample.t - t_last_ << " s > max_gap " << options_.max_gap << " s";
    EstimatorStep step = start(sample, RejectReason::kGap);
    step.detail = out.str() + (step.detail.empty() ? "" : "; " + step.detail);
    return step;
  }
  if (const std::string off = offRate(sample.t - t_last_); !off.empty()) {
    EstimatorStep step = start(sample, RejectReason::kOffRate);
    step.detail = off + (step.detail.empty() ? "" : "; " + step.detail);
    return step;
  }
  return advance(sample, sample.u.size() == 0 ? Vector(Vector::Zero(q())) : sample.u);  // checked: B = 0
}

std::string SampledEstimator::offRate(double h) const {
  if (config_.domain != DesignDomain::kDiscrete) return "";
  const double h0 = config_.period(), j = config_.sample_jitter;
  const double lo = h0 * (1.0 - j) * (1.0 - kOffRateSlack), hi = h0 * (1.0 + j) * (1.0 + kOffRateSlack);
  if (h >= lo && h <= hi) return "";
  std::ostringstream out;
  out << "the discrete design is for " << config_.sample_rate << " Hz +- " << 100.0 * j << " % (periods "
      << 1e3 * h0 * (1.0 - j) << " - " << 1e3 * h0 * (1.0 + j) << " ms), this sample came " << 1e3 * h
      << " ms after the last (" << 1.0 / h << " Hz)";
  return out.str();
}

void SampledEstimator::checkStart(const EstimatorOptions& options) const {
  if (options.x_hat0_mode != InitialEstimate::kFromOutput) return;
  // auto: a restart's slab is slab_k σ̂ with σ̂ > 0 (the count depends only on δ = 0 or > 0)
  const double sigma = options.noise_sigma_auto ? 1.0 : options.noise_sigma;
  outputActiveSets(config_.plant.C, InitialBox{options.box_lower, options.box_upper},  // Error(kConfig,
                   Vector::Constant(p(), options.slab_k * sigma));                     // "x_hat0") over the limit
}

double SampledEstimator::checkMagnitudes(const EstimatorOptions& options) const {
  const double M = resolveMaxAbsValue(options.max_abs_value, config_.plant.C, options.box_lower,
                                      options.box_upper);  // Error(kConfig, "initial_state_box")
  requireWithinBound(options.box_lower, M, "initial_state_box/lower");
  requireWithinBound(options.box_upper, M, "initial_state_box/upper");
  if (options.x_hat0_mode == InitialEstimate::kGiven) requireWithinBound(options.x_hat0, M, "x_hat0");
  return M;
}

EstimatorStep SampledEstimator::start(const Sample& sample, RejectReason why) {
  const InitialBox box{options_.box_lower, options_.box_upper};
  InitialVertexSet set;
  try {  // x̂(0) given, or from y(0): box ∩ {|C x - y(0)| ≤ slab_k σ} (output_initialization.h)
    if (options_.x_hat0_mode == InitialEstimate::kFromOutput && options_.noise_sigma_auto &&
        !noiseSigmaEstimateValid())  // σ unknown (not 0): the slab cuts nothing, the box corners
      set = initialFromOutputUnknownNoise(config_.plant.C, box, sample.y);
    else
      set = initialVertexSet(options_.x_hat0_mode, options_.x_hat0, box, config_.plant.C, sample.y,
                             options_.slab_k, noiseSigmaInUse());
  } catch (const Error& err) {  // only the work limit (checked by checkStart): never a throw here
    set = initialFromEstimate(0.5 * (box.lower + box.upper), box);
    set.fallback = true;
    set.note = std::string("x_hat0 from_output refused (") + err.what() +
               "): the box corners, x_hat(0) = the box centre";
  }
  // Every path that sets x̂ checks it (the hardening of restarts): Z(0) = x̂(0) - E y(0) overflows for
  // y(0) = [1e308, -1e308] and x̂ = Z + E y is then NaN. The restart stays pending; x̂ and
  // the vertex set keep their values (the observers are initialised again at the next start).
  const Matrix errors = set.vertexErrors();
  const Vector V = (errors.transpose() * config_.reset.P * errors).diagonal();  // V_i = e_viᵀ P e_vi
  observer_.initialize(set.x_hat0, sample.y);   // Z(0) = x̂(0) + E y(0)
  baseline_.initialize(set.x_hat0, sample.y);
  const Vector x_hat = observer_.estimate(sample.y), x_hat_baseline = baseline_.estimate(sample.y);
  if (!set.x_hat0.allFinite() || !errors.allFinite() || !V.allFinite() || !x_hat.allFinite() ||
      !x_hat_baseline.allFinite()) {
    restart_pending_ = true;
    return rejectedStep<EstimatorStep>(
        {RejectReason::kNumerical, "the restart's estimate would be non-finite; restarting at the next y"});
  }
  initial_set_ = std::move(set);
  supervisor_.setOptions(options_.supervisor);
  supervisor_.initialize(initial_set_.vertexErrors(), 0.0);
  baseline_vertices_ = supervisor_.vertices();  // e_vi(0): the C-UIO's own set from here
  sampling_.restart();                          // ζ = 0: both start at x̂(0)
  y_before_ = Vector();
  dt_last_ = 0.0;
  if (noise_) noise_->restart(supervisor_.vertices());  // the C-UIO's transient starts again
  initialized_ = true;
  restart_pending_ = false;
  t_last_ = t_start_ = sample.t;
  t_last_reset_ = std::numeric_limits<double>::quiet_NaN();
  y_last_ = sample.y;
  u_last_ = Vector();
  x_hat_ = x_hat;
  x_hat_baseline_ = x_hat_baseline;
  decision_ = supervisor_.decide();   // τ_1 = t_0 if the law holds at the start
  EstimatorStep step;
  step.status = SampleStatus::kInitialized;
  step.reason = why;
  step.detail = initial_set_.note;
  return step;
}

EstimatorStep SampledEstimator::advance(const Sample& sample, const Vector& u) {
  const double dt = sample.t - t_last_;
  baseline_.flow(dt, u, y_last_, sample.y);   // (C-Obs), u held, y linear between samples
  const DiscreteStep& whole = vertex_flow_.step(dt);
  vertex_work_.noalias() = whole.Phi * baseline_vertices_;  // the C-UIO's e_vi ← e^{N dt} e_vi (or N(dt) e_vi)
  baseline_vertices_.swap(vertex_work_);
  sampling_.addStep(dt, sample.y, y_last_, y_before_, dt_last_, noiseSigmaInUse(), options_.interval_noise_k);
  if (options_.interval_noise_k > 0.0 && noiseSigmaInUse() > 0.0) noise_term_.addStep(dt);  // Σ₁ at the period
  EstimatorStep step;
  step.dt = dt;
  step.status = SampleStatus::kFlowed;
  double flowed = 0.0;
  const int suppressed_before = supervisor_.suppressedByFloor();
  Vector y_from = y_last_;
  for (int events = 0; flowed < dt; ++events) {
    const double rest = dt - flowed;
    // e_vi' = N e_vi up to the first reset instant inside the interval (located), if any
    const double h = options_.supervisor.enable_reset && events < kMaxResetsPerSample
                         ? supervisor_.flowToEvent(rest)
                         : (supervisor_.flow(rest), rest);
    sampling_.flow(std::min(h, rest));
    flowed = h >= rest ? dt : flowed + h;
    const Vector y_to = flowed == dt ? sample.y : Vector(y_last_ + (sample.y - y_last_) * (flowed / dt));
    observer_.flow(h, u, y_from, y_to);       // (R-Obs) flow over the same piece
    y_from = y_to;
    step.decision = supervisor_.decide();     // τ_k and (lyap-trm2)
    if (step.decision.reset && options_.supervisor.enable_reset) {
      step.vertices_before.push_back(supervisor_.vertices());
      step.resets.push_back(jumpTogether(observer_, supervisor_, y_to));
      sampling_.jump();                       // ζ⁺ = H ζ + J w(t_j)
      step.status = SampleStatus::kReset;
      step.decision = supervisor_.decide();   // τ_{k+1} = t_k if the law still holds
    }
  }
  const Vector x_hat = observer_.estimate(sample.y), x_hat_baseline = baseline_.estimate(sample.y);
  if (!x_hat.allFinite() || !x_hat_baseline.allFinite() || !supervisor_.vertices().allFinite() ||
      !supervisor_.lyapunov().allFinite()) {  // finite e with V = eᵀPe overflowing: Inf on ~lyapunov
    restart_pending_ = true;  // the state is lost; the estimates keep their last values
    return rejectedStep<EstimatorStep>({RejectReason::kNumerical, "estimate turned non-finite; restarting"});
  }
  step.suppressed_by_floor = supervisor_.suppressedByFloor() - suppressed_before;
  if (!step.resets.empty()) t_last_reset_ = t_start_ + step.resets.back().t;
  t_last_ = sample.t;
  y_before_.swap(y_last_);  // y_{k-1} for the next second difference (no allocation)
  y_last_ = sample.y;
  dt_last_ = dt;
  u_last_ = u;
  x_hat_ = x_hat;
  x_hat_baseline_ = x_hat_baseline;
  decision_ = step.decision;
  if (noise_) updateNoiseEstimate(dt, sample.y);
  return step;
}

}  // namespace reset_uio
