// The 2-D illustrative example of Section R-UIO: N = [[-0.1, 1], [-1, -0.1]],
// H = [[0, 0.4], [-2, 0]], jump set {e1 e2 ≥ 0} (F = [[0, 1], [1, 0]] with the example's
// sign), P = diag(1.3296, 0.2924), e(0) = (-15, 10), one vertex = the true error.
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "paper_fixture.h"
#include "reset_uio/core/observer/vertex_supervisor.h"

using namespace reset_uio;
using test::rows;

namespace {
const Matrix kN = rows({{-0.1, 1}, {-1, -0.1}});
const Matrix kH = rows({{0, 0.4}, {-2, 0}});
const Matrix kP = rows({{1.3296, 0}, {0, 0.2924}});
double V(const Vector& e) { return e.dot(kP * e); }
}  // namespace

TEST(IllustrativeExample, ResettingAtEveryCrossingInsideJGrowsV) {
  // The wrong rule: jump whenever e2 crosses 0 inside J (e1 e2 ≥ 0 just before).
  Vector e(2);
  e << -15, 10;
  const double h = 1e-3;
  const Matrix Phi = (kN * h).exp();
  std::vector<double> V_after;
  for (int k = 0; k < 20000 && V_after.size() < 4; ++k) {
    const Vector next = Phi * e;
    if (e(1) * next(1) < 0 && e(0) * e(1) >= 0) {
      V_after.push_back(V(kH * next));
      e = kH * next;
    } else {
      e = next;
    }
  }
  ASSERT_EQ(V_after.size(), 4u);
  for (size_t k = 1; k < V_after.size(); ++k) EXPECT_GT(V_after[k] / V_after[k - 1], 2.5);
}

TEST(IllustrativeExample, TheoremTwoRuleKeepsVBoundedAndDecaying) {
  SupervisorOptions opt;
  opt.law = ResetLaw::kMax;
  VertexSupervisor sup(kN, kP, -rows({{0, 1}, {1, 0}}), kH, opt);  // J = {eᵀ(-F)e < 0}
  sup.initialize(rows({{-15}, {10}}));
  const double V0 = V(sup.vertices().col(0));
  double t = 0.0, V_max = V0;
  int resets = 0;
  sup.decide();
  while (t < 40.0) {
    t += sup.flowToEvent(0.01);
    V_max = std::max(V_max, V(sup.vertices().col(0)));
    if (sup.decide().reset) {
      const double before = V(sup.vertices().col(0));
      sup.jump();
      EXPECT_LT(V(sup.vertices().col(0)), before);
      ++resets;
      sup.decide();
    }
  }
  EXPECT_GE(resets, 3);
  EXPECT_LE(V_max, V0 * (1 + 1e-9));
  EXPECT_LT(V(sup.vertices().col(0)), 1e-3 * V0);
}
