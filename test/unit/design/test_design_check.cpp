// checkObserverDesign (design_check.h), the checks of `ruio_design check` and of the node's
// start-up: the paper's file passes every one; each broken file the node once ran (L = 0,
// N != MA - KC, F definite, tau_j < 0) fails the check that names its fault, with the
// residual or margin recomputed here from the matrices.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <string>
#include <vector>

#include "paper_fixture.h"
#include "reset_uio/core/design/design_check.h"

namespace reset_uio {
namespace {

const DesignCheck& find(const std::vector<DesignCheck>& checks, const std::string& name) {
  for (const DesignCheck& c : checks)
    if (c.name == name) return c;
  static const DesignCheck missing{"missing", false, 0.0, ""};
  ADD_FAILURE() << "no check named " << name;
  return missing;
}

std::vector<std::string> failing(const std::vector<DesignCheck>& checks) {
  std::vector<std::string> names;
  for (const DesignCheck& c : checks)
    if (!c.ok) names.push_back(c.name);
  return names;
}

TEST(DesignCheck, PaperObserverPassesEveryCheck) {
  const std::vector<DesignCheck> checks = checkObserverDesign(test::paperObserver());
  const std::vector<std::string> expected{
      "N_hurwitz", "N_equals_MA_minus_KC", "MD_zero", "error_identity", "grid_point",
      "P_positive_definite", "P_conditioning", "LMI-stab1", "LMI-stab2", "F_indefinite",
      "LMI-stab3", "jump_consistency"};
  ASSERT_EQ(checks.size(), expected.size());
  for (size_t i = 0; i < checks.size(); ++i) {
    EXPECT_EQ(checks[i].name, expected[i]);
    EXPECT_TRUE(checks[i].ok) << checks[i].name << " = " << checks[i].value;
  }
  EXPECT_EQ(failedChecks(checks), "");
  // N = MA - KC holds to the file's 16 digits; N's spectral abscissa by Eigen here
  const ObserverConfig c = test::paperObserver();
  const double abscissa = c.cuio.N.eigenvalues().real().maxCoeff();
  EXPECT_NEAR(find(checks, "N_hurwitz").value, abscissa, 1e-12);
  EXPECT_LT(find(checks, "N_equals_MA_minus_KC").value, 1e-12);
}

TEST(DesignCheck, ZeroLFailsTheErrorIdentity) {
  ObserverConfig c = test::paperObserver();
  c.cuio.L.setZero();
  const std::vector<DesignCheck> checks = checkObserverDesign(c);
  // with L = 0: |LC - MA + NM| / (|L||C| + |M||A| + |N||M|) = |NM - MA| / (|M||A| + |N||M|)
  const Matrix& M = c.cuio.M;
  const double expected = (c.cuio.N * M - M * c.plant.A).norm() /
                          (M.norm() * c.plant.A.norm() + c.cuio.N.norm() * M.norm());
  EXPECT_GT(expected, 0.1);
  EXPECT_FALSE(find(checks, "error_identity").ok);
  EXPECT_NEAR(find(checks, "error_identity").value, expected, 1e-12 * expected);
  EXPECT_EQ(failing(checks), std::vector<std::string>{"error_identity"});
  const std::string text = failedChecks(checks);
  EXPECT_EQ(text.rfind("error_identity = 0.437 (", 0), 0u) << text;
  EXPECT_EQ(text.find("; "), std::string::npos) << "one failure, no separator: " << text;
}

TEST(DesignCheck, NOtherThanMAMinusKCFails) {
  ObserverConfig c = test::paperObserver();
  const double delta = 0.25;
  c.cuio.N(0, 1) += delta;  // still Hurwitz, no longer MA - KC
  const std::vector<DesignCheck> checks = checkObserverDesign(c);
  const DesignCheck& n = find(checks, "N_equals_MA_minus_KC");
  EXPECT_FALSE(n.ok);
  const Matrix expected_N = c.cuio.M * c.plant.A - c.cuio.K * c.plant.C;
  EXPECT_NEAR(n.value, (c.cuio.N - expected_N).norm() / std::max(1.0, c.cuio.N.norm()), 1e-9);
  EXPECT_NEAR(n.value, delta / c.cuio.N.norm(), 1e-9);  // |N| > 1: the perturbation over |N|
  EXPECT_FALSE(find(checks, "error_identity").ok);      // NM then differs by delta * row 1 of M
  EXPECT_TRUE(find(checks, "N_hurwitz").ok);
}

TEST(DesignCheck, DefiniteFFailsTheSector) {
  ObserverConfig c = test::paperObserver();
  c.reset.F = 2.0 * Matrix::Identity(3, 3);  // eᵀFe = 0 only at e = 0: no sector
  const std::vector<DesignCheck> checks = checkObserverDesign(c);
  EXPECT_FALSE(find(checks, "F_indefinite").ok);
  EXPECT_NEAR(find(checks, "F_indefinite").value, 2.0, 1e-12);  // min eig(2 I)
  EXPECT_NE(failedChecks(checks).find("F_indefinite = 2 ("), std::string::npos);
}

TEST(DesignCheck, NegativeTauJFailsTheGridPoint) {
  ObserverConfig c = test::paperObserver();
  c.reset.tau_j = -1.0;
  std::vector<DesignCheck> checks = checkObserverDesign(c);
  EXPECT_FALSE(find(checks, "grid_point").ok);
  c = test::paperObserver();
  c.reset.lambda_j = 1.5;  // 0 < lambda_j <= 1
  checks = checkObserverDesign(c);
  EXPECT_FALSE(find(checks, "grid_point").ok);
  c.reset.lambda_j = 1.0;  // the closed end is allowed
  EXPECT_TRUE(find(checkObserverDesign(c), "grid_point").ok);
}

TEST(DesignCheck, SeveralFailuresAreJoined) {
  ObserverConfig c = test::paperObserver();
  c.cuio.L.setZero();
  c.reset.tau_j = -1.0;
  const std::string text = failedChecks(checkObserverDesign(c));
  const size_t grid = text.find("grid_point = "), identity = text.find("error_identity = ");
  ASSERT_NE(grid, std::string::npos) << text;
  ASSERT_NE(identity, std::string::npos) << text;
  EXPECT_LT(identity, grid) << "in check order: " << text;
  EXPECT_NE(text.find("; "), std::string::npos) << text;
}

}  // namespace
}  // namespace reset_uio
