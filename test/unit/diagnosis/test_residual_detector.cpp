// ResidualDetector and the simulator's fault injection, on the paper's
// example (Section Simulation) sampled at 100 Hz as plant_sim_node runs it: x(0) = (-5, -5, 10),
// x2 ∈ [-5, 5], u = sin t, v = 0.5 sin 2t + 0.2 (never seen by the observer).
// r = y - C x̂ of the R-UIO; the scenarios run DiagnosisOutputs (diagnosis_outputs.h), as the
// node and replay do: b = max_i ‖C e_vi‖ over the supervisor's vertices plus the computed
// sampling term (interval_inflation.h), checked against the independent margin of
// samplingMargin() below and against the noise-free ‖r‖ it must bound.
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "paper_fixture.h"
#include "reset_uio/core/diagnosis/diagnosis_outputs.h"
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/simulation/fault_injection.h"
#include "reset_uio/core/runtime/noise_estimate.h"
#include "reset_uio/core/diagnosis/residual_detector.h"
#include "reset_uio/core/io/diagnosis_options_io.h"
#include "reset_uio/core/io/fault_io.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::kindOf;

constexpr double kRate = 100.0, kH = 1.0 / kRate;
const Vector kX0 = (Vector(3) << -5, -5, 10).finished();

const ObserverConfig& paper() {
  static const ObserverConfig config = test::paperObserver();
  return config;
}

double uAt(double t) { return std::sin(t); }
double vAt(double t) { return 0.5 * std::sin(2.0 * t) + 0.2; }

// The sampling term of r when the flow takes y linear between samples: with u held exactly
// (the plant's ZOH), the error δZ of the observer state obeys δZ' = N δZ + L δy, |δy_j| ≤
// h²/8 max|ÿ_j| on each interval, and r_k carries -C δZ_k (y_k itself is exact), so
//   ‖δr‖ ≤ γ h²/8 · max ‖ÿ‖,  γ = ∫₀^∞ ‖C e^{N t} L‖₂ dt.
// ÿ = C A (A x + B u + D v) within an interval (u, v held); its max over the samples of the
// fault-free run, doubled for its variation inside an interval and for the jumps (which map
// δZ by the reset but do not enlarge it on this example; measured below). The lead replaces
// it with the computed sampling term.
double samplingMargin() {
  const Matrix& N = paper().cuio.N;
  const Matrix& C = paper().plant.C;
  const Matrix Phi = discretize(N, Matrix::Zero(3, 0), kH).Phi;
  double gamma = 0.0;
  Matrix E = Matrix::Identity(3, 3);
  for (int k = 0; k < 3000; ++k, E = Phi * E)  // 30 s: e^{α(N) t} < 1e-12 by then
    gamma += kH * (C * E * paper().cuio.L).jacobiSvd().singularValues()(0);
  const LinearSystem& s = paper().plant;
  SampledPlant plant(s, kH, kX0);
  double ydd = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * kH;
    const Vector u = Vector::Constant(1, uAt(t)), v = Vector::Constant(1, vAt(t));
    ydd = std::max(ydd, (s.C * s.A * (s.A * plant.state() + s.B * u + s.D * v)).norm());
    plant.step(u, v);
  }
  return 2.0 * gamma * kH * kH / 8.0 * ydd;
}

struct Scenario {
  FaultInjector faults;
  double plant_sigma = 0.0;        // noise on y
  std::optional<double> declared;  // σ given to the estimator and the detector (empty: auto)
  ResidualDetectorOptions detector;
  double t_end = 30.0;
  double t_fault = 20.0;           // the instant the checks split at
  double quiet_from = 8.0;         // no alarm expected in [quiet_from, t_fault)
};

struct Outcome {
  double max_ratio_quiet = 0.0;   // max ‖r‖ / threshold over [quiet_from, t_fault)
  bool alarm_quiet = false;       // the alarm on at some sample in [quiet_from, t_fault)
  double first_rise = NAN;        // the first rise at t ≥ t_fault
  bool held = true;               // on at every sample from the first rise to t_end
  double first_fall = NAN;        // the first fall after the first rise
  bool active_at_end = false;
  long alarms_before_quiet = 0;   // rises in the transient (t < quiet_from)
  double max_ratio_after = 0.0;   // max ratio at t ≥ t_fault
  double max_floor = 0.0;         // max ‖r‖ over [quiet_from, t_fault) (noise-free: the sampling term)
  double min_bound_excess = INFINITY;  // min (b - ‖r‖) over [quiet_from, t_fault): ≥ 0 noise-free
  double max_sampling = 0.0;      // max (b - hull part) over [quiet_from, t_fault): the sampling term
  long alarms = 0;
};

Outcome run(Scenario sc) {
  EstimatorOptions opts = test::paperOptions();
  if (sc.declared) opts.noise_sigma = *sc.declared;
  opts.noise_sigma_auto = !sc.declared;
  SampledEstimator est(paper(), opts);
  DiagnosisOutputs fdi(paper(), DiagnosisOptions{0.0, sc.detector});
  SampledPlant plant(paper().plant, kH, kX0, sc.plant_sigma, 7);
  const Matrix& C = paper().plant.C;
  Outcome out;
  Vector u_prev;
  for (long k = 0; k * kH <= sc.t_end + 1e-9; ++k) {
    const double t = k * kH;
    const Vector u = Vector::Constant(1, uAt(t)), v = Vector::Constant(1, vAt(t));
    const Vector y = sc.faults.sensorOutput(t, plant.output());  // as plant_sim_node publishes it
    const Sample sample{t, u_prev, y};
    const EstimatorStep step = est.process(sample);
    EXPECT_NE(step.status, SampleStatus::kRejected) << step.detail;
    fdi.follow(est, sample, step);
    EXPECT_EQ(fdi.sigma().has_value(), sc.declared.has_value() || est.noiseSigmaEstimateValid());
    EXPECT_LT((fdi.residual() - (y - C * est.estimate())).norm(), 1e-15);
    const ResidualStatus& s = fdi.detector().status();
    if (t >= sc.quiet_from && t < sc.t_fault) {
      out.min_bound_excess = std::min(out.min_bound_excess, fdi.residualBound() - s.residual_norm);
      out.max_sampling = std::max(out.max_sampling,
                                  fdi.residualBound() - hullResidualBound(C, est.supervisor().vertices()));
      out.max_ratio_quiet = std::max(out.max_ratio_quiet, s.ratio);
      out.max_floor = std::max(out.max_floor, s.residual_norm);
      out.alarm_quiet |= s.active;
      if (k == static_cast<long>(sc.quiet_from * kRate)) out.alarms_before_quiet = s.alarms;
    } else if (t >= sc.t_fault) {
      out.max_ratio_after = std::max(out.max_ratio_after, s.ratio);
      if (s.active && std::isnan(out.first_rise)) out.first_rise = s.since;
      if (!std::isnan(out.first_rise) && !s.active && out.held) {
        out.held = false;
        out.first_fall = t;
      }
      out.active_at_end = s.active;
    }
    plant.step(sc.faults.actuatorInput(t, u), v);  // the plant gets u + f, the observer u
    u_prev = u;
  }
  out.alarms = fdi.detector().status().alarms;
  return out;
}

void print(const char* name, const Outcome& o, const Scenario& sc) {
  std::printf("[%s] transient: %ld alarm(s); max ratio in [%g, %g) s: %.3g "
              "(max |r| %.3g); after: first rise %.3f s (delay %.3f s), max ratio %.3g, "
              "held %s (first fall %.2f s, on at the end %s); alarms %ld\n",
              name, o.alarms_before_quiet, sc.quiet_from, std::min(sc.t_fault, sc.t_end),
              o.max_ratio_quiet, o.max_floor, o.first_rise, o.first_rise - sc.t_fault, o.max_ratio_after, o.held ? "yes" : "no",
              o.first_fall, o.active_at_end ? "yes" : "no", o.alarms);
}

FaultInjector sensorBias(double value, double start) {
  FaultSpec f;
  f.entry = 0;
  f.value = value;
  f.start = start;
  return FaultInjector(std::nullopt, f);
}

// --- the paper scenarios ------------------------------------------------------------------

// The requirement for the y_1 bias at 20 s: no alarm in [8, 20) s, one within 1 s
// after 20 s, held to the end.
void expectQuietThenDetectedAndHeld(const Outcome& o) {
  EXPECT_FALSE(o.alarm_quiet);
  EXPECT_LT(o.max_ratio_quiet, 1.0);
  ASSERT_FALSE(std::isnan(o.first_rise));
  EXPECT_GE(o.first_rise, 20.0);
  EXPECT_LT(o.first_rise, 21.0);
  EXPECT_TRUE(o.held);
}

// A 0.5 bias on y_1 from 20 s on; noise of std plant_sigma, σ declared (empty: estimated).
Scenario sensorBiasScenario(double plant_sigma, std::optional<double> declared) {
  Scenario sc;
  sc.faults = sensorBias(0.5, 20.0);
  sc.plant_sigma = plant_sigma;
  sc.declared = declared;
  return sc;
}

void expectSensorBiasDetected(const Scenario& sc, const char* name) {
  const Outcome o = run(sc);
  print(name, o, sc);
  expectQuietThenDetectedAndHeld(o);
}

TEST(ResidualDetector, SensorBiasOnY1NoiseFree) {
  // σ = 0 declared, threshold auto: τ_noise = 0, ‖r‖ > b
  const Scenario sc = sensorBiasScenario(0.0, 0.0);
  expectSensorBiasDetected(sc, "sensor bias, noise-free");
  // Noise-free and fault-free, b bounds ‖r‖ (certified), and its sampling term is of the
  // size of the independent margin h²/8 γ max‖ÿ‖ (a factor 10 either way).
  const Outcome o = run(sc);
  std::printf("[sampling term] computed max %.3g in [8, 20) s, independent margin %.3g, min b - |r| %.3g\n",
              o.max_sampling, samplingMargin(), o.min_bound_excess);
  EXPECT_GE(o.min_bound_excess, 0.0);
  EXPECT_GT(o.max_sampling, 0.1 * samplingMargin());
  EXPECT_LT(o.max_sampling, 10.0 * samplingMargin());
}

TEST(ResidualDetector, SensorBiasOnY1WithNoiseAutoThreshold) {
  Scenario sc = sensorBiasScenario(0.05, 0.05);
  for (const double alpha : {1e-4, 1e-8}) {  // the false-alarm rate against the delay (reported)
    sc.detector.false_alarm_rate = alpha;
    const Outcome a = run(sc);
    std::printf("[alpha %g] max ratio before the fault %.3g, delay %.3f s\n", alpha, a.max_ratio_quiet,
                a.first_rise - 20.0);
  }
  sc.detector.false_alarm_rate = kDefaultResidualFalseAlarm;
  expectSensorBiasDetected(sc, "sensor bias, sigma 0.05 declared");
}

// noise_sigma auto: σ̂ reaches the detector once valid; until then it holds the alarm off.
TEST(ResidualDetector, SensorBiasOnY1WithEstimatedSigma) {
  expectSensorBiasDetected(sensorBiasScenario(0.05, std::nullopt), "sensor bias, sigma estimated");
}

TEST(ResidualDetector, UnknownInputAloneNoAlarmAfterTheTransient) {
  for (const double sigma : {0.0, 0.05}) {
    Scenario sc;
    sc.plant_sigma = sigma;
    sc.declared = sigma;
    sc.t_end = 60.0;
    sc.t_fault = 60.0 + kH;  // no fault: [8, 60] must stay quiet
    const Outcome o = run(sc);
    print(sigma > 0.0 ? "unknown input alone, sigma 0.05" : "unknown input alone, noise-free", o, sc);
    EXPECT_FALSE(o.alarm_quiet) << "sigma " << sigma;
    EXPECT_LT(o.max_ratio_quiet, 1.0) << "sigma " << sigma;
    EXPECT_EQ(o.alarms, o.alarms_before_quiet);
  }
}

// C N⁻¹ M B = 0 on the paper plant: a constant actuator bias shows only as a transient.
TEST(ResidualDetector, ActuatorBiasShowsAsATransientOnly) {
  for (const double sigma : {0.0, 0.05}) {
    FaultSpec f;
    f.value = 1.0;
    f.start = 20.0;
    Scenario sc;
    sc.faults = FaultInjector(f, std::nullopt);
    sc.plant_sigma = sigma;
    sc.declared = sigma;
    sc.t_end = 40.0;
    const Outcome o = run(sc);
    print(sigma > 0.0 ? "actuator bias 1, sigma 0.05" : "actuator bias 1, noise-free", o, sc);
    EXPECT_FALSE(o.alarm_quiet);
    if (sigma == 0.0) {  // noise-free the transient is seen, and it ends (zero DC gain)
      EXPECT_FALSE(std::isnan(o.first_rise));
      EXPECT_FALSE(o.held);
      EXPECT_FALSE(o.active_at_end);
    }
  }
}

// --- the detector alone ------------------------------------------------------------------

// The auto test against its definition computed independently: S = σ² R₁ + b² I inverted,
// θ from the eigenvalues of σ² R₁ S⁻¹ and Boost's χ² quantile.
TEST(ResidualDetector, AutoThresholdMatchesTheEllipsoid) {
  const double sigma = 0.05, alpha = 1e-6;
  ResidualDetectorOptions o;
  o.hold_time = 0.0;
  o.false_alarm_rate = alpha;
  ResidualDetector det(paper(), o);
  const Matrix R1 = residualCovariance(paper(), kH);
  const double chi2 = boost::math::quantile(
      boost::math::complement(boost::math::chi_squared_distribution<double>(2), alpha));
  ASSERT_TRUE(det.update(0.0, Vector::Zero(2), 0.0, sigma));  // the first sample has no period
  EXPECT_FALSE(det.status().judged);
  double t = kH;
  for (const double b : {0.0, 1e-3, 0.3}) {
    for (const Vector& r : {Vector((Vector(2) << 0.01, -0.02).finished()),
                            Vector((Vector(2) << 0.3, 0.6).finished())}) {
      ASSERT_TRUE(det.update(t, r, b, sigma));
      t += kH;
      const Matrix S = sigma * sigma * R1 + b * b * Matrix::Identity(2, 2);
      const Eigen::SelfAdjointEigenSolver<Matrix> eig(S);
      const Eigen::SelfAdjointEigenSolver<Matrix> mu((sigma * sigma * R1 * S.inverse()).eval());
      const double theta = b / std::sqrt(eig.eigenvalues()(0)) +
                           std::sqrt(mu.eigenvalues().real().maxCoeff() * chi2);
      const double w = std::sqrt(r.dot(S.inverse() * r));
      EXPECT_NEAR(det.status().ratio, w / theta, 1e-6 * w / theta) << "b " << b;
      EXPECT_NEAR(det.status().threshold, r.norm() * theta / w, 1e-6 * r.norm() * theta / w);
      EXPECT_TRUE(det.status().judged);
    }
  }
  // The noise model in the header's numbers: λ(R₁) at 100 Hz.
  EXPECT_NEAR(det.covarianceEigenvalues()(0), 8.0e-4, 0.05e-4);
  EXPECT_NEAR(det.covarianceEigenvalues()(1), 4.92, 0.005);
}

TEST(ResidualDetector, HullBoundIsTheLargestVertexResidual) {
  const Matrix vertices = test::rows({{3, 0}, {7, 0}, {4, 1}});  // C e_v1 = (3, 4), C e_v2 = (0, 1)
  EXPECT_DOUBLE_EQ(hullResidualBound(paper().plant.C, vertices), 5.0);
  EXPECT_EQ(hullResidualBound(paper().plant.C, Matrix(3, 0)), 0.0);
}

TEST(ResidualDetector, GivenThresholdIsBoundPlusTau) {
  ResidualDetectorOptions o;
  o.threshold = 0.2;
  o.hold_time = 0.0;
  ResidualDetector det(paper(), o);
  ASSERT_TRUE(det.update(0.0, (Vector(2) << 0.3, 0.4).finished(), 0.1, std::nullopt));  // σ unused
  EXPECT_TRUE(det.status().judged);
  EXPECT_DOUBLE_EQ(det.status().threshold, 0.3);
  EXPECT_DOUBLE_EQ(det.status().ratio, 0.5 / 0.3);
  EXPECT_TRUE(det.status().active);
  EXPECT_EQ(det.status().since, 0.0);
}

// Rise after T_h above on every sample, fall after T_h below; a dip restarts the timer.
TEST(ResidualDetector, HoldTimeHysteresis) {
  ResidualDetectorOptions o;
  o.threshold = 1.0;
  o.hold_time = 0.05;
  ResidualDetector det(paper(), o);
  const Vector low = Vector::Constant(2, 0.1), high = Vector::Constant(2, 1.0);  // ‖·‖ 0.14 / 1.41
  const auto at = [&](int k, const Vector& r) {
    EXPECT_TRUE(det.update(k * kH, r, 0.0, 0.0));
    return det.status().active;
  };
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(at(k, low));
  for (int k = 10; k < 14; ++k) EXPECT_FALSE(at(k, high));  // 0.03 s above
  EXPECT_FALSE(at(14, low));                                 // a dip: the timer restarts
  for (int k = 15; k < 20; ++k) EXPECT_FALSE(at(k, high));   // 0.04 s
  EXPECT_TRUE(at(20, high));                                 // 0.05 s: rises
  EXPECT_NEAR(det.status().since, 0.20, 1e-12);
  EXPECT_EQ(det.status().alarms, 1);
  for (int k = 21; k < 25; ++k) EXPECT_TRUE(at(k, low));     // held 0.03 s below
  EXPECT_TRUE(at(25, high));
  for (int k = 26; k < 31; ++k) EXPECT_TRUE(at(k, low));
  EXPECT_FALSE(at(31, low));                                 // 0.05 s below: falls
  EXPECT_EQ(det.status().alarms, 1);
  det.restart();
  EXPECT_FALSE(det.status().active);
  EXPECT_EQ(det.status().alarms, 1);
  EXPECT_TRUE(det.update(0.0, high, 0.0, 0.0));  // after restart() t may start again
}

// σ unknown with auto: no rise, no fall, timers restart.
TEST(ResidualDetector, UnknownSigmaHoldsTheAlarm) {
  ResidualDetectorOptions o;
  o.hold_time = 0.0;
  ResidualDetector det(paper(), o);
  const Vector big = Vector::Constant(2, 10.0);
  EXPECT_TRUE(det.update(0.0, big, 0.0, std::nullopt));
  EXPECT_FALSE(det.status().judged);
  EXPECT_FALSE(det.status().active);
  EXPECT_TRUE(std::isnan(det.status().threshold));
  EXPECT_TRUE(det.update(kH, big, 0.0, 0.05));
  EXPECT_TRUE(det.update(2 * kH, big, 0.0, 0.05));
  EXPECT_TRUE(det.status().active);
  EXPECT_TRUE(det.update(3 * kH, Vector::Zero(2), 0.0, std::nullopt));
  EXPECT_TRUE(det.status().active);  // not cleared without evidence
}

TEST(ResidualDetector, BadSamplesAreRejectedWithoutAThrow) {
  ResidualDetector det(paper(), ResidualDetectorOptions());
  const Vector r = Vector::Zero(2);
  ASSERT_TRUE(det.update(1.0, r, 0.0, 0.0));
  EXPECT_FALSE(det.update(1.0, r, 0.0, 0.0));                        // t not after the last
  EXPECT_FALSE(det.update(NAN, r, 0.0, 0.0));
  EXPECT_FALSE(det.update(2.0, Vector::Zero(3), 0.0, 0.0));          // size
  EXPECT_FALSE(det.update(2.0, Vector::Constant(2, NAN), 0.0, 0.0));
  EXPECT_FALSE(det.update(2.0, r, -1.0, 0.0));                       // b < 0
  EXPECT_FALSE(det.update(2.0, r, INFINITY, 0.0));
  EXPECT_FALSE(det.update(2.0, r, 0.0, -0.1));                       // σ < 0
  EXPECT_FALSE(det.update(2.0, r, 0.0, NAN));
  EXPECT_TRUE(det.update(2.0, r, 0.0, 0.0));
}

TEST(ResidualDetector, BadOptionsNameTheParam) {
  const auto parse = [](const std::string& text) {
    return parseResidualDetectorOptions(YAML::Load(text), "~");
  };
  EXPECT_FALSE(parse("{}").threshold.has_value());
  EXPECT_FALSE(parse("{residual_threshold: auto}").threshold.has_value());
  EXPECT_DOUBLE_EQ(*parse("{residual_threshold: 0.3}").threshold, 0.3);
  EXPECT_DOUBLE_EQ(parse("{residual_hold_time: 0.5}").hold_time, 0.5);
  expectErrorNaming("~residual_threshold", [&] { parse("{residual_threshold: -1}"); });
  expectErrorNaming("~residual_threshold", [&] { parse("{residual_threshold: autom}"); });
  expectErrorNaming("~residual_threshold", [&] { parse("{residual_threshold: .nan}"); });
  expectErrorNaming("~residual_hold_time", [&] { parse("{residual_hold_time: -0.1}"); });
  // 0 lets the alarm toggle at the sample rate under noise near the threshold: refused, why said
  expectErrorNaming("~residual_hold_time", [&] { parse("{residual_hold_time: 0}"); });
  try {
    parse("{residual_hold_time: 0.0}");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("every sample"), std::string::npos) << e.what();
  }
  expectErrorNaming("~residual_hold_time", [&] { parse("{residual_hold_time: .inf}"); });
  expectErrorNaming("~residual_false_alarm_rate", [&] { parse("{residual_false_alarm_rate: 0}"); });
  expectErrorNaming("~residual_false_alarm_rate", [&] { parse("{residual_false_alarm_rate: 0.9}"); });
  ResidualDetectorOptions bad;
  bad.hold_time = NAN;
  expectErrorNaming("residual_hold_time", [&] { ResidualDetector(paper(), bad); });
  // auto on a design whose residual has no direct noise (I + C E = 0): refused, named
  ObserverConfig no_direct = paper();
  no_direct.cuio.E = -no_direct.plant.C.transpose() * (no_direct.plant.C * no_direct.plant.C.transpose()).inverse();
  expectErrorNaming("residual_threshold", [&] { ResidualDetector(no_direct, ResidualDetectorOptions()); });
  ResidualDetectorOptions given;
  given.threshold = 0.1;
  ResidualDetector ok(no_direct, given);  // a number needs no noise model
}

// --- fault injection -----------------------------------------------------------------------

TEST(FaultInjection, OffsetsFollowTheSpec) {
  const YAML::Node params = YAML::Load(
      "{actuator_fault: {entry: 0, type: ramp, value: 2.0, start: 1.0, end: 3.0},"
      " sensor_fault: {entry: 1, type: drift, value: -0.5, start: 2.0}}");
  FaultInjector f = parseFaultInjector(params, "~", 1, 2);
  const Vector u = Vector::Constant(1, 1.0), y = (Vector(2) << 1.0, 2.0).finished();
  EXPECT_DOUBLE_EQ(f.actuatorInput(0.5, u)(0), 1.0);
  EXPECT_DOUBLE_EQ(f.actuatorInput(2.5, u)(0), 1.0 + 2.0 * 1.5);
  EXPECT_DOUBLE_EQ(f.actuatorInput(3.0, u)(0), 1.0);  // off from t_end
  EXPECT_DOUBLE_EQ(f.sensorOutput(4.0, y)(1), 2.0 - 0.5 * 2.0);
  EXPECT_DOUBLE_EQ(f.sensorOutput(4.0, y)(0), 1.0);
  EXPECT_FALSE(f.activeAt(0.5));
  EXPECT_TRUE(f.activeAt(1.0));
  EXPECT_TRUE(f.activeAt(100.0));  // the sensor's lasts

  FaultInjector stuck = parseFaultInjector(YAML::Load("{sensor_fault: {type: stuck, start: 1, end: 2}}"),
                                                "~", 1, 2);
  EXPECT_DOUBLE_EQ(stuck.sensorOutput(0.5, y)(0), 1.0);
  EXPECT_DOUBLE_EQ(stuck.sensorOutput(1.0, (Vector(2) << 7.0, 0.0).finished())(0), 7.0);
  EXPECT_DOUBLE_EQ(stuck.sensorOutput(1.5, y)(0), 7.0);  // frozen at t_f's reading
  EXPECT_DOUBLE_EQ(stuck.sensorOutput(1.5, y)(1), 2.0);  // the other entry untouched
  EXPECT_DOUBLE_EQ(stuck.sensorOutput(2.0, y)(0), 1.0);  // released at t_end

  FaultInjector none = parseFaultInjector(YAML::Load("{rate: 100}"), "~", 1, 2);
  EXPECT_FALSE(none.actuator() || none.sensor());
  EXPECT_DOUBLE_EQ(none.sensorOutput(1.0, y)(0), 1.0);
}

TEST(FaultInjection, BadSpecsNameTheField) {
  const auto parse = [](const std::string& text) {
    return parseFaultInjector(YAML::Load(text), "~", 1, 2);
  };
  expectErrorNaming("~sensor_fault/type", [&] { parse("{sensor_fault: {type: ramp, value: 1}}"); });
  expectErrorNaming("~actuator_fault/type", [&] { parse("{actuator_fault: {type: stuck}}"); });
  expectErrorNaming("~actuator_fault/type", [&] { parse("{actuator_fault: {value: 1}}"); });
  expectErrorNaming("~sensor_fault/entry", [&] { parse("{sensor_fault: {entry: 2, type: bias, value: 1}}"); });
  expectErrorNaming("~sensor_fault/entry", [&] { parse("{sensor_fault: {entry: -1, type: bias, value: 1}}"); });
  expectErrorNaming("~actuator_fault/entry", [&] { parse("{actuator_fault: {entry: 0.5, type: bias, value: 1}}"); });
  expectErrorNaming("~actuator_fault/value", [&] { parse("{actuator_fault: {type: bias}}"); });
  expectErrorNaming("~actuator_fault/value", [&] { parse("{actuator_fault: {type: bias, value: .nan}}"); });
  expectErrorNaming("~sensor_fault/value", [&] { parse("{sensor_fault: {type: stuck, value: 1}}"); });
  expectErrorNaming("~sensor_fault/start", [&] { parse("{sensor_fault: {type: bias, value: 1, start: -1}}"); });
  expectErrorNaming("~sensor_fault/start", [&] { parse("{sensor_fault: {type: bias, value: 1, start: .inf}}"); });
  expectErrorNaming("~sensor_fault/end", [&] { parse("{sensor_fault: {type: bias, value: 1, start: 2, end: 2}}"); });
  expectErrorNaming("~sensor_fault", [&] { parse("{sensor_fault: {type: bias, valeu: 1}}"); });  // a typo
  expectErrorNaming("~sensor_fault", [&] { parse("{sensor_fault: [1, 2]}"); });
  EXPECT_EQ(kindOf([&] { parse("{sensor_fault: {type: bias, value: .nan}}"); }), ErrorKind::kNonFinite);
  // q = 0: no entry of u can carry a fault
  expectErrorNaming("~actuator_fault/entry", [] {
    parseFaultInjector(YAML::Load("{actuator_fault: {type: bias, value: 1}}"), "~", 0, 2);
  });
}

}  // namespace
}  // namespace reset_uio
