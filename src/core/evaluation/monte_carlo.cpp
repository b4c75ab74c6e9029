#include "reset_uio/core/evaluation/monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "reset_uio/core/common/errors.h"
#include "core/common/fork_pool.h"
#include "reset_uio/core/model/initial_box.h"
#include "reset_uio/core/common/number_text.h"

namespace reset_uio {

void MonteCarloOptions::validate(int n) const {
  if (trials < 1) throw Error(ErrorKind::kConfig, "monte_carlo/trials", "must be >= 1");
  if (box_lower.size() != 0 || box_upper.size() != 0)  // empty: the default [-20, 20]ⁿ
    InitialBox{box_lower, box_upper}.validate(n, "monte_carlo/initial_state_box");
  if (!(half_width >= 0.0) || !std::isfinite(half_width))
    throw Error(ErrorKind::kConfig, "monte_carlo/half_width", "must be a finite number >= 0");
  for (int i : uncertain)
    if (i < 0 || i >= n)
      throw Error(ErrorKind::kConfig, "monte_carlo/uncertain",
                  "state " + std::to_string(i + 1) + " is not in 1.." + std::to_string(n));
  if (!(t_end > 0.0) || !std::isfinite(t_end)) throw Error(ErrorKind::kConfig, "monte_carlo/t_end", "must be > 0");
  if (!(dt > 0.0) || !(dt <= t_end)) throw Error(ErrorKind::kConfig, "monte_carlo/dt", "must be in (0, t_end]");
  if (!(improvement_threshold >= 0.0) || !std::isfinite(improvement_threshold))
    throw Error(ErrorKind::kConfig, "monte_carlo/improvement_threshold", "must be >= 0");
  if (jobs < 1) throw Error(ErrorKind::kConfig, "jobs", "must be >= 1");
  if (x_hat0.size() != 0) {
    requireShape(x_hat0, n, 1, "monte_carlo/x_hat0");
    requireFinite(x_hat0, "monte_carlo/x_hat0");
  }
  if (!(std::isfinite(slab_k) && slab_k >= 0.0))
    throw Error(ErrorKind::kConfig, "monte_carlo/slab_k", "must be a finite number >= 0");
  supervisor.validate();
  sampling.validate();
  // A sampled run's steady RMS is over (transient, t_end]: empty, it would be NaN.
  if (sampling.sampled() && !(sampling.transient < t_end))
    throw Error(ErrorKind::kConfig, "monte_carlo/t_end",
                "must exceed the transient window (" + formatShort(sampling.transient) +
                    " s) on a sampled run: the steady RMS is over t > transient");
}

std::vector<int> defaultUncertainStates(const Matrix& C) {
  std::vector<int> out;
  for (long i = 0; i < C.cols(); ++i) {
    bool measured = false;
    for (long r = 0; r < C.rows() && !measured; ++r) {
      Vector unit = Vector::Zero(C.cols());
      unit(i) = 1.0;
      measured = (C.row(r).transpose() - unit).cwiseAbs().maxCoeff() == 0.0;
    }
    if (!measured) out.push_back(static_cast<int>(i));
  }
  return out;
}

int improvementBand(double improvement) {
  if (!(improvement >= 20.0)) return 0;
  return std::min(4, static_cast<int>(improvement / 20.0));
}

InitialBox monteCarloBox(int n, const MonteCarloOptions& o) {
  return {o.box_lower.size() ? o.box_lower : Vector::Constant(n, -20.0),
          o.box_upper.size() ? o.box_upper : Vector::Constant(n, 20.0)};
}

Matrix monteCarloInitialStates(int n, const MonteCarloOptions& o) {
  const InitialBox box = monteCarloBox(n, o);
  const Vector &lo = box.lower, &hi = box.upper;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Matrix X(n, o.trials);
  for (int k = 0; k < o.trials; ++k)
    for (int i = 0; i < n; ++i) X(i, k) = lo(i) + (hi(i) - lo(i)) * unit(rng);
  return X;
}

namespace {

double improvement(double baseline, double reset) {
  return baseline > 0.0 ? 100.0 * (baseline - reset) / baseline : 0.0;
}

}  // namespace

SimulationOptions monteCarloTrialOptions(const ObserverConfig& config, const MonteCarloOptions& o,
                                         const Vector& x0) {
  const long n = config.plant.n();
  SimulationOptions sim;
  sim.x_hat0 = o.x_hat0.size() ? o.x_hat0 : Vector::Zero(n);  // x̂(0) = 0: the paper
  sim.x_hat0_mode = o.x_hat0_mode;
  sim.slab_k = o.slab_k;
  sim.supervisor = o.supervisor;
  sim.settling = o.settling;
  sim.t_end = o.t_end;
  sim.dt = o.dt;
  sim.record = false;
  if (o.make_u) sim.u = o.make_u();
  if (o.make_v) sim.v = o.make_v();
  sim.x0 = x0;
  if (o.x_hat0_mode == InitialEstimate::kFromOutput) {
    // The per-trial box below is centred on the truth (an oracle that would make x̂(0) from
    // y(0) exact): from_output gets the honest box, the one x(0) is drawn from.
    const InitialBox box = monteCarloBox(static_cast<int>(n), o);
    sim.box_lower = box.lower;
    sim.box_upper = box.upper;
    return sim;
  }
  sim.box_lower = x0;  // measured states pinned to their true value
  sim.box_upper = x0;
  const std::vector<int> uncertain =
      o.uncertain_given || !o.uncertain.empty() ? o.uncertain : defaultUncertainStates(config.plant.C);
  for (int i : uncertain) {
    if (i < 0 || i >= x0.size()) continue;  // a wrong-sized x0 is simulate()'s error to report
    sim.box_lower(i) -= o.half_width;
    sim.box_upper(i) += o.half_width;
  }
  return sim;
}

namespace {

// A trial's RunComparison as a fork-pool record (fork_pool.h): its index, the four observers'
// RunMetrics (kalman and gdm with a presence flag) and the reset count; the improvements are
// computed from the metrics where the record is read.
constexpr size_t kMetricsLength = 4;
constexpr size_t kTrialRecordLength = 1 + 4 * kMetricsLength + 2 + 1;

void putMetrics(Record& r, size_t at, const RunMetrics& m) {
  r[at] = m.l2_norm;
  r[at + 1] = m.settling_time;
  r[at + 2] = m.transient_l2;
  r[at + 3] = m.steady_rms;
}

RunMetrics getMetrics(const Record& r, size_t at) { return {r[at], r[at + 1], r[at + 2], r[at + 3]}; }

void trialRecord(Record& r, int k, const SimulationResult& result) {
  r.assign(kTrialRecordLength, 0.0);
  r[0] = k;
  putMetrics(r, 1, result.baseline);
  putMetrics(r, 1 + kMetricsLength, result.reset);
  r[1 + 4 * kMetricsLength] = result.kalman.has_value();
  r[2 + 4 * kMetricsLength] = result.gdm.has_value();
  if (result.kalman) putMetrics(r, 1 + 2 * kMetricsLength, *result.kalman);
  if (result.gdm) putMetrics(r, 1 + 3 * kMetricsLength, *result.gdm);
  r[3 + 4 * kMetricsLength] = static_cast<double>(result.resets.size());
}

RunComparison fromTrialRecord(const Record& r) {
  RunComparison c;
  c.baseline = getMetrics(r, 1);
  c.reset = getMetrics(r, 1 + kMetricsLength);
  if (r[1 + 4 * kMetricsLength] != 0.0) c.kalman = getMetrics(r, 1 + 2 * kMetricsLength);
  if (r[2 + 4 * kMetricsLength] != 0.0) c.gdm = getMetrics(r, 1 + 3 * kMetricsLength);
  c.l2_improvement = improvement(c.baseline.l2_norm, c.reset.l2_norm);
  c.ts_improvement = improvement(c.baseline.settling_time, c.reset.settling_time);
  c.resets = static_cast<int>(r[3 + 4 * kMetricsLength]);
  return c;
}

}  // namespace

MonteCarloSummary runMonteCarlo(const ObserverConfig& config, const MonteCarloOptions& o,
                                const TrialProgress& progress, std::vector<RunComparison>* runs_out) {
  const int n = config.plant.n();
  o.validate(n);
  const Matrix X0 = monteCarloInitialStates(n, o);
  std::vector<RunComparison> runs(static_cast<size_t>(o.trials));
  std::vector<bool> have(runs.size(), false);
  int done = 0;
  auto store = [&](const Record& r) {
    const size_t k = static_cast<size_t>(r[0]);
    if (k >= runs.size() || have[k]) return;
    runs[k] = fromTrialRecord(r);
    have[k] = true;
    if (progress) progress(++done, o.trials);  // in the calling thread
  };
  Record buffer;  // one per process, reused
  auto trial = [&](size_t k, Record& record) {
    const SimulationOptions sim = monteCarloTrialOptions(config, o, X0.col(static_cast<long>(k)));
    SamplingOptions sampling = o.sampling;
    sampling.noise_seed += static_cast<std::uint64_t>(k);
    trialRecord(record, static_cast<int>(k),
                o.sampling.sampled() ? simulateSampled(config, sim, sampling) : simulate(config, sim));
  };
  // The trials over o.jobs processes: the one parallel mechanism of the core (fork_pool.h),
  // which the LMI grid needs (CSDP's static state) and the trials can share: they are
  // independent, seeded by their index, and return a few numbers each. Results are the same
  // for any jobs; a worker that dies only costs its trials, which are run here below.
  ForkPoolJob job;
  job.tasks = runs.size();
  job.jobs = o.jobs;
  job.record_length = kTrialRecordLength;
  job.run = [&](size_t k, const EmitRecord& emit) {
    trial(k, buffer);
    emit(buffer);
  };
  job.receive = store;
  runForkPool(job);  // an error of the caller's own share is rethrown here
  for (size_t k = 0; k < runs.size(); ++k)
    if (!have[k]) {  // a worker's that did not arrive: again here (its error, if any, is thrown)
      trial(k, buffer);
      store(buffer);
    }

  MonteCarloSummary s;
  s.trials = o.trials;
  s.law = o.supervisor.law;
  s.sampled = o.sampling.sampled();
  s.kalman = s.sampled && o.sampling.kalman.augmented();
  s.gdm = s.sampled && o.sampling.kalman.gdm();
  const double thr = o.improvement_threshold, pct = 100.0 / o.trials;
  for (const RunComparison& c : runs) {
    const bool l2_up = c.l2_improvement > thr, ts_up = c.ts_improvement > thr;
    const bool l2_down = c.l2_improvement < -thr, ts_down = c.ts_improvement < -thr;
    s.l2_improved_share += l2_up * pct;
    s.ts_improved_share += ts_up * pct;
    s.both_improved_share += (l2_up && ts_up) * pct;
    s.l2_worse_share += l2_down * pct;
    s.ts_worse_share += ts_down * pct;
    s.worse_share += (l2_down || ts_down) * pct;
    s.l2_bands[improvementBand(c.l2_improvement)] += pct;
    s.ts_bands[improvementBand(c.ts_improvement)] += pct;
    s.avg_l2_improvement += c.l2_improvement / o.trials;
    s.avg_ts_improvement += c.ts_improvement / o.trials;
    s.avg_l2_baseline += c.baseline.l2_norm / o.trials;
    s.avg_l2_reset += c.reset.l2_norm / o.trials;
    s.avg_ts_baseline += c.baseline.settling_time / o.trials;
    s.avg_ts_reset += c.reset.settling_time / o.trials;
    s.avg_resets += static_cast<double>(c.resets) / o.trials;
    s.avg_transient_l2_baseline += c.baseline.transient_l2 / o.trials;
    s.avg_transient_l2_reset += c.reset.transient_l2 / o.trials;
    s.avg_steady_rms_baseline += c.baseline.steady_rms / o.trials;
    s.avg_steady_rms_reset += c.reset.steady_rms / o.trials;
    s.avg_transient_l2_improvement += improvement(c.baseline.transient_l2, c.reset.transient_l2) / o.trials;
    if (c.kalman) s.avg_transient_l2_kalman += c.kalman->transient_l2 / o.trials;
    if (c.kalman) s.avg_steady_rms_kalman += c.kalman->steady_rms / o.trials;
    if (c.gdm) s.avg_transient_l2_gdm += c.gdm->transient_l2 / o.trials;
    if (c.gdm) s.avg_steady_rms_gdm += c.gdm->steady_rms / o.trials;
  }
  s.resets_per_second = s.avg_resets / o.t_end;
  if (runs_out) *runs_out = std::move(runs);
  return s;
}

double MonteCarloSummary::steadyRmsRatio() const {
  if (avg_steady_rms_baseline > 0.0) return avg_steady_rms_reset / avg_steady_rms_baseline;
  return avg_steady_rms_reset > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
}

namespace {

struct CriterionName {
  RankCriterion criterion;
  const char* name;
};
constexpr CriterionName kCriteria[] = {
    {RankCriterion::kBoth, "both"},           {RankCriterion::kL2Share, "l2_share"},
    {RankCriterion::kAvgL2, "avg_l2"},        {RankCriterion::kAvgTs, "avg_ts"},
    {RankCriterion::kSteadyRms, "steady_rms"}, {RankCriterion::kResetRate, "reset_rate"}};

}  // namespace

RankCriterion defaultCriterion(const SamplingOptions& sampling) {
  return sampling.sampled() && sampling.noise_sigma > 0.0 ? RankCriterion::kSteadyRms : RankCriterion::kBoth;
}

RankCriterion rankCriterionFromString(const std::string& name) {
  std::string names;
  for (const CriterionName& c : kCriteria) {
    if (name == c.name) return c.criterion;
    names += (names.empty() ? "" : ", ") + std::string(c.name);
  }
  throw Error(ErrorKind::kConfig, "criterion", "unknown criterion '" + name + "' (expected one of " + names + ")");
}

std::string toString(RankCriterion criterion) {
  for (const CriterionName& c : kCriteria)
    if (c.criterion == criterion) return c.name;
  return "both";
}

bool needsSampling(RankCriterion c) { return c == RankCriterion::kSteadyRms || c == RankCriterion::kResetRate; }

bool ranksBetter(const MonteCarloSummary& a, const MonteCarloSummary& b, RankCriterion c, double penalty) {
  // Lexicographic keys, larger is better.
  auto key = [c, penalty](const MonteCarloSummary& s) -> std::array<double, 3> {
    switch (c) {
      case RankCriterion::kBoth: return {s.both_improved_share, s.avg_l2_improvement, 0.0};
      case RankCriterion::kL2Share: return {s.l2_improved_share, s.avg_l2_improvement, 0.0};
      case RankCriterion::kAvgL2: return {s.avg_l2_improvement, s.both_improved_share, 0.0};
      case RankCriterion::kAvgTs: return {s.avg_ts_improvement, s.avg_l2_improvement, 0.0};
      case RankCriterion::kSteadyRms: {
        const double ratio = s.steadyRmsRatio();
        const bool quiet = ratio <= kSteadyRmsTolerance;
        return {quiet ? 1.0 : -ratio, quiet ? s.avg_transient_l2_improvement : 0.0, -s.resets_per_second};
      }
      case RankCriterion::kResetRate:
        return {s.avg_transient_l2_improvement - penalty * s.resets_per_second, -s.steadyRmsRatio(), 0.0};
    }
    return {0.0, 0.0, 0.0};
  };
  return key(a) > key(b);
}

}  // namespace reset_uio
