// Event location (event_location.h) and VertexSupervisor::flowToEvent against closed forms:
// the switch instant of analytic margins, and the entry τ_k and reset instant of a
// diagonal system whose V(t) and s(t) are sums of exponentials.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/numerics/event_location.h"
#include "reset_uio/core/observer/vertex_supervisor.h"

namespace reset_uio {
namespace {

constexpr double kTol = 1e-10;

TEST(SignedMargin, SignAgreesWithTheConditionAlways) {
  EXPECT_LT(signedMargin(true, -2.0), 0.0);
  EXPECT_EQ(signedMargin(true, -2.0), -2.0);
  EXPECT_LT(signedMargin(true, 0.0), 0.0);       // holds at g = 0 (a ≤ test)
  EXPECT_LT(signedMargin(true, 3.0), 0.0);       // inconsistent g: the condition wins
  EXPECT_LT(signedMargin(true, std::nan("")), 0.0);
  EXPECT_GT(signedMargin(false, 0.0), 0.0);      // fails at g = 0 (a < test)
  EXPECT_GT(signedMargin(false, std::nan("")), 0.0);
  EXPECT_GT(signedMargin(false, -1.0), 0.0);
  EXPECT_EQ(signedMargin(false, INFINITY), INFINITY);
}

TEST(LocateSwitch, SmoothMarginToTheToleranceInFewEvaluations) {
  int evals = 0;
  const auto m = [&](double s) { ++evals; return std::cos(s) - 0.5; };  // root π/3
  const double s = locateSwitch(m, 0.0, 2.0, m(0.0), m(2.0), kTol);
  EXPECT_NEAR(s, M_PI / 3.0, kTol);
  EXPECT_LT(m(s), 0.0);  // the returned end is on the side where the condition holds
  EXPECT_LE(evals, 20);  // bisection would take log2(2 / 1e-10) ≈ 35
}

TEST(LocateSwitch, SignOnlyMarginStillConverges) {
  // A margin that is ±1 (no slope to interpolate): the bracket must still close to tol.
  const double root = 0.3;
  const auto m = [&](double s) { return s > root ? -1.0 : 1.0; };
  const double s = locateSwitch(m, 0.0, 1.0, 1.0, -1.0, kTol);
  EXPECT_GT(s, root);
  EXPECT_LE(s - root, kTol);
}

TEST(LocateSwitch, KinkedMarginAsTheResetConditionIs) {
  // max(law margin, Lyapunov drop) as resetMargin builds it: the law's 3 (0.75 - s) is
  // active up to the kink at s = 0.7, the drop 0.64 - s² after it; the root is s = 0.8.
  int evals = 0;
  const auto m = [&](double s) { ++evals; return std::max(3.0 * (0.75 - s), 0.64 - s * s); };
  const double s = locateSwitch(m, 0.0, 1.0, m(0.0), m(1.0), kTol);
  EXPECT_NEAR(s, 0.8, kTol);
  EXPECT_LT(m(s), 0.0);
  EXPECT_LE(evals, 20);
}

TEST(LocateSwitch, EndsAlreadyDecided) {
  const auto m = [](double s) { return s - 0.5; };
  EXPECT_EQ(locateSwitch(m, 0.0, 1.0, -1.0, -1.0, kTol), 0.0);  // holds at a already
  EXPECT_EQ(locateSwitch(m, 0.0, 1.0, 1.0, 1.0, kTol), 1.0);    // never holds in the step
}

// One vertex e(0) = (1, 1), N = diag(-1, -2): e(t) = (e^{-t}, e^{-2t}).
// P = I: V(t) = e^{-2t} + e^{-4t}.  F = diag(-1, 3): s(t) = -e^{-2t} + 3 e^{-4t} < 0 from
// τ = ln(3)/2 (law 1 entry, TAU_K). With ε = 1/2 the reset (lyap-trm2) is at V(t) = V(τ)/2,
// V(τ) = 1/3 + 1/9: with x = e^{-2t}, x² + x - 2/9 = 0.
struct DiagonalCase {
  Matrix N = Eigen::Vector2d(-1.0, -2.0).asDiagonal(), P = Matrix::Identity(2, 2),
         F = Eigen::Vector2d(-1.0, 3.0).asDiagonal(), H = 0.5 * Matrix::Identity(2, 2);
  Matrix e0 = Matrix::Ones(2, 1);
  double tau = 0.5 * std::log(3.0);
  double reset = -0.5 * std::log(0.5 * (-1.0 + std::sqrt(1.0 + 8.0 / 9.0)));
  VertexSupervisor supervisor() const {
    SupervisorOptions o;
    o.epsilon = 0.5;
    VertexSupervisor sup(N, P, F, H, o);
    sup.initialize(e0);
    return sup;
  }
};

TEST(FlowToEvent, EntryAndResetInOneStepMatchTheClosedForm) {
  const DiagonalCase c;
  VertexSupervisor sup = c.supervisor();
  const double flowed = sup.flowToEvent(2.0);
  EXPECT_NEAR(flowed, c.reset, 1e-9);
  EXPECT_TRUE(sup.tauArmed());
  EXPECT_NEAR(sup.tau(), c.tau, 1e-9);
  EXPECT_NEAR(sup.lyapunovAtTau()(0), 1.0 / 3.0 + 1.0 / 9.0, 1e-9);
  EXPECT_TRUE(sup.decide().reset);
  EXPECT_NEAR(sup.lyapunov()(0), 0.5 * (1.0 / 3.0 + 1.0 / 9.0), 1e-9);
}

TEST(FlowToEvent, SameInstantsWhateverTheStep) {
  const DiagonalCase c;
  for (double h : {0.3, 0.07, 0.55}) {
    VertexSupervisor sup = c.supervisor();
    double t = 0.0;
    bool reset = false;
    for (int k = 0; k < 100 && !reset; ++k) {
      t += sup.flowToEvent(h);
      reset = sup.decide().reset;
    }
    ASSERT_TRUE(reset) << "h = " << h;
    EXPECT_NEAR(t, c.reset, 1e-9) << "h = " << h;
    EXPECT_NEAR(sup.tau(), c.tau, 1e-9) << "h = " << h;
  }
}

TEST(FlowToEvent, NoEventFlowsTheWholeStep) {
  const DiagonalCase c;
  VertexSupervisor sup = c.supervisor();
  EXPECT_EQ(sup.flowToEvent(0.5), 0.5);  // before the entry at 0.549
  EXPECT_FALSE(sup.tauArmed());
  EXPECT_NEAR(sup.vertices()(1, 0), std::exp(-1.0), 1e-12);
}

}  // namespace
}  // namespace reset_uio
