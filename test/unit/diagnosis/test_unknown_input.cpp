// The unknown input reconstructed from x̂ (unknown_input_estimator.h) and what the C-UIO's
// residual can see of a fault (fault_sensitivity.h), on the paper's example at 100 Hz:
// v̂ against the held v (step, sine; the exact error identity), the filter under noise,
// the rank check and bad input; the DC gains against the observer's own steady state
// (a direct solve of (C-Obs) and a sampled run with a constant fault), and `check`'s table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include "paper_fixture.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/diagnosis/fault_sensitivity.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/diagnosis/unknown_input_estimator.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::paperObserver;
using test::paperOptions;
using test::rows;

constexpr double kRate = 100.0, kH = 1.0 / kRate;
const Vector kX0 = (Vector(3) << -5, -5, 10).finished();

Vector scalar(double v) { return Vector::Constant(1, v); }

// Γ_v = A⁻¹ (e^{Ah} - I) D (the paper's A is invertible), Φ = e^{Ah}: not discretization.h.
struct ZohByHand {
  Matrix Phi, Gamma_v_pinv;
};
ZohByHand zohByHand(const LinearSystem& sys, double h) {
  const Matrix A = sys.A;
  ZohByHand z;
  z.Phi = (A * h).exp();
  const Matrix Gamma_v = A.fullPivLu().solve((z.Phi - Matrix::Identity(3, 3)) * sys.D);
  z.Gamma_v_pinv = Gamma_v.completeOrthogonalDecomposition().pseudoInverse();
  return z;
}

// One run of the paper plant (u = sin t, x(0) = kX0, y + noise of std sigma) through
// SampledEstimator and one UnknownInputEstimator per filter constant; per updated interval
// the errors. The filter is linear, so v̄ - v = [filter of (v̂ - v)] + [filter of v - v]:
// the noise part and the lag part, the latter from the same exact filter step run on v.
struct VhatRun {
  std::vector<double> t;                  // t_k (the interval ends there)
  std::vector<std::vector<double>> err, lag;  // per estimator: v̄ - v_{k-1}, filter(v) - v_{k-1}
  std::vector<double> identity_err;       // raw v̂ - v - Γ_v⁺ (e_k - Φ e_{k-1}) (estimator 0)
  std::vector<double> e_norm;             // ‖e_k‖
  int skipped_jump = 0, updated = 0;
};

VhatRun runVhat(const std::function<double(double)>& v_of_t, double t_end, double sigma,
                const std::vector<double>& taus, double rate = kRate) {
  const ObserverConfig config = paperObserver();
  const double h = 1.0 / rate;
  EstimatorOptions options = paperOptions();
  options.noise_sigma = sigma;  // declared: the auto reset floor (doc/noise.md) stops the noise resets
  SampledEstimator est(config, options);
  std::vector<UnknownInputEstimator> uie;
  for (double tau : taus) uie.emplace_back(config, tau);
  SampledPlant plant(config.plant, h, kX0, sigma, 7);
  const ZohByHand zoh = zohByHand(config.plant, h);
  VhatRun run;
  run.err.resize(taus.size());
  run.lag.resize(taus.size());
  std::vector<double> v_filtered(taus.size());
  Vector u_prev, e_prev;
  double v_prev = 0.0;
  for (long k = 0; k <= std::lround(t_end * rate); ++k) {
    const double t = k * h;
    const Sample s{t, u_prev, plant.output()};
    const EstimatorStep step = est.process(s);
    const Vector e = est.estimate() - plant.state();
    bool updated = false;
    for (size_t i = 0; i < uie.size(); ++i) updated = uie[i].observe(step, est.estimate(), s.u) || updated;
    if (step.status == SampleStatus::kReset) ++run.skipped_jump;
    if (updated) {
      for (size_t i = 0; i < taus.size(); ++i) {
        const double alpha = taus[i] > 0.0 && run.updated ? std::exp(-h / taus[i]) : 0.0;
        v_filtered[i] = alpha * v_filtered[i] + (1.0 - alpha) * v_prev;
        run.err[i].push_back(uie[i].estimate()(0) - v_prev);
        run.lag[i].push_back(v_filtered[i] - v_prev);
      }
      ++run.updated;
      run.t.push_back(t);
      const double predicted = (zoh.Gamma_v_pinv * (e - zoh.Phi * e_prev))(0);  // (2)
      run.identity_err.push_back(uie[0].raw()(0) - v_prev - predicted);
      run.e_norm.push_back(e.norm());
    }
    e_prev = e;
    u_prev = scalar(std::sin(t));
    v_prev = v_of_t(t);
    plant.step(u_prev, scalar(v_prev));
  }
  return run;
}

// max over t ≥ t_from of |x_k|, and the RMS.
double maxAfter(const VhatRun& r, const std::vector<double>& x, double t_from) {
  double m = 0.0;
  for (size_t k = 0; k < x.size(); ++k)
    if (r.t[k] >= t_from) m = std::max(m, std::abs(x[k]));
  return m;
}
double rmsAfter(const VhatRun& r, const std::vector<double>& x, double t_from) {
  double s = 0.0;
  long count = 0;
  for (size_t k = 0; k < x.size(); ++k)
    if (r.t[k] >= t_from) s += x[k] * x[k], ++count;
  return std::sqrt(s / static_cast<double>(count));
}
double rmsDifferenceAfter(const VhatRun& r, const std::vector<double>& a, const std::vector<double>& b,
                          double t_from) {
  std::vector<double> d(a.size());
  for (size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return rmsAfter(r, d, t_from);
}

// --- (1) on the exact state: v̂ = v to rounding, and the filter's exact step --------------

TEST(UnknownInput, ExactStateGivesTheHeldInputAndTheFilterItsExactStep) {
  const ObserverConfig config = paperObserver();
  const double tau = 0.3;
  UnknownInputEstimator raw(config), filtered(config, tau);
  SampledPlant plant(config.plant, kH, kX0);
  const double alpha = std::exp(-kH / tau);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vector x_prev = plant.state(), u = scalar(std::cos(0.1 * k));
    const double v = k < 50 ? 0.0 : 1.0;  // the filter starts at 0 and then sees a unit step
    plant.step(u, scalar(v));
    ASSERT_TRUE(raw.update(kH, x_prev, plant.state(), u, false)) << raw.reason();
    ASSERT_TRUE(filtered.update(kH, x_prev, plant.state(), u, false));
    worst = std::max(worst, std::abs(raw.estimate()(0) - v));
    if (k >= 50) {  // v̄ = 1 - α^{k-49} after k - 49 steps of the unit step
      EXPECT_NEAR(filtered.estimate()(0), 1.0 - std::pow(alpha, k - 49), 1e-9) << k;
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_TRUE(raw.valid());
  EXPECT_EQ(raw.status(), UnknownInputStatus::kUpdated);
  EXPECT_NEAR(raw.rankRatio(), 1.0, 0.01);  // Γ_v ≈ h D
  std::printf("[ v_hat ] exact state, 200 steps: max |v_hat - v| = %.3g\n", worst);
}

// --- (a) the paper's run, noise-free: step and sine v ---------------------------------------
// ‖e‖ stays above 1e-9 on the sampled path (y linear between samples: an intersample error
// of O(h²)), so the issue's |v̂ - v| < 1e-6 (1 + |v|) once ‖e‖ < 1e-9 never applies. Instead:
// the identity (2) over the whole run, and the steady error measured (doc/fdi.md), O(h²).

constexpr double kSteady = 20.0;  // s: the transient's share of e is then below the intersample error

struct Tracking {
  double e_min = 0.0, e_max = 0.0, err = 0.0, identity = 0.0, err_from_15 = 0.0;  // the step is at 15 s
};
Tracking tracks(const char* name, const std::function<double(double)>& v_of_t, double rate) {
  const VhatRun r = runVhat(v_of_t, 30.0, 0.0, {0.0}, rate);
  Tracking m;
  m.e_min = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= kSteady) m.e_min = std::min(m.e_min, r.e_norm[k]);
  m.e_max = maxAfter(r, r.e_norm, kSteady);
  m.err = maxAfter(r, r.err[0], kSteady);
  m.identity = maxAfter(r, r.identity_err, 0.0);
  m.err_from_15 = maxAfter(r, r.err[0], 15.0);
  std::printf("[ v_hat ] %s v, %.0f Hz noise-free: %d intervals, %d with a jump skipped; t >= %.0f s: "
              "||e|| in [%.3g, %.3g], max |v_hat - v| = %.3g (t >= 15 s: %.3g); identity (2) max residual %.3g\n",
              name, rate, r.updated, r.skipped_jump, kSteady, m.e_min, m.e_max, m.err, m.err_from_15, m.identity);
  EXPECT_GT(r.updated, 29.5 * rate) << name;  // every interval but the jumps
  EXPECT_LT(m.identity, 1e-9) << name;        // (2), transient included (there |Γ_v⁺ e| ~ 1e3)
  return m;
}

TEST(UnknownInput, PaperRunTracksAStepAndASine) {
  const auto step = [](double t) { return t < 15.0 ? 0.0 : 1.0; };
  const auto sine = [](double t) { return 0.5 * std::sin(2.0 * t) + 0.2; };
  for (const Tracking& m : {tracks("step", step, kRate), tracks("sine", sine, kRate)}) {
    EXPECT_GT(m.e_min, 1e-9);  // the condition ‖e‖ < 1e-9 is never met at 100 Hz
    EXPECT_LT(m.err, 3e-5);    // measured 1.3e-5 (step), 1.2e-5 (sine)
  }
  // O(h²): ten times the rate, about a hundredth of the error
  const Tracking fast = tracks("sine", sine, 10.0 * kRate), slow = tracks("sine", sine, kRate);
  EXPECT_GT(slow.err / fast.err, 30.0);
}

// --- (b) σ = 0.05: the filter ------------------------------------------------------------

TEST(UnknownInput, FilterLowersTheNoiseOfVHat) {
  const std::vector<double> taus = {0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0};
  const VhatRun r = runVhat([](double t) { return 0.5 * std::sin(2.0 * t) + 0.2; }, 30.0, 0.05, taus);
  std::printf("[ v_hat ] sigma 0.05: %d intervals, %d with a jump skipped\n", r.updated, r.skipped_jump);
  std::vector<double> rms, noise, lag;
  for (size_t i = 0; i < taus.size(); ++i) {
    rms.push_back(rmsAfter(r, r.err[i], 10.0));
    lag.push_back(rmsAfter(r, r.lag[i], 10.0));
    noise.push_back(rmsDifferenceAfter(r, r.err[i], r.lag[i], 10.0));
    std::printf("[ v_hat ] sigma 0.05, v = 0.5 sin 2t + 0.2, tau = %.2f s (bandwidth %.3g Hz): RMS(v_hat - v) "
                "= %.4g (noise part %.4g, lag part %.4g)\n", taus[i],
                taus[i] > 0 ? 1.0 / (2 * M_PI * taus[i]) : std::numeric_limits<double>::infinity(), rms[i],
                noise[i], lag[i]);
  }
  for (size_t i = 1; i < taus.size(); ++i) {
    EXPECT_LT(rms[i], rms[0]) << taus[i];
    EXPECT_LT(noise[i], noise[i - 1]) << taus[i];  // a longer τ: less noise, more lag
    EXPECT_GT(lag[i], lag[i - 1]) << taus[i];
  }
  EXPECT_LT(rms[5], 0.35);  // τ = 0.3 s: measured 0.29 (σ = 0.05, seed 7)
}

// --- (c) the rank check and bad input --------------------------------------------------------

// x' = [0 ω; -ω 0] x + D v, y = x: Γ_v = ∫₀ʰ e^{Aσ} dσ D vanishes at h = 2π/ω.
ObserverConfig oscillator(const Matrix& D) {
  ObserverConfig c;
  const double w = 2.0 * M_PI;
  c.plant.A = rows({{0, w}, {-w, 0}});
  c.plant.B = Matrix::Zero(2, 0);
  c.plant.C = Matrix::Identity(2, 2);
  c.plant.D = D;
  return c;
}

TEST(UnknownInput, RankLossAtAPeriodIsSaidAndNothingPublished) {
  UnknownInputEstimator uie(oscillator(rows({{1}, {0}})));
  const Vector x0 = Vector::Zero(2), x1 = (Vector(2) << 0.01, 0.0).finished();
  EXPECT_TRUE(uie.update(0.01, x0, x1, Vector(), false)) << uie.reason();  // q = 0: u empty
  EXPECT_TRUE(uie.valid());
  EXPECT_FALSE(uie.update(1.0, x0, x1, Vector(), false));  // h = 2π/ω: one full turn
  EXPECT_FALSE(uie.valid());
  EXPECT_EQ(uie.status(), UnknownInputStatus::kRankDeficient);
  EXPECT_NE(uie.reason().find("Gamma_v has lost column rank"), std::string::npos) << uie.reason();
  EXPECT_LT(uie.rankRatio(), kUnknownInputRankTolerance);
  EXPECT_TRUE(uie.update(0.5, x0, x1, Vector(), false));   // half a turn: Γ_v = (2/ω) D... rank back
  EXPECT_TRUE(uie.valid());

  UnknownInputEstimator zero_column(oscillator(rows({{1, 0}, {0, 0}})));  // D's 2nd column 0
  EXPECT_FALSE(zero_column.update(0.01, x0, x1, Vector(), false));
  EXPECT_EQ(zero_column.status(), UnknownInputStatus::kRankDeficient);
  EXPECT_LT(zero_column.rankRatio(), 1e-12);
}

TEST(UnknownInput, BadInputIsSkippedWithAReasonAndVHatHeld) {
  const ObserverConfig config = paperObserver();
  expectErrorNaming("unknown_input_filter", [&] { UnknownInputEstimator(config, -1.0); });
  expectErrorNaming("unknown_input_filter", [&] { UnknownInputEstimator(config, std::nan("")); });
  ObserverConfig broken = config;
  broken.plant.D = Matrix::Zero(2, 1);
  expectErrorNaming("D", [&] { UnknownInputEstimator{broken}; });

  UnknownInputEstimator uie(config);
  EXPECT_FALSE(uie.valid());
  EXPECT_EQ(uie.status(), UnknownInputStatus::kNone);
  SampledPlant plant(config.plant, kH, kX0);
  const Vector x0 = plant.state(), u = scalar(0.3);
  plant.step(u, scalar(0.7));
  const Vector x1 = plant.state();
  ASSERT_TRUE(uie.update(kH, x0, x1, u, false));
  const double good = uie.estimate()(0);
  EXPECT_NEAR(good, 0.7, 1e-9);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Bad {
    double dt;
    Vector xp, x, u;
    bool jumped;
    UnknownInputStatus status;
    const char* says;
  };
  const Vector x_nan = (Vector(3) << 1, nan, 0).finished();
  for (const Bad& b : {Bad{0.0, x0, x1, u, false, UnknownInputStatus::kHeldBadInput, "dt"},
                       Bad{-kH, x0, x1, u, false, UnknownInputStatus::kHeldBadInput, "dt"},
                       Bad{nan, x0, x1, u, false, UnknownInputStatus::kHeldBadInput, "dt"},
                       Bad{inf, x0, x1, u, false, UnknownInputStatus::kHeldBadInput, "dt"},
                       Bad{kH, Vector::Zero(2), x1, u, false, UnknownInputStatus::kHeldBadInput, "x_hat_prev has 2"},
                       Bad{kH, x0, Vector(), u, false, UnknownInputStatus::kHeldBadInput, "x_hat has 0"},
                       Bad{kH, x0, x1, Vector(), false, UnknownInputStatus::kHeldBadInput, "u has 0"},
                       Bad{kH, x0, x_nan, u, false, UnknownInputStatus::kHeldBadInput, "NaN"},
                       Bad{kH, x0, x1, scalar(inf), false, UnknownInputStatus::kHeldBadInput, "NaN"},
                       Bad{kH, x0, (Vector(3) << 1e308, -1e308, 1e308).finished(), u, false,
                           UnknownInputStatus::kHeldBadInput, "non-finite"},
                       Bad{kH, x0, x1, u, true, UnknownInputStatus::kHeldJump, "jumped"}}) {
    EXPECT_FALSE(uie.update(b.dt, b.xp, b.x, b.u, b.jumped)) << b.says;
    EXPECT_EQ(uie.status(), b.status) << b.says;
    EXPECT_NE(uie.reason().find(b.says), std::string::npos) << uie.reason();
    EXPECT_EQ(uie.estimate()(0), good) << b.says;  // held
    EXPECT_TRUE(uie.valid()) << b.says;
  }
  EXPECT_STREQ(toString(UnknownInputStatus::kHeldJump), "held_jump");
  EXPECT_FALSE(uie.update(1e300, x0, x1, u, false));  // a stable A: e^{A dt} underflows, Γ_v = 0
  EXPECT_EQ(uie.estimate()(0), good);
  ASSERT_TRUE(uie.update(kH, x0, x1, u, false));

  ObserverConfig unstable;  // x' = x + v: e^{1000} overflows
  unstable.plant = {Matrix::Ones(1, 1), Matrix::Zero(1, 0), Matrix::Ones(1, 1), Matrix::Ones(1, 1)};
  UnknownInputEstimator grows(unstable);
  EXPECT_FALSE(grows.update(1000.0, Vector::Zero(1), Vector::Ones(1), Vector(), false));
  EXPECT_EQ(grows.status(), UnknownInputStatus::kHeldBadInput);
  EXPECT_NE(grows.reason().find("overflows"), std::string::npos) << grows.reason();
  EXPECT_TRUE(grows.update(0.1, Vector::Zero(1), Vector::Ones(1), Vector(), false)) << grows.reason();
  EXPECT_NEAR(grows.estimate()(0), 1.0 / std::expm1(0.1), 1e-12);  // Γ_v = e^{0.1} - 1

  // observe(): a restart forgets x̂_{k-1}, a rejected sample changes nothing
  EstimatorStep init, flowed, rejected;
  init.status = SampleStatus::kInitialized;
  flowed.status = SampleStatus::kFlowed;
  flowed.dt = kH;
  EXPECT_FALSE(uie.observe(init, x0, Vector()));
  EXPECT_FALSE(uie.valid());
  EXPECT_FALSE(uie.observe(rejected, x_nan, u));
  EXPECT_TRUE(uie.observe(flowed, x1, u));
  EXPECT_NEAR(uie.estimate()(0), 0.7, 1e-9);
  uie.restart();
  EXPECT_FALSE(uie.observe(flowed, x1, u));  // no previous x̂
  EXPECT_EQ(uie.status(), UnknownInputStatus::kNone);
}

// --- (d) what the residual can see ------------------------------------------------------------

// The steady state of (C-Obs) itself (not the error derivation): with u = 0 and a constant
// fault f = 1, 0 = A x + B e_j (actuator) or x = 0 (sensor), y = C x (+ e_j),
// 0 = N Z + L y, x̂ = Z - E y, r = y - C x̂.
Vector steadyResidual(const ObserverConfig& c, FaultKind kind, int j) {
  const LinearSystem& s = c.plant;
  Vector x = Vector::Zero(s.n()), y;
  if (kind == FaultKind::kActuator) x = -s.A.fullPivLu().solve(s.B.col(j));
  y = s.C * x;
  if (kind == FaultKind::kSensor) y(j) += 1.0;
  const Vector Z = -c.cuio.N.fullPivLu().solve(c.cuio.L * y);
  return y - s.C * (Z - c.cuio.E * y);
}

TEST(FaultSensitivity, PaperPlantActuatorBiasIsTransientY1Persistent) {
  const ObserverConfig config = paperObserver();
  const std::vector<FaultDirection> dirs = faultSensitivity(config);
  ASSERT_EQ(dirs.size(), 3u);
  const char* names[] = {"u_1", "y_1", "y_2"};
  for (size_t i = 0; i < dirs.size(); ++i) {
    const FaultDirection& d = dirs[i];
    EXPECT_EQ(d.name, names[i]);
    const Vector direct = steadyResidual(config, d.kind, d.index);
    EXPECT_LT((d.dc_gain - direct).norm(), 1e-12) << d.name;
    std::printf("[ fault ] %s: DC gain (%.6g, %.6g), norm %.4g (relative %.3g), Markov %.3g: %s\n",
                d.name.c_str(), d.dc_gain(0), d.dc_gain(1), d.dc_gain_norm, d.dc_relative,
                d.markov_relative, toString(d.visibility));
  }
  EXPECT_EQ(dirs[0].visibility, FaultVisibility::kTransientOnly);  // C N⁻¹ M B = 0
  EXPECT_LT(dirs[0].dc_gain_norm, 1e-14);
  EXPECT_EQ(dirs[1].visibility, FaultVisibility::kPersistent);
  EXPECT_NEAR(dirs[1].dc_gain_norm, 0.6742, 1e-3);
  EXPECT_EQ(dirs[2].visibility, FaultVisibility::kTransientOnly);  // measured: y_2's bias too
}

// The sampled path: SampledEstimator's C-UIO on the plant with a unit fault from t = 0 (plant
// and observer at rest, e(0) = 0): r(t) rises and settles at the DC gain.
struct FaultRun {
  double peak = 0.0;
  Vector r_end, r_end_reset;
  double v_hat_end = 0.0;  // v̂ from the C-UIO's x̂ (no jumps) at the end
};
FaultRun sampledFault(const ObserverConfig& config, FaultKind kind, int j, double t_end) {
  EstimatorOptions o = paperOptions();
  o.box_lower = o.box_upper = Vector::Zero(3);  // x(0) = 0 known
  SampledEstimator est(config, o);
  SampledPlant plant(config.plant, kH, Vector::Zero(3));
  UnknownInputEstimator uie(config);
  FaultRun run;
  for (long k = 0; k <= std::lround(t_end * kRate); ++k) {
    Vector y = plant.output();
    if (kind == FaultKind::kSensor) y(j) += 1.0;
    const Sample s{k * kH, k ? scalar(0.0) : Vector(), y};
    uie.observe(est.process(s), est.baselineEstimate(), s.u);
    run.r_end = y - config.plant.C * est.baselineEstimate();
    run.r_end_reset = y - config.plant.C * est.estimate();
    run.peak = std::max(run.peak, run.r_end.norm());
    run.v_hat_end = uie.estimate()(0);
    plant.step(scalar(kind == FaultKind::kActuator ? 1.0 : 0.0), scalar(0.0));
  }
  return run;
}

TEST(FaultSensitivity, SampledRunSettlesAtTheDcGain) {
  const ObserverConfig config = paperObserver();
  for (const FaultDirection& d : faultSensitivity(config)) {
    const FaultRun r = sampledFault(config, d.kind, d.index, 40.0);
    std::printf("[ fault ] %s unit bias, 100 Hz: C-UIO peak ||r|| = %.4g, ||r(40 s)|| = %.3g (DC gain norm "
                "%.3g, off by %.2g); R-UIO ||r(40 s)|| = %.3g; v_hat(40 s) = %.6g (v = 0)\n",
                d.name.c_str(), r.peak, r.r_end.norm(), d.dc_gain_norm, (r.r_end - d.dc_gain).norm(),
                r.r_end_reset.norm(), r.v_hat_end);
    EXPECT_LT((r.r_end - d.dc_gain).norm(), 1e-6) << d.name;
    EXPECT_GT(r.peak, 0.1) << d.name;  // every direction is seen, at least while N's transient lasts
    // Zero DC gain: the fault's steady effect is that of v - 1 with x offset (doc/fdi.md:
    // u_1 ~ x - (0, 1, 0), y_2 ~ x + (0, -1, 1)), so v̂ takes it
    if (d.visibility == FaultVisibility::kTransientOnly) {
      EXPECT_NEAR(r.v_hat_end, -1.0, 1e-6) << d.name;
    }
  }
}

TEST(FaultSensitivity, NotDetectableWhenTheFaultEntersLikeV) {
  ObserverConfig config = paperObserver();
  config.plant.B = config.plant.D;  // u enters where v does: M B = 0, decoupled like v
  config.cuio.G = config.cuio.M * config.plant.B;
  const std::vector<FaultDirection> dirs = faultSensitivity(config);
  EXPECT_EQ(dirs[0].visibility, FaultVisibility::kNotDetectable);
  EXPECT_EQ(dirs[0].markov_relative, 0.0);
  EXPECT_STREQ(toString(dirs[0].visibility), "not detectable");
  EXPECT_EQ(dirs[1].visibility, FaultVisibility::kPersistent);  // the sensors are unchanged
  ObserverConfig bad = paperObserver();
  bad.cuio.N(0, 0) = std::nan("");
  expectErrorNaming("N", [&] { faultSensitivity(bad); });
}

TEST(FaultSensitivity, CheckPrintsTheTable) {
  test::TempDir dir;
  const std::string obs = test::sourcePath("config/paper_example_observer.yaml");
  const test::ToolRun r = test::runDesignTool("check '" + obs + "'", dir.path());
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* line : {"u_1", "transient only", "y_1", "persistent", "y_2"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  const test::ToolRun j = test::runDesignTool("check '" + obs + "' --json", dir.path());
  ASSERT_EQ(j.code, 0) << j.err;
  const auto json = nlohmann::json::parse(j.out);
  ASSERT_EQ(json["fault_directions"].size(), 3u);
  EXPECT_EQ(json["fault_directions"][1]["name"], "y_1");
  EXPECT_EQ(json["fault_directions"][1]["visibility"], "persistent");
  EXPECT_NEAR(json["fault_directions"][1]["dc_gain_norm"].get<double>(), 0.6742, 1e-3);
}

}  // namespace
}  // namespace reset_uio
