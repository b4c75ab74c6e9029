// The certified interval on the sampled path (SampledEstimator, interval_inflation.h): the
// paper example sampled at 100 Hz by simulateSampled (SampledPlant, as plant_sim), v a sine,
// x(0) at the box's corners (the truth starts on the hull's edge) and inside, noise-free and
// with σ = 0.05 (two seeds): the share of samples with the truth inside the interval (all n
// entries) and the worst excursion, printed and asserted; the uninflated hull misses more
// (the inflation is what holds it); the noise covariance against a Monte Carlo of the filter
// recursion; interval_noise_k's bad values (the option and the YAML key).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "paper_fixture.h"
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/observer/hull_interval.h"
#include "reset_uio/core/runtime/interval_inflation.h"
#include "reset_uio/core/simulation/sampled_simulation.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;

struct Coverage {
  long samples = 0, inside = 0;
  double worst = -INFINITY;  // max of lower - x, x - upper (≤ 0 inside)
  double last_miss = -INFINITY;  // t of the last sample outside
  void add(double t, const Vector& x, const Vector& lower, const Vector& upper) {
    const double out = std::max((lower - x).maxCoeff(), (x - upper).maxCoeff());
    worst = std::max(worst, out);
    inside += out <= 0.0 ? 1 : 0;
    if (out > 0.0) last_miss = std::max(last_miss, t);
    ++samples;
  }
  double share() const { return samples ? static_cast<double>(inside) / static_cast<double>(samples) : 0.0; }
};

struct Shares {
  Coverage reset, baseline, hull;  // inflated R-UIO and C-UIO, the R-UIO's bare hull
};

// x(0): the 8 corners of [-20, 20]³ and 4 points inside.
std::vector<Vector> initialStates() {
  std::vector<Vector> x0;
  for (int c = 0; c < 8; ++c)
    x0.push_back((Vector(3) << (c & 1 ? 20 : -20), (c & 2 ? 20 : -20), (c & 4 ? 20 : -20)).finished());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-20.0, 20.0);
  for (int k = 0; k < 4; ++k) x0.push_back((Vector(3) << uniform(rng), uniform(rng), uniform(rng)).finished());
  return x0;
}

Shares coverage(double sigma, const std::vector<std::uint64_t>& seeds, double t_end = 10.0) {
  const ObserverConfig config = test::paperObserver();
  Shares shares;
  for (const std::uint64_t seed : seeds) {
    for (const Vector& x0 : initialStates()) {
      SimulationOptions o;
      o.x0 = x0;
      o.box_lower = Vector::Constant(3, -20.0);
      o.box_upper = Vector::Constant(3, 20.0);
      o.t_end = t_end;
      o.u = [](double t) { Vector u(1); u << std::sin(t); return u; };
      o.v = [](double t) { Vector v(1); v << 0.5 * std::sin(2.0 * t) + 0.2; return v; };
      SamplingOptions s;
      s.sample_rate = 100.0;
      s.noise_sigma = sigma;
      s.noise_seed = seed;
      const Trajectory tr = simulateSampled(config, o, s).trajectory;
      EXPECT_EQ(tr.x_lower.size(), tr.t.size());
      EXPECT_EQ(tr.x_upper_baseline.size(), tr.t.size());
      for (size_t k = 0; k < tr.t.size(); ++k) {
        shares.reset.add(tr.t[k], tr.x[k], tr.x_lower[k], tr.x_upper[k]);
        shares.baseline.add(tr.t[k], tr.x[k], tr.x_lower_baseline[k], tr.x_upper_baseline[k]);
        const StateInterval hull = hullInterval(tr.x_hat[k], tr.vertices[k]);
        shares.hull.add(tr.t[k], tr.x[k], hull.lower, hull.upper);
      }
    }
  }
  return shares;
}

void print(const char* name, const Shares& s) {
  std::cout << name << ": inside R-UIO " << 100.0 * s.reset.share() << " % (worst excursion "
            << s.reset.worst << "), C-UIO " << 100.0 * s.baseline.share() << " % (worst "
            << s.baseline.worst << "), R-UIO hull without inflation " << 100.0 * s.hull.share()
            << " % (worst " << s.hull.worst << "), " << s.reset.samples << " samples\n";
}

TEST(IntervalCoverage, NoiseFreeSampled) {
  const Shares s = coverage(0.0, {1});
  print("noise-free 100 Hz", s);
  EXPECT_GE(s.reset.share(), 0.999);
  EXPECT_GE(s.baseline.share(), 0.999);
  // The misses: the first flowed sample (t = h), where no second difference is known yet.
  EXPECT_LE(s.reset.last_miss, 0.01 + 1e-9);
  EXPECT_LE(s.baseline.last_miss, 0.01 + 1e-9);
  // Without the sampling term the corners' truth leaves the hull: the inflation is needed.
  EXPECT_LT(s.hull.share(), s.reset.share() - 0.01);
}

TEST(IntervalCoverage, NoisySampled) {
  const Shares s = coverage(0.05, {3, 4});
  print("sigma 0.05 100 Hz", s);
  EXPECT_GE(s.reset.share(), 0.99);
  EXPECT_GE(s.baseline.share(), 0.99);
  EXPECT_LT(s.hull.share(), 0.9);  // the bare hull shrinks below the noise
}

// The estimator's interval is the hull widened by the sampling and noise bounds.
TEST(IntervalCoverage, EstimatorApi) {
  const ObserverConfig config = test::paperObserver();
  EstimatorOptions o = test::paperOptions();
  o.noise_sigma = 0.05;
  SampledEstimator est(config, o);
  const StateInterval before = est.interval();  // before any sample: the box
  EXPECT_TRUE(before.lower.isApprox(o.box_lower));
  EXPECT_TRUE(before.upper.isApprox(o.box_upper));
  SampledPlant plant(config.plant, 0.01, (Vector(3) << -5, 3, 10).finished(), 0.05, 9);
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.01 * k;
    const Vector u = Vector::Constant(1, std::sin(t));
    est.process({t, u, plant.output()});
    plant.step(u, Vector::Constant(1, 0.5 * std::sin(2.0 * t) + 0.2));
  }
  const StateInterval hull = est.hull(), inflated = est.interval();
  const Vector widen = est.samplingErrorBound() + est.noiseErrorBound();
  EXPECT_TRUE((hull.lower - inflated.lower).isApprox(widen, 1e-12));
  EXPECT_TRUE((inflated.upper - hull.upper).isApprox(widen, 1e-12));
  const StateInterval base = est.baselineInterval(), base_hull = est.baselineHull();
  const Vector widen_b = est.baselineSamplingErrorBound() + est.noiseErrorBound();
  EXPECT_TRUE((base.upper - base_hull.upper).isApprox(widen_b, 1e-12));
  // The C-UIO's vertices: e^{N t} e_vi(0), the same initial set flowed without jumps.
  const Matrix expected = discretize(config.cuio.N, Matrix::Zero(3, 0), est.timeSinceStart()).Phi *
                          est.initialSet().vertexErrors();
  EXPECT_LT((est.baselineVertices() - expected).norm(), 1e-9 * (1.0 + expected.norm()));
  // The noise term: k σ √Σ_jj with k = 4 (the default).
  const Matrix Sigma = estimateNoiseCovariance(config, 0.01);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(est.noiseErrorBound()(j), 4.0 * 0.05 * std::sqrt(Sigma(j, j)), 1e-12);
  EXPECT_TRUE(inflated.lower.allFinite() && inflated.upper.allFinite());
}

// Σ₁ against the sampled C-UIO's noise part driven by white noise (the filter recursion of
// ResetObserver itself, ζ from Z with y = n, x̂ = Z - E y): the sample covariance after
// the transient, within Monte Carlo error.
TEST(IntervalCoverage, NoiseCovarianceMatchesTheFilter) {
  const ObserverConfig config = test::paperObserver();
  const double h = 0.01;
  const Matrix Sigma = estimateNoiseCovariance(config, h);
  ResetObserver filter(config.cuio, config.plant.C);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector n_last = Vector::Zero(2), u = Vector::Zero(1);
  filter.initialize(Vector::Zero(3), n_last);
  Matrix S = Matrix::Zero(3, 3);
  const long kBurn = 2000, kSamples = 60000;
  for (long k = 0; k < kBurn + kSamples; ++k) {
    const Vector n = (Vector(2) << normal(rng), normal(rng)).finished();
    filter.flow(h, u, n_last, n);
    n_last = n;
    if (k >= kBurn) {
      const Vector x_hat = filter.estimate(n);  // the x̂ error from noise (plant at rest)
      S += x_hat * x_hat.transpose() / static_cast<double>(kSamples);
    }
  }
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(S(j, j), Sigma(j, j), 0.05 * Sigma(j, j)) << j;
}

TEST(IntervalCoverage, BadIntervalNoiseK) {
  const ObserverConfig config = test::paperObserver();
  for (const double k : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EstimatorOptions o = test::paperOptions();
    o.interval_noise_k = k;
    expectErrorNaming("interval_noise_k", [&] { SampledEstimator(config, o); });
  }
  EstimatorOptions o = test::paperOptions();
  o.interval_noise_k = 0.0;  // the noise term off
  SampledEstimator est(config, o);
  EXPECT_EQ(est.options().interval_noise_k, 0.0);
  YAML::Node node = YAML::LoadFile(test::sourcePath("config/paper_example_node.yaml"));
  EXPECT_EQ(parseEstimatorOptions(node, 3, "~").interval_noise_k, kDefaultIntervalNoiseK);
  node["interval_noise_k"] = 2.5;
  EXPECT_EQ(parseEstimatorOptions(node, 3, "~").interval_noise_k, 2.5);
  node["interval_noise_k"] = -0.5;
  expectErrorNaming("interval_noise_k", [&] { parseEstimatorOptions(node, 3, "~"); });
  expectErrorNaming("dt", [&] { estimateNoiseCovariance(config, 0.0); });
  expectErrorNaming("N", [&] { fadingGain(Matrix::Identity(2, 2), Matrix::Identity(2, 1), 1.0); });
}

}  // namespace
}  // namespace reset_uio
