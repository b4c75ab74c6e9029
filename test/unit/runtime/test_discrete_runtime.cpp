// A discrete design (domain: discrete) end to end: the plant file's keys, design (discrete
// C-UIO, LMI-stab1_d over the jitter periods, the sampled Monte Carlo), check, the observer
// file round trip, and the node's sampled path (simulateSampled runs the SampledEstimator)
// against the hand recursion z_{k+1} = N z_k + G u_k + L y_k.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_fixture.h"
#include "reset_uio/core/baselines/kalman_options.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/design_check.h"
#include "reset_uio/core/design/discrete_uio_design.h"
#include "reset_uio/core/evaluation/observer_design.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/simulation/simulator.h"

using namespace reset_uio;
using test::expectErrorNaming;

namespace {

const char* kDiscretePlant = R"(
A: [[-1, 1, 0], [-1, 0, 0], [0, -1, -1]]
B: [[0], [0], [1]]
C: [[1, 0, 0], [0, 0, 1]]
D: [[-1], [0], [0]]
sample_rate: 100
noise_sigma: 0.05
uio:
  domain: discrete
  sample_jitter: 0.2
  Y: [[1, 1], [1, 1], [1, 1]]
  gain: {method: min_variance}
lmi:
  grid: {lambda_f: [0.05, 0.2], lambda_j: [0.9, 0.99], tau_j: [1, 10]}
monte_carlo:
  trials: 4
  t_end: 8
  initial_state_box: {lower: [-5, -5, -5], upper: [5, 5, 5]}
)";

double paperV(double t) { return 0.5 * std::sin(2.0 * t) + 0.2 + (t >= 0.5 ? 1.0 : 0.0); }

struct Designed {
  PlantConfig plant;
  DesignResult result;
};

const Designed& designed() {
  static const Designed d = [] {
    const YAML::Node root = YAML::Load(kDiscretePlant);
    Designed out{parsePlantConfig(root, UnknownKeys::kReject), {}};
    DesignOptions options = parseDesignOptions(root, out.plant.sys.C);
    options.monte_carlo.sampling.transient = 4.0;
    out.result = designObserver(out.plant, options);
    return out;
  }();
  return d;
}

SimulationOptions runOptions(double t_end) {
  SimulationOptions o;
  o.x0 = (Vector(3) << -5, 3, 10).finished();
  o.x_hat0 = Vector::Zero(3);
  o.box_lower = Vector::Constant(3, -12);
  o.box_upper = Vector::Constant(3, 12);
  o.t_end = t_end;
  o.u = [](double t) { return Vector::Constant(1, std::sin(0.3 * t)); };
  o.v = [](double t) { return Vector::Constant(1, paperV(t)); };
  return o;
}

// 100 Hz, σ = 0.05 (the design's), 10 s transient window.
SamplingOptions noisySampling(std::uint64_t seed) {
  SamplingOptions s;
  s.sample_rate = 100.0;
  s.noise_sigma = 0.05;
  s.noise_seed = seed;
  s.transient = 10.0;
  return s;
}

}  // namespace

TEST(DiscreteRuntime, PlantFileKeysAreReadAndChecked) {
  const PlantConfig p = parsePlantConfig(YAML::Load(kDiscretePlant), UnknownKeys::kReject);
  EXPECT_EQ(p.domain, DesignDomain::kDiscrete);
  EXPECT_DOUBLE_EQ(p.sample_rate, 100.0);
  EXPECT_DOUBLE_EQ(p.sample_jitter, 0.2);
  EXPECT_EQ(p.discrete_gain.method, DiscreteGainSpec::Method::kMinVariance);
  EXPECT_DOUBLE_EQ(p.discrete_gain.noise_sigma(0), 0.05);  // the plant's noise_sigma
  auto with = [](const std::string& from, const std::string& to) {
    std::string text = kDiscretePlant;
    text.replace(text.find(from), from.size(), to);
    return YAML::Load(text);
  };
  expectErrorNaming("uio/domain", [&] { parsePlantConfig(with("domain: discrete", "domain: sampled"), UnknownKeys::kReject); });
  expectErrorNaming("sample_rate", [&] { parsePlantConfig(with("sample_rate: 100", "sample_rate: 0"), UnknownKeys::kReject); });
  expectErrorNaming("uio/sample_jitter", [&] { parsePlantConfig(with("sample_jitter: 0.2", "sample_jitter: 0.7"), UnknownKeys::kReject); });
  expectErrorNaming("uio/gain/method", [&] { parsePlantConfig(with("min_variance", "kalman"), UnknownKeys::kReject); });
  expectErrorNaming("uio/gain/noise_sigma", [&] {
    parsePlantConfig(with("noise_sigma: 0.05", "noise_sigma: 0"), UnknownKeys::kReject);
  });
  const PlantConfig deadbeat = parsePlantConfig(with("gain: {method: min_variance}", "gain: {method: deadbeat}"), UnknownKeys::kReject);
  EXPECT_EQ(deadbeat.discrete_gain.method, DiscreteGainSpec::Method::kDeadbeat);
  // optimal: W₀ from the file's box of x(0) (uniform about x_hat0, default 0), Y and K together.
  const PlantConfig optimal = parsePlantConfig(
      with("gain: {method: min_variance}",
           "gain: {method: optimal, weight: 100, initial_state_box: {lower: [-5, -5, -5], upper: [5, 5, 5]}}"),
      UnknownKeys::kReject);
  EXPECT_EQ(optimal.discrete_gain.method, DiscreteGainSpec::Method::kOptimal);
  EXPECT_DOUBLE_EQ(optimal.discrete_gain.weight, 100.0);
  const CuioDesign d = designDiscreteCuio(optimal.sys, optimal.period(), optimal.Y, optimal.discrete_gain);
  EXPECT_TRUE(isSchur(d.N));
  expectErrorNaming("uio/gain/initial_state_box", [&] {
    parsePlantConfig(with("gain: {method: min_variance}", "gain: {method: optimal}"), UnknownKeys::kReject);
  });
}

TEST(DiscreteRuntime, DesignCertifiesTheJitterAndCheckAgrees) {
  const DesignResult& r = designed().result;
  const ObserverConfig& c = r.observer;
  EXPECT_EQ(c.domain, DesignDomain::kDiscrete);
  EXPECT_DOUBLE_EQ(c.sample_rate, 100.0);
  EXPECT_DOUBLE_EQ(c.sample_jitter, 0.2);
  EXPECT_TRUE(isSchur(c.cuio.N));
  EXPECT_GT(r.best().lmi.margins.lmi1, 0.0);
  const std::vector<DesignCheck> checks = checkObserverDesign(c);
  bool saw_schur = false, saw_d = false;
  for (const DesignCheck& k : checks) {
    saw_schur |= k.name == "N_schur";
    saw_d |= k.name == "LMI-stab1_d";
    if (k.name != "jitter_gaps") EXPECT_TRUE(k.ok) << k.name << " = " << k.value << ": " << k.detail;
  }
  EXPECT_TRUE(saw_schur);
  EXPECT_TRUE(saw_d);
  // The observer file keeps the domain, rate and jitter; a continuous check of it would fail.
  const ObserverConfig back = parseObserverConfig(YAML::Load(observerConfigToYaml(c)), UnknownKeys::kReject);
  EXPECT_EQ(back.domain, DesignDomain::kDiscrete);
  EXPECT_DOUBLE_EQ(back.sample_jitter, 0.2);
  EXPECT_LT((back.cuio.N - c.cuio.N).norm(), 1e-14);
  EXPECT_LT((back.cuio.K - c.cuio.K).norm(), 1e-14);
  ObserverConfig as_continuous = c;
  as_continuous.domain = DesignDomain::kContinuous;
  EXPECT_FALSE(failedChecks(checkObserverDesign(as_continuous)).empty());
}

TEST(DiscreteRuntime, SampledPathIsTheHandRecursionNoiseFree) {
  // The C-UIO beside the R-UIO in the SampledEstimator is z_{k+1} = N z_k + G u_k + L y_k.
  const ObserverConfig& c = designed().result.observer;
  SamplingOptions sampling;
  sampling.sample_rate = 100.0;
  sampling.transient = 4.0;
  const SimulationOptions o = runOptions(3.0);
  const SimulationResult run = simulateSampled(c, o, sampling);
  const double h = 0.01;
  SampledPlant sim(c.plant, h, o.x0);
  Vector y = sim.output(), z = o.x_hat0 + c.cuio.E * y;  // x̂_0 = z_0 - E y_0
  double worst = 0.0;
  for (size_t k = 0; k < run.trajectory.t.size(); ++k) {
    worst = std::max(worst, (run.trajectory.x_hat_baseline[k] - (z - c.cuio.E * y)).norm());
    const Vector u = o.u(k * h);
    z = c.cuio.N * z + c.cuio.G * u + c.cuio.L * y;
    sim.step(u, o.v(k * h));
    y = sim.output();
  }
  EXPECT_GT(run.trajectory.t.size(), 250u);
  EXPECT_LT(worst, 1e-9);
  // The exact path has no sample instants for it.
  expectErrorNaming("domain", [&] { simulate(c, runOptions(1.0)); });
}

TEST(DiscreteRuntime, NoisyRunSitsAtTheMinimumVarianceFloorAndResetsDoNotHurtIt) {
  const ObserverConfig& c = designed().result.observer;
  SamplingOptions sampling = noisySampling(3);
  SimulationOptions o = runOptions(40.0);
  o.record = false;
  sampling.kalman.mode = KalmanMode::kGdm;
  const SimulationResult run = simulateSampled(c, o, sampling);
  const double floor = std::sqrt(discreteErrorCovariance(c.cuio, c.plant.C, 0.0025 * Matrix::Identity(2, 2)).trace());
  EXPECT_NEAR(run.baseline.steady_rms, floor, 0.15 * floor) << "floor " << floor;
  EXPECT_LT(run.reset.steady_rms, 1.05 * run.baseline.steady_rms);
  EXPECT_LE(run.reset.transient_l2, run.baseline.transient_l2 * (1.0 + 1e-9));
  std::cout << "discrete R-UIO, sigma 0.05: steady RMS C-UIO " << run.baseline.steady_rms << " R-UIO "
            << run.reset.steady_rms << " (floor " << floor << "), transient C-UIO " << run.baseline.transient_l2
            << " R-UIO " << run.reset.transient_l2 << ", resets " << run.resets.size() << "; GDM steady "
            << run.gdm->steady_rms << " transient " << run.gdm->transient_l2 << "\n";
  ASSERT_TRUE(run.gdm.has_value());
  EXPECT_LT(run.reset.steady_rms, 1.05 * run.gdm->steady_rms);  // the steady goal: within 5 % of GDM
  // The paper's continuous design on the same samples (the comparison the README shows).
  const SimulationResult paper = simulateSampled(test::paperObserver(), o, sampling);
  std::cout << "continuous R-UIO, same run: steady C-UIO " << paper.baseline.steady_rms << " R-UIO "
            << paper.reset.steady_rms << ", transient C-UIO " << paper.baseline.transient_l2 << " R-UIO "
            << paper.reset.transient_l2 << "\n";
  EXPECT_LT(run.reset.steady_rms, 0.6 * paper.reset.steady_rms);
}

TEST(DiscreteRuntime, AStreamOffTheDesignsRateRestartsNamingBothRates) {
  // 100 Hz ± 20 %: 11 ms flows, 20 ms (50 Hz) restarts at that sample with both rates named.
  const ObserverConfig& c = designed().result.observer;
  SampledEstimator est(c, test::paperOptions());
  const Vector u = Vector::Zero(1), y = (Vector(2) << 1.0, 2.0).finished();
  EXPECT_EQ(est.process({0.0, u, y}).status, SampleStatus::kInitialized);
  const EstimatorStep on = est.process({0.011, u, y});
  EXPECT_EQ(on.status, SampleStatus::kFlowed);
  EXPECT_EQ(on.reason, RejectReason::kNone);
  const EstimatorStep off = est.process({0.031, u, y});
  EXPECT_EQ(off.reason, RejectReason::kOffRate);
  EXPECT_NE(off.status, SampleStatus::kRejected);  // a restart at this sample, as a gap
  EXPECT_NE(off.detail.find("100 Hz"), std::string::npos) << off.detail;
  EXPECT_NE(off.detail.find("(50 Hz)"), std::string::npos) << off.detail;
  EXPECT_EQ(est.process({0.041, u, y}).reason, RejectReason::kNone);  // back on the rate
  EXPECT_STREQ(toString(RejectReason::kOffRate), "off_rate");
  // The continuous design has no rate to be off.
  SampledEstimator paper(test::paperObserver(), test::paperOptions());
  paper.process({0.0, u, y});
  EXPECT_EQ(paper.process({0.02, u, y}).reason, RejectReason::kNone);
}

TEST(DiscreteRuntime, JitteredSamplesStayCertifiedAndMoveTheNumbersLittle) {
  // ± 20 % uniform sample-time jitter, what the design certifies: the periods stay inside it,
  // the certified interval covers the state nearly as often as at the fixed rate (within 3
  // points), and the transient and steady indices move by at most 5 % (the unknown input leaks
  // in by MΓ_v(h) ≠ 0, O(h|h - h₀|)).
  const ObserverConfig& c = designed().result.observer;
  const SamplingOptions fixed = noisySampling(5);
  SamplingOptions jittered = fixed;
  jittered.sample_jitter = 0.2;
  const SimulationOptions o = runOptions(40.0);
  const SimulationResult a = simulateSampled(c, o, fixed), b = simulateSampled(c, o, jittered);
  auto coverage = [](const SimulationResult& r) {
    long inside = 0;
    for (size_t k = 0; k < r.trajectory.t.size(); ++k)
      inside += ((r.trajectory.x[k] - r.trajectory.x_lower[k]).minCoeff() >= 0.0 &&
                 (r.trajectory.x_upper[k] - r.trajectory.x[k]).minCoeff() >= 0.0);
    return static_cast<double>(inside) / static_cast<double>(r.trajectory.t.size());
  };
  double longest = 0.0, shortest = 1.0;
  for (size_t k = 1; k < b.trajectory.t.size(); ++k) {
    longest = std::max(longest, b.trajectory.t[k] - b.trajectory.t[k - 1]);
    shortest = std::min(shortest, b.trajectory.t[k] - b.trajectory.t[k - 1]);
  }
  EXPECT_GT(longest, 0.0115);  // the jitter is there ...
  EXPECT_LT(shortest, 0.0085);
  EXPECT_LE(longest, 0.012 + 1e-12);  // ... and inside the certified periods
  EXPECT_GE(shortest, 0.008 - 1e-12);
  // Measured 0.885 -> 0.867 on this run: the leak is outside the vertex hull (no bound on v).
  EXPECT_GE(coverage(b), coverage(a) - 0.03) << coverage(a);
  EXPECT_NEAR(b.reset.transient_l2, a.reset.transient_l2, 0.05 * a.reset.transient_l2);
  EXPECT_NEAR(b.reset.steady_rms, a.reset.steady_rms, 0.05 * a.reset.steady_rms);
  std::cout << "jitter 0 -> 20 %: transient " << a.reset.transient_l2 << " -> " << b.reset.transient_l2
            << ", steady RMS " << a.reset.steady_rms << " -> " << b.reset.steady_rms << ", coverage "
            << coverage(a) << " -> " << coverage(b) << ", resets " << a.resets.size() << " -> " << b.resets.size()
            << "\n";
  SamplingOptions bad = fixed;
  bad.sample_jitter = 0.5;
  expectErrorNaming("sample_jitter", [&] { simulateSampled(c, o, bad); });
}
