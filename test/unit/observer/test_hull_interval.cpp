// The certified interval of hull_interval.h: the hand case, bad sizes, and on the exact path
// the truth inside both intervals (R-UIO, C-UIO) at every recorded instant of 1000 Monte Carlo
// runs of the paper example, x(0) drawn from the box, both starts (x̂(0) = 0, from_output).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "paper_fixture.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/observer/hull_interval.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;

TEST(HullInterval, HandCase) {
  Vector x_hat(2);
  x_hat << 1.0, 2.0;
  Matrix e(2, 3);  // three vertices e_v1..e_v3 as columns
  e << 0.5, -1.0, 0.0,
       2.0, 3.0, 2.5;
  const StateInterval box = hullInterval(x_hat, e);
  // x = x̂ - e: lower = x̂ - max_i e_vi, upper = x̂ - min_i e_vi
  EXPECT_DOUBLE_EQ(box.lower(0), 0.5);
  EXPECT_DOUBLE_EQ(box.upper(0), 2.0);
  EXPECT_DOUBLE_EQ(box.lower(1), -1.0);
  EXPECT_DOUBLE_EQ(box.upper(1), 0.0);
  EXPECT_DOUBLE_EQ(box.width()(1), 1.0);
  expectErrorNaming("vertex_errors", [&] { hullInterval(x_hat, Matrix(3, 2)); });
  expectErrorNaming("vertex_errors", [&] { hullInterval(x_hat, Matrix(2, 0)); });
}

// The worst excursion of x outside [lower, upper] over a run (<= 0 inside).
double worstExcursion(const std::vector<Vector>& x, const std::vector<Vector>& lower,
                      const std::vector<Vector>& upper) {
  double worst = -INFINITY;
  for (size_t k = 0; k < x.size(); ++k)
    worst = std::max({worst, (lower[k] - x[k]).maxCoeff(), (x[k] - upper[k]).maxCoeff()});
  return worst;
}

TEST(HullInterval, TheTruthStaysInsideOnTheExactPath) {
  const ObserverConfig config = test::paperObserver();
  const Vector lower = Vector::Constant(3, -20.0), upper = Vector::Constant(3, 20.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double worst_reset = -INFINITY, worst_baseline = -INFINITY;
  double width_reset = 0.0, width_baseline = 0.0;
  int runs_with_resets = 0;
  const int kRuns = 1000;
  for (int k = 0; k < kRuns; ++k) {
    SimulationOptions o;
    o.x0 = Vector(3);
    for (int i = 0; i < 3; ++i) o.x0(i) = lower(i) + (upper(i) - lower(i)) * uniform(rng);
    o.box_lower = lower;
    o.box_upper = upper;
    o.x_hat0_mode = k % 2 ? InitialEstimate::kFromOutput : InitialEstimate::kGiven;
    o.t_end = 6.0;
    o.dt = 0.05;
    o.u = [](double t) { Vector u(1); u << std::sin(t); return u; };
    o.v = [](double t) { Vector v(1); v << 0.5 * std::sin(2.0 * t) + 0.2; return v; };  // unknown to the observer
    const SimulationResult r = simulate(config, o);
    const Trajectory& tr = r.trajectory;
    ASSERT_EQ(tr.x_lower.size(), tr.t.size());
    worst_reset = std::max(worst_reset, worstExcursion(tr.x, tr.x_lower, tr.x_upper));
    worst_baseline = std::max(worst_baseline, worstExcursion(tr.x, tr.x_lower_baseline, tr.x_upper_baseline));
    width_reset += (tr.x_upper.back() - tr.x_lower.back()).sum() / kRuns;
    width_baseline += (tr.x_upper_baseline.back() - tr.x_lower_baseline.back()).sum() / kRuns;
    runs_with_resets += r.resets.empty() ? 0 : 1;
  }
  // Inside to rounding: e and the vertices are one linear map of the same initial data.
  EXPECT_LE(worst_reset, 1e-9);
  EXPECT_LE(worst_baseline, 1e-9);
  EXPECT_GT(runs_with_resets, kRuns / 2);  // the R-UIO's vertices did jump
  // The interval is not trivially wide: the R-UIO's is the narrower at t = 6 s (its resets).
  EXPECT_LT(width_reset, width_baseline);
  std::printf("worst excursion R-UIO %.3g, C-UIO %.3g; mean width sum at 6 s R-UIO %.4g, C-UIO %.4g\n",
              worst_reset, worst_baseline, width_reset, width_baseline);
}

}  // namespace
}  // namespace reset_uio
