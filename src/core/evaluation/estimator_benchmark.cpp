#include "reset_uio/core/evaluation/estimator_benchmark.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/baselines/kalman_baselines.h"
#include "reset_uio/core/observer/output_initialization.h"
#include "reset_uio/core/observer/reset_observer.h"
#include "core/simulation/sampled_metrics.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/simulation/signal_generator.h"

namespace reset_uio {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// x̂(0) of every estimator of the trial at its first sample y(0): the given x̂(0) (zero), or
// from_output's from y(0) (initialVertexSet, as SampledEstimator::start computes it).
Vector trialStart(const TrialInputs& in, const Matrix& C, const Vector& y0) {
  const SimulationOptions& sim = in.simulation;
  return initialVertexSet(sim.x_hat0_mode, sim.x_hat0.size() ? sim.x_hat0 : Vector::Zero(C.cols()),
                          InitialBox{sim.box_lower, sim.box_upper}, C, y0, sim.slab_k, in.sampling.noise_sigma)
      .x_hat0;
}

// (C-Obs) alone on the samples, as SampledEstimator's baseline runs it: started at the
// trial's x̂(0) (trialStart) with y(0), then flowed with u held and y linear between samples.
class CuioColumn : public BenchmarkEstimator {
 public:
  CuioColumn(const ObserverConfig& config, const TrialInputs& in)
      : observer_(config, false), C_(config.plant.C), in_(in) {}  // the design's domain
  void process(const Sample& s) override {
    if (started_) observer_.flow(s.t - t_last_, s.u, y_last_, s.y);
    else observer_.initialize(trialStart(in_, C_, s.y), s.y);
    started_ = true;
    t_last_ = s.t;
    y_last_ = s.y;
    x_hat_ = observer_.estimate(s.y);
  }
  const Vector& estimate() const override { return x_hat_; }

 private:
  ResetObserver observer_;
  Matrix C_;
  TrialInputs in_;
  Vector y_last_, x_hat_;
  double t_last_ = 0.0;
  bool started_ = false;
};

// The R-UIO as the node runs it (SampledEstimator, the auto reset floor of the cell's σ).
class RuioColumn : public BenchmarkEstimator {
 public:
  RuioColumn(const ObserverConfig& config, const TrialInputs& in)
      : estimator_(config, sampledEstimatorOptions(in.simulation, in.sampling, config.plant.n())) {}
  void process(const Sample& s) override {
    const EstimatorStep step = estimator_.process(s);
    if (step.status == SampleStatus::kRejected)  // a fixed-rate noisy run never is; say so if it were
      throw Error(ErrorKind::kInput, "sample_rate", "sample at t = " + std::to_string(s.t) +
                                                        " rejected by the R-UIO: " + step.detail);
    resets_ += static_cast<long>(step.resets.size());
  }
  const Vector& estimate() const override { return estimator_.estimate(); }
  long resets() const override { return resets_; }

 private:
  SampledEstimator estimator_;
  long resets_ = 0;
};

// A Kalman baseline (sample_filter.h), started as KalmanBaselines starts it beside the
// R-UIO: at the first sample, the prior x̂(0) = the trial's (trialStart: 0, or from y(0))
// with P0 = the mean square error of x̂(0) over the trial's box (initialCovariance); its
// k = 0 update with y(0) then shrinks P along the measured directions to ≤ σ² (the slab).
// v̂ is the filter's estimate of v over the last interval.
template <typename Filter>
class FilterColumn : public BenchmarkEstimator {
 public:
  FilterColumn(std::unique_ptr<Filter> filter, const ObserverConfig& config, const TrialInputs& in)
      : filter_(std::move(filter)), C_(config.plant.C), in_(in) {}
  void process(const Sample& s) override {
    if (!filter_->initialized()) {
      const Vector x_hat0 = trialStart(in_, C_, s.y);
      filter_->reset(x_hat0, initialCovariance(x_hat0, in_.simulation.box_lower, in_.simulation.box_upper));
    }
    const FilterStep step = filter_->step(s);
    if (step.status == SampleStatus::kRejected)
      throw Error(ErrorKind::kInput, "sample_rate", "sample at t = " + std::to_string(s.t) +
                                                        " rejected by a Kalman baseline: " + step.detail);
  }
  const Vector& estimate() const override { return filter_->estimate(); }
  bool hasInputEstimate() const override { return true; }
  Vector inputEstimate() const override { return filter_->unknownInputEstimate(); }

 private:
  std::unique_ptr<Filter> filter_;
  Matrix C_;
  TrialInputs in_;
};

// The v of one trial: the sum of the signal's parts, each a fresh copy (a random walk's
// seed advanced by the trial number).
SignalFn trialSignal(const BenchmarkSignal& signal, long m, int trial) {
  std::vector<std::shared_ptr<SignalGenerator>> parts;
  for (const SignalGenerator& g : signal.parts) parts.push_back(std::make_shared<SignalGenerator>(g.withSeed(g.seed() + trial)));
  return [parts, m](double t) {
    Vector w = Vector::Zero(m);
    for (const auto& p : parts) w += p->at(t);
    return w;
  };
}

std::string plantPath(const BenchmarkPlant& plant, const std::string& field) {
  return "plants/" + plant.name + "/" + field;
}

}  // namespace

InitialEstimate benchmarkStartFromString(const std::string& text, const std::string& path) {
  if (text == "zero") return InitialEstimate::kGiven;
  if (text == "from_output") return InitialEstimate::kFromOutput;
  throw Error(ErrorKind::kConfig, path, "expected zero or from_output, got '" + text + "'");
}

const char* benchmarkStartName(InitialEstimate mode) {
  return mode == InitialEstimate::kFromOutput ? "from_output" : "zero";
}

void BenchmarkPlant::validate() const {
  if (name.empty()) throw Error(ErrorKind::kConfig, "plants/name", "must not be empty");
  observer.validate();
  if (!(std::isfinite(sample_rate) && sample_rate > 0.0))
    throw Error(ErrorKind::kConfig, plantPath(*this, "sample_rate"), "must be a finite rate > 0 (Hz)");
  if (!(std::isfinite(transient) && transient > 0.0))
    throw Error(ErrorKind::kConfig, plantPath(*this, "transient"), "must be a finite number of seconds > 0");
  if (!(std::isfinite(t_end) && t_end > transient))
    throw Error(ErrorKind::kConfig, plantPath(*this, "t_end"),
                "must be finite and longer than the transient (the steady RMS needs samples after it)");
  if (signals.empty()) throw Error(ErrorKind::kConfig, plantPath(*this, "signals"), "needs at least one signal");
  monte_carlo.validate(observer.plant.n());
  for (const std::optional<ObserverConfig>* o : {&sampled_observer, &noise_free_observer}) {
    if (!*o) continue;
    const std::string field = plantPath(*this, o == &sampled_observer ? "sampled_observer" : "noise_free_observer");
    (*o)->validate();
    if ((*o)->domain != DesignDomain::kDiscrete)
      throw Error(ErrorKind::kConfig, field, "must be a discrete design (domain: discrete)");
    if (std::abs((*o)->sample_rate - sample_rate) > 1e-9 * sample_rate)
      throw Error(ErrorKind::kConfig, field,
                  "designed for " + formatShort((*o)->sample_rate) + " Hz, the plant is sampled at " +
                      formatShort(sample_rate) + " Hz");
  }
  for (const BenchmarkSignal& s : signals) {
    if (s.name.empty()) throw Error(ErrorKind::kConfig, plantPath(*this, "signals"), "a signal without a name");
    if (s.parts.empty())
      throw Error(ErrorKind::kConfig, plantPath(*this, "signals/" + s.name),
                  "no signal (parseBenchmarkSignal reads them from the spec)");
    for (size_t i = 0; i < s.parts.size(); ++i)
      if (s.parts[i].size() != observer.plant.m())
        throw Error(ErrorKind::kConfig, plantPath(*this, "signals/" + s.name),
                    "part " + std::to_string(i + 1) + " has " + std::to_string(s.parts[i].size()) +
                        " entries, expected " + std::to_string(observer.plant.m()) + " (m)");
  }
}

void BenchmarkOptions::validate() const {
  if (trials < 1) throw Error(ErrorKind::kConfig, "trials", "must be >= 1");
  if (noise_sigmas.empty()) throw Error(ErrorKind::kConfig, "noise_sigmas", "needs at least one sigma");
  for (double s : noise_sigmas)
    if (!(std::isfinite(s) && s >= 0.0))
      throw Error(ErrorKind::kConfig, "noise_sigmas", "every sigma must be finite and >= 0 (units of y)");
}

using ColumnPtr = std::unique_ptr<BenchmarkEstimator>;

std::vector<BenchmarkEstimatorKind> defaultBenchmarkEstimators() {
  return {{"C-UIO", [](const BenchmarkPlant& p, const TrialInputs& in) -> ColumnPtr {
             return std::make_unique<CuioColumn>(p.observer, in);
           }},
          {"R-UIO", [](const BenchmarkPlant& p, const TrialInputs& in) -> ColumnPtr {
             return std::make_unique<RuioColumn>(p.observer, in);
           }},
          {"augmented KF", [](const BenchmarkPlant& p, const TrialInputs& in) -> ColumnPtr {
             AugmentedKalmanOptions o;  // the default q_v and Var v(0) (augmented_kalman.h)
             o.noise_sigma = in.sampling.noise_sigma;
             return std::make_unique<FilterColumn<AugmentedKalman>>(
                 std::make_unique<AugmentedKalman>(p.observer.plant, o), p.observer, in);
           }},
          {"GDM", [](const BenchmarkPlant& p, const TrialInputs& in) -> ColumnPtr {
             return std::make_unique<FilterColumn<GillijnsDeMoor>>(
                 std::make_unique<GillijnsDeMoor>(p.observer.plant, in.sampling.noise_sigma), p.observer, in);
           }}};
}

std::vector<BenchmarkEstimatorKind> benchmarkEstimatorsFor(const std::vector<BenchmarkPlant>& plants) {
  std::vector<BenchmarkEstimatorKind> kinds = defaultBenchmarkEstimators();
  for (const BenchmarkPlant& p : plants)
    if (!p.sampled_observer) return kinds;
  const auto after_ruio = kinds.begin() + 2;
  kinds.insert(after_ruio, {{"sampled C-UIO", [](const BenchmarkPlant& p, const TrialInputs& in) -> ColumnPtr {
                               return std::make_unique<CuioColumn>(p.sampledFor(in.sampling.noise_sigma), in);
                             }},
                            {"sampled R-UIO", [](const BenchmarkPlant& p, const TrialInputs& in) -> ColumnPtr {
                               return std::make_unique<RuioColumn>(p.sampledFor(in.sampling.noise_sigma), in);
                             }}});
  return kinds;
}

const ObserverConfig& BenchmarkPlant::sampledFor(double noise_sigma) const {
  if (!sampled_observer)
    throw Error(ErrorKind::kConfig, "plants/" + name + "/sampled_observer", "missing (the sampled columns need it)");
  return noise_sigma == 0.0 && noise_free_observer ? *noise_free_observer : *sampled_observer;
}

TrialInputs benchmarkTrialInputs(const BenchmarkPlant& plant, const BenchmarkSignal& signal, double noise_sigma,
                                 int trial, const BenchmarkOptions& options) {
  const int n = plant.observer.plant.n();
  if (trial < 0 || trial >= options.trials)
    throw Error(ErrorKind::kConfig, "trials", "trial " + std::to_string(trial) + " is not in 0.." +
                                                  std::to_string(options.trials - 1));
  MonteCarloOptions mc = plant.monte_carlo;
  mc.trials = options.trials;
  mc.seed = options.seed;
  mc.t_end = plant.t_end;
  mc.make_u = nullptr;  // u = 0: the estimators are linear in the known u, it changes no error
  mc.make_v = nullptr;
  mc.x_hat0_mode = plant.x_hat0_mode;  // the suite's x_hat0 decides, not the plant file's
  mc.x_hat0.resize(0);                 // zero: x̂(0) = 0 (the paper)
  const Matrix X0 = monteCarloInitialStates(n, mc);
  TrialInputs in;
  in.simulation = monteCarloTrialOptions(plant.observer, mc, X0.col(trial));
  in.simulation.v = trialSignal(signal, plant.observer.plant.m(), trial);
  in.sampling.sample_rate = plant.sample_rate;
  in.sampling.noise_sigma = noise_sigma;
  in.sampling.noise_seed = options.seed + static_cast<std::uint64_t>(trial);
  in.sampling.transient = plant.transient;
  in.sampling.reset_floor.reset();  // auto: κ trace(P Σ) of the cell's σ (the node's default)
  return in;
}

std::vector<EstimatorCellMetrics> runBenchmarkTrial(const BenchmarkPlant& plant, const BenchmarkSignal& signal,
                                                    double noise_sigma, int trial, const BenchmarkOptions& options,
                                                    const std::vector<BenchmarkEstimatorKind>& kinds) {
  using Clock = std::chrono::steady_clock;
  const ObserverConfig& config = plant.observer;
  const long n = config.plant.n(), q = config.plant.q(), m = config.plant.m();
  const TrialInputs in = benchmarkTrialInputs(plant, signal, noise_sigma, trial, options);
  const SimulationOptions& sim = in.simulation;
  const long steps = sampledSteps(sim, in.sampling, static_cast<int>(n));
  const double h = 1.0 / in.sampling.sample_rate;
  SampledPlant sampled(config.plant, h, sim.x0, noise_sigma, static_cast<unsigned long>(in.sampling.noise_seed));

  struct Column {
    std::unique_ptr<BenchmarkEstimator> estimator;
    SampledMetrics metrics;
    Clock::duration cpu{};
    double v_sq = 0.0;
    long v_count = 0;
  };
  std::vector<Column> columns;
  for (const BenchmarkEstimatorKind& kind : kinds)
    columns.push_back({kind.make(plant, in), SampledMetrics(h, in.sampling.transient, sim.settling)});

  Vector u_held = signalAt(sim.u, 0.0, q, "u");
  for (long k = 0; k <= steps; ++k) {  // the loop of simulateSampled
    const double t = static_cast<double>(k) * h;
    Vector v_held;  // v over [t_{k-1}, t_k]
    if (k > 0) {
      v_held = signalAt(sim.v, static_cast<double>(k - 1) * h, m, "v");
      sampled.step(u_held, v_held);
    }
    const Sample sample{t, u_held, sampled.output()};
    const Vector& x = sampled.state();
    const bool steady = t > in.sampling.transient + 1e-9 * h;  // as SampledMetrics
    for (Column& c : columns) {
      const Clock::time_point start = Clock::now();
      c.estimator->process(sample);
      c.cpu += Clock::now() - start;
      c.metrics.add(k, c.estimator->estimate() - x);
      if (steady && k > 0 && c.estimator->hasInputEstimate()) {
        c.v_sq += (c.estimator->inputEstimate() - v_held).squaredNorm();
        ++c.v_count;
      }
    }
    u_held = signalAt(sim.u, t, q, "u");  // held over [t_k, t_{k+1}]
  }

  std::vector<EstimatorCellMetrics> out;
  for (size_t i = 0; i < columns.size(); ++i) {
    const Column& c = columns[i];
    const RunMetrics r = c.metrics.result();
    EstimatorCellMetrics e;
    e.estimator = kinds[i].name;
    e.transient_l2 = e.transient_l2_max = r.transient_l2;
    e.steady_rms = r.steady_rms;
    e.v_hat_rms = c.v_count ? std::sqrt(c.v_sq / static_cast<double>(c.v_count)) : kNaN;
    e.resets = static_cast<double>(c.estimator->resets());
    e.cpu_us_per_sample =
        std::chrono::duration<double, std::micro>(c.cpu).count() / static_cast<double>(steps + 1);
    out.push_back(e);
  }
  return out;
}

std::vector<BenchmarkCell> runBenchmark(const std::vector<BenchmarkPlant>& plants, const BenchmarkOptions& options,
                                        const std::vector<BenchmarkEstimatorKind>& kinds,
                                        const BenchmarkProgress& progress) {
  options.validate();
  if (plants.empty()) throw Error(ErrorKind::kConfig, "plants", "needs at least one plant");
  if (kinds.empty()) throw Error(ErrorKind::kConfig, "estimators", "needs at least one estimator");
  int total = 0, done = 0;
  for (const BenchmarkPlant& p : plants) {
    p.validate();
    total += static_cast<int>(p.signals.size() * options.noise_sigmas.size());
  }
  std::vector<BenchmarkCell> cells;
  for (const BenchmarkPlant& plant : plants) {
    for (const BenchmarkSignal& signal : plant.signals) {
      for (double sigma : options.noise_sigmas) {
        BenchmarkCell cell{plant.name, signal.name, sigma, {}};
        const double trials = static_cast<double>(options.trials);
        for (int k = 0; k < options.trials; ++k) {
          const std::vector<EstimatorCellMetrics> run = runBenchmarkTrial(plant, signal, sigma, k, options, kinds);
          if (k == 0) {
            cell.estimators = run;
            for (EstimatorCellMetrics& e : cell.estimators) {
              e.transient_l2 /= trials;
              e.steady_rms /= trials;
              e.v_hat_rms /= trials;
              e.resets /= trials;
              e.cpu_us_per_sample /= trials;  // every trial has the same number of samples
            }
            continue;
          }
          for (size_t i = 0; i < run.size(); ++i) {
            EstimatorCellMetrics& e = cell.estimators[i];
            e.transient_l2 += run[i].transient_l2 / trials;
            e.transient_l2_max = std::max(e.transient_l2_max, run[i].transient_l2);
            e.steady_rms += run[i].steady_rms / trials;
            e.v_hat_rms += run[i].v_hat_rms / trials;
            e.resets += run[i].resets / trials;
            e.cpu_us_per_sample += run[i].cpu_us_per_sample / trials;
          }
        }
        cells.push_back(std::move(cell));
        if (progress) progress(++done, total);
      }
    }
  }
  return cells;
}

}  // namespace reset_uio
