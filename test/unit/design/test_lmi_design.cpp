// Theorem 1 LMIs on the default SDP backend (CSDP when built) for the paper's example
// (Section Simulation): the 22 points of Table feas-sol, the default grid, monotonicity in λ_j
// and λ_f, the recovered A_R / H, LMI-stab3, the sector size, the parallel grid, the lmi: YAML
// section; and CSDP against DSDP on the default grid.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/lmi_design.h"

using namespace reset_uio;

namespace {

// The paper's example: A, C, E (Y = ones), K (LQR, printed), M = I + EC, N = MA - KC.
Theorem1Data paperData() {
  Matrix A(3, 3), C(2, 3), E(3, 2), K(3, 2);
  A << -1, 1, 0, -1, 0, 0, 0, -1, -1;
  C << 1, 0, 0, 0, 0, 1;
  E << -1, 1, 0, 1, 0, 1;
  K << 1.2926, 0.3638, -0.7654, -1.0076, 0.3638, 0.9830;
  const Matrix M = Matrix::Identity(3, 3) + E * C;
  return {M * A - K * C, M, E, C};
}

const double kPaperFeasible[22][3] = {
    {0.1, 0.1, 1}, {0.1, 0.1, 8}, {0.1, 0.1, 9}, {0.1, 0.1, 10}, {1.1, 0.1, 1}, {0.1, 0.2, 1},
    {0.1, 0.2, 9}, {0.1, 0.2, 10}, {1.1, 0.2, 1}, {0.1, 0.3, 1}, {1.1, 0.3, 1}, {1.1, 0.3, 2},
    {0.1, 0.4, 1}, {1.1, 0.4, 1}, {1.1, 0.4, 2}, {0.1, 0.5, 1}, {1.1, 0.5, 1}, {1.1, 0.5, 2},
    {1.1, 0.6, 1}, {1.1, 0.6, 2}, {1.1, 0.7, 1}, {1.1, 0.8, 1}};

const std::vector<LmiSolution>& defaultGridSolutions() {
  static const std::vector<LmiSolution> solutions = solveGrid(paperData(), defaultLmiGrid());
  return solutions;
}

const LmiSolution& at(double lf, double lj, double tj) {
  for (const auto& s : defaultGridSolutions())
    if (std::abs(s.point.lambda_f - lf) < 1e-9 && std::abs(s.point.lambda_j - lj) < 1e-9 &&
        std::abs(s.point.tau_j - tj) < 1e-9)
      return s;
  throw std::runtime_error("point not on the grid");
}

// How far the solver's t may be off, for the comparisons of t between points: CSDP's
// ~1e-8; DSDP (the default when only it is built) stops a little inside, ≤ 1.1e-6 below CSDP's
// t at feasible points and down to -5e-5 where the best t is 0 (infeasible, a singular P):
// CsdpAndDsdpAgreeOnTheDefaultGrid measures both.
double tAccuracy(bool feasible) {
  if (defaultSdpBackend() == SdpBackend::kCsdp) return 1e-8;
  return feasible ? 2e-6 : 1e-4;
}

}  // namespace

TEST(LmiDesign, DefaultGridIsTheDesignMdGrid) {
  const LmiGrid g = defaultLmiGrid();
  ASSERT_EQ(g.size(), 1000u);
  EXPECT_DOUBLE_EQ(g.lambda_f.front(), 0.1);
  EXPECT_DOUBLE_EQ(g.lambda_f.back(), 9.1);
  EXPECT_NEAR(g.lambda_j.back(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.tau_j.front(), 1.0);
  EXPECT_DOUBLE_EQ(g.tau_j.back(), 10.0);
}

TEST(LmiDesign, AllTwentyTwoPaperPointsAreFeasible) {
  for (const auto& p : kPaperFeasible) {
    const LmiSolution& s = at(p[0], p[1], p[2]);
    EXPECT_TRUE(s.feasible) << p[0] << "," << p[1] << "," << p[2] << " t=" << s.t;
    EXPECT_GT(s.t, 0.1) << p[0] << "," << p[1] << "," << p[2];  // comfortably, not marginally
    EXPECT_GT(s.margins.min(), 0.1);
  }
}

TEST(LmiDesign, FeasibleCountOnDefaultGrid) {
  int feasible = 0, indefinite = 0;
  for (const auto& s : defaultGridSolutions()) {
    feasible += s.feasible;
    indefinite += s.feasible && s.f_indefinite;
  }
  // Every point with λ_f ≤ 1.1 (200), and 25 with λ_f = 2.1; none beyond. The paper's
  // coarser solver reported 22 (see doc/design_tool.md, "Feasibility: 225 points, not the paper's 22").
  EXPECT_EQ(feasible, 225);
  EXPECT_EQ(indefinite, 79);
  // Beyond λ_f = 2.1 the best margin is 0 up to solver accuracy (the non-strict LMIs hold
  // only with a singular P), far below the 1e-6 threshold.
  for (const auto& s : defaultGridSolutions())
    if (s.point.lambda_f > 3.0) {
      EXPECT_LT(s.t, 1e-8) << s.point.lambda_f;
      EXPECT_FALSE(s.feasible);
    }
}

TEST(LmiDesign, FeasibilityGrowsWithLambdaJAndShrinksWithLambdaF) {
  const LmiGrid g = defaultLmiGrid();
  int strict_increases = 0;
  for (double tj : g.tau_j)
    for (size_t a = 0; a < g.lambda_f.size(); ++a)
      for (size_t b = 0; b < g.lambda_j.size(); ++b) {
        const LmiSolution& s = at(g.lambda_f[a], g.lambda_j[b], tj);
        if (b + 1 < g.lambda_j.size()) {
          const LmiSolution& up = at(g.lambda_f[a], g.lambda_j[b + 1], tj);
          EXPECT_GE(up.t, s.t - 1e-7 - tAccuracy(s.feasible));  // larger λ_j: LMI-stab2 only gets easier
          EXPECT_TRUE(!s.feasible || up.feasible);
          strict_increases += up.feasible && !s.feasible;
        }
        if (a + 1 < g.lambda_f.size()) {
          const LmiSolution& right = at(g.lambda_f[a + 1], g.lambda_j[b], tj);
          EXPECT_LE(right.t, s.t + 1e-7 + tAccuracy(right.feasible));  // larger λ_f: LMI-stab1 only gets harder
          EXPECT_TRUE(!right.feasible || s.feasible);
        }
      }
  EXPECT_GT(strict_increases, 0);  // the λ_f = 2.1 row actually changes with λ_j
  int row21_low = 0, row21_high = 0;
  for (double tj : g.tau_j) {
    row21_low += at(2.1, 0.1, tj).feasible;
    row21_high += at(2.1, 1.0, tj).feasible;
  }
  EXPECT_EQ(row21_low, 0);
  EXPECT_EQ(row21_high, 5);
}

TEST(LmiDesign, SolutionAtThePaperChoiceIsConsistent) {
  const Theorem1Data d = paperData();
  const LmiSolution s = solveTheorem1(d, {1.1, 0.8, 1.0});
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(s.P.trace(), 1.0, 1e-12);                 // normalisation
  EXPECT_NEAR(s.margins.lmi1, s.t, 1e-6);               // the re-check agrees with CSDP
  EXPECT_NEAR(s.margins.lmi2, s.t, 1e-6);
  EXPECT_GE(s.margins.p, s.t - 1e-7);
  EXPECT_NEAR(s.t, 0.1887, 1e-3);
  EXPECT_TRUE(s.f_indefinite);
  // Q = R E⁺ gives back R = QE, and H = A_R - A_R M + M = M - P⁻¹RC.
  EXPECT_LT((s.Q * d.E - s.R).norm(), 1e-10);
  EXPECT_LT((s.P * s.A_R - s.Q).norm(), 1e-10);
  EXPECT_LT((s.H - (d.M - s.P.llt().solve(s.R * d.C))).norm(), 1e-9);
  // Sector: a narrow cone (≈ 6 % of directions), smaller than the paper's F (27 %).
  EXPECT_NEAR(s.sector_share, 0.061, 0.01);
  EXPECT_EQ(s.stab3.verdict(), std::string("marginal"));
}

TEST(LmiDesign, PaperPrintedDesignSatisfiesTheorem1) {
  const Theorem1Data d = paperData();
  Matrix F(3, 3), P(3, 3), AR(3, 3);
  F << -0.4090, 0.2892, 0.4246, 0.2892, 0.7555, 0.7758, 0.4246, 0.7758, 0.9560;
  P << 1.1029, -0.1262, -0.3658, -0.1262, 1.1057, 0.1314, -0.3658, 0.1314, 0.6295;
  AR << -0.0009, 1.0, 0.0, 0.1295, 0.3264, 0.0, -0.0031, 2.0019, 0.0;
  const Matrix H = AR - AR * d.M + d.M;
  const Theorem1Margins m = theorem1Margins(d.N, P, F, H, {1.1, 0.8, 1.0});
  EXPECT_NEAR(m.lmi1, 0.3594, 1e-3);
  EXPECT_NEAR(m.lmi2, 0.2272, 1e-3);
  EXPECT_NEAR(m.p, 0.4258, 1e-3);
  EXPECT_TRUE(isIndefinite(F));
  EXPECT_NEAR(sectorShare(F, 20000, 7), 0.275, 0.01);
  EXPECT_TRUE(bestStab3(H, F).acceptable());
  // τ_j = 2 breaks LMI-stab2 for the printed matrices.
  EXPECT_LT(theorem1Margins(d.N, P, F, H, {1.1, 0.8, 2.0}).lmi2, 0.0);
}

TEST(LmiDesign, Stab3BestTauAndVerdicts) {
  Matrix H(2, 2), F(2, 2);
  H << 0, 1, 1, 0;
  F << -1, 0, 0, 4;  // HᵀFH + τF = diag(4 - τ, 4τ - 1): best τ = 1, λ_min = 3
  const Stab3Result r = bestStab3(H, F);
  EXPECT_TRUE(r.holds);
  EXPECT_NEAR(r.tau_w, 1.0, 1e-6);
  EXPECT_NEAR(r.lambda_min, 3.0, 1e-6);
  const Stab3Result never = bestStab3(Matrix::Identity(2, 2), F);  // (1 + τ)F is indefinite
  EXPECT_FALSE(never.acceptable());
  EXPECT_LT(never.lambda_min, -0.9);
}

TEST(LmiDesign, SectorShareOfKnownCones) {
  Matrix F2(2, 2);
  F2 << 1, 0, 0, -1;  // |e2| ≥ |e1|: half of the circle
  EXPECT_NEAR(sectorShare(F2, 20000, 1), 0.5, 0.01);
  const Matrix F3 = Eigen::Vector3d(1, 1, -1).asDiagonal();  // 45° double cone: 1 - 1/√2
  EXPECT_NEAR(sectorShare(F3, 20000, 1), 1.0 - 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_DOUBLE_EQ(sectorShare(Matrix::Identity(3, 3), 1000, 1), 0.0);
  EXPECT_FALSE(isIndefinite(Matrix::Identity(3, 3)));
  EXPECT_TRUE(isIndefinite(F3));
}

TEST(LmiDesign, ParallelGridEqualsSerial) {
  LmiGrid g;
  g.lambda_f = {0.1, 2.1, 4.1};
  g.lambda_j = {0.1, 0.5, 1.0};
  g.tau_j = {1, 2, 5};
  LmiOptions serial, parallel;
  parallel.jobs = 2;
  size_t last_done = 0;
  const auto a = solveGrid(paperData(), g, serial);
  const auto b = solveGrid(paperData(), g, parallel, [&](size_t done, size_t total) {
    EXPECT_EQ(total, 27u);
    last_done = done;
  });
  EXPECT_EQ(last_done, 27u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t) << i;  // bit for bit: same solver, same input
    EXPECT_EQ(a[i].feasible, b[i].feasible);
    if (a[i].P.size()) EXPECT_EQ((a[i].A_R - b[i].A_R).norm(), 0.0);
  }
}

TEST(LmiDesign, LmiSectionParsing) {
  const YAML::Node root = YAML::Load(
      "lmi:\n  margin: 1.0e-5\n  grid:\n    lambda_f: [0.1, 1.1]\n"
      "    lambda_j: {start: 0.2, step: 0.2, count: 4}\n");
  const LmiSection s = parseLmiSection(root);
  EXPECT_DOUBLE_EQ(s.options.margin, 1e-5);
  ASSERT_EQ(s.grid.lambda_f.size(), 2u);
  ASSERT_EQ(s.grid.lambda_j.size(), 4u);
  EXPECT_NEAR(s.grid.lambda_j[3], 0.8, 1e-12);
  EXPECT_EQ(s.grid.tau_j.size(), 10u);  // default axis
  EXPECT_EQ(parseLmiSection(YAML::Load("A: 1")).grid.size(), 1000u);

  auto fieldOf = [](const char* text) {
    try {
      parseLmiSection(YAML::Load(text));
    } catch (const Error& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(fieldOf("lmi: {grid: {lambda_j: []}}"), "lmi/grid/lambda_j");
  EXPECT_EQ(fieldOf("lmi: {grid: {tau_j: {start: 1, step: 1, count: 0}}}"), "lmi/grid/tau_j");
  EXPECT_EQ(fieldOf("lmi: {grid: {lambda_f: [0.1, .nan]}}"), "lmi/grid/lambda_f[2]");
  EXPECT_EQ(fieldOf("lmi: {grid: {lambda_j: [0.5, 1.5]}}"), "lmi/grid/lambda_j");
  EXPECT_EQ(fieldOf("lmi: {margin: -1}"), "lmi/margin");
}

TEST(LmiDesign, BadDataIsRejected) {
  Theorem1Data d = paperData();
  d.N(0, 0) = 5.0;  // no longer Hurwitz
  try {
    solveTheorem1(d, {0.1, 0.1, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNotHurwitz);
  }
  d = paperData();
  d.E.col(1) = d.E.col(0);  // rank 1
  try {
    solveTheorem1(d, {0.1, 0.1, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kRank);
    EXPECT_EQ(e.field(), "E");
  }
  EXPECT_THROW(solveGrid(paperData(), LmiGrid{}), Error);  // zero points
}

// Skipping the SDPs implied infeasible (a smaller λ_f failed) changes no verdict.
TEST(LmiDesign, ImpliedInfeasibilityAgreesWithFullSolve) {
  LmiGrid g;
  g.lambda_f = {3.1, 0.1, 2.1, 5.1};  // unsorted on purpose
  g.lambda_j = {0.1, 0.5, 1.0};
  g.tau_j = {1, 5, 10};
  LmiOptions full;
  full.skip_implied = false;
  const auto a = solveGrid(paperData(), g, LmiOptions{});
  const auto b = solveGrid(paperData(), g, full);
  int implied = 0, feasible = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].feasible, b[i].feasible) << i;
    EXPECT_FALSE(b[i].implied);
    if (a[i].implied) {
      ++implied;
      EXPECT_LT(b[i].t, 1e-6);             // really infeasible when solved
      EXPECT_LE(b[i].t, a[i].t + tAccuracy(false));  // and below the bound carried over
    } else {
      EXPECT_EQ(a[i].t, b[i].t);
    }
    feasible += a[i].feasible;
  }
  // λ_f = 0.1 feasible in all 9 chains, 2.1 in 3; 3.1 is solved where 2.1 held (and fails)
  // and implied in the other 6; 5.1 is implied in all 9.
  EXPECT_EQ(feasible, 9 + 3);
  EXPECT_EQ(implied, 6 + 9);
}

// The DSDP backend (Ubuntu 20.04 has no CSDP library) gives CSDP's verdict at every
// point of the default grid, as the design runs it (skip_implied, both: 325 points solved).
// Measured on this machine: 225 feasible and 79 with F indefinite on both, no point differs;
// on the feasible points |t_csdp - t_dsdp| ≤ 1.1e-6 and the re-checked margins.min() the same
// (DSDP stops at a strictly feasible y a little inside: its t is the lower one). On the solved
// infeasible points near λ_f = 2.1 the best t is 0 (only a singular P); there DSDP stops at
// t ≈ -3e-5 with reduced accuracy where CSDP reaches ≈ 1e-11: both far below lmi/margin.
TEST(LmiDesign, CsdpAndDsdpAgreeOnTheDefaultGrid) {
  if (!sdpBackendBuilt(SdpBackend::kCsdp) || !sdpBackendBuilt(SdpBackend::kDsdp))
    GTEST_SKIP() << "only " << toString(defaultSdpBackend())
                 << " is built (configure with -DRESET_UIO_SDP=both to compare CSDP and DSDP)";
  ASSERT_EQ(defaultSdpBackend(), SdpBackend::kCsdp);  // so defaultGridSolutions() are CSDP's
  LmiOptions dsdp;
  dsdp.sdp.backend = SdpBackend::kDsdp;
  dsdp.jobs = 2;  // forked workers: the results equal the serial ones (ParallelGridEqualsSerial)
  const std::vector<LmiSolution>& a = defaultGridSolutions();
  const std::vector<LmiSolution> b = solveGrid(paperData(), defaultLmiGrid(), dsdp);
  ASSERT_EQ(a.size(), b.size());
  int feasible = 0, indefinite = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const LmiGridPoint& p = a[i].point;
    const std::string where = "(" + std::to_string(p.lambda_f) + ", " + std::to_string(p.lambda_j) + ", " +
                              std::to_string(p.tau_j) + ")";
    ASSERT_EQ(a[i].feasible, b[i].feasible) << where << " csdp t = " << a[i].t << " (" << a[i].reason
                                            << "), dsdp t = " << b[i].t << " (" << b[i].reason << ")";
    EXPECT_EQ(a[i].implied, b[i].implied) << where;
    feasible += b[i].feasible;
    if (!a[i].feasible) {
      EXPECT_LT(b[i].t, 1e-6) << where;
      continue;
    }
    indefinite += b[i].f_indefinite;
    EXPECT_EQ(a[i].f_indefinite, b[i].f_indefinite) << where;
    EXPECT_EQ(b[i].status, SdpStatus::kSolved) << where;
    EXPECT_NEAR(a[i].t, b[i].t, 1e-5) << where;  // measured ≤ 1.1e-6
    EXPECT_NEAR(a[i].margins.min(), b[i].margins.min(), 1e-5) << where;
  }
  EXPECT_EQ(feasible, 225);
  EXPECT_EQ(indefinite, 79);
}
