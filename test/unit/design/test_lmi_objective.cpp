// The objectives that pick one solution of Theorem 1's LMIs (lmi_sdp.h), at the paper's point
// (λ_f, λ_j, τ_j) = (1.1, 0.8, 1): each is certified by the eigenvalue re-check, each improves
// its own quantity over the max-margin solution (recomputed here from the returned matrices),
// the bounds derived in lmi_sdp.h hold, max_margin is untouched, bad names are refused.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "core/design/lmi_sdp.h"

using namespace reset_uio;

namespace {

// The C-UIO of the paper's observer file (K to full precision) and the plant's C.
Theorem1Data paperData() {
  const ObserverConfig c = test::paperObserver();
  return {c.cuio.N, c.cuio.M, c.cuio.E, c.plant.C};
}

const LmiGridPoint kPaperPoint{1.1, 0.8, 1.0};

LmiSolution solve(LmiObjective objective, double theta = 0.1) {
  LmiOptions o;
  o.objective = objective;
  o.objective_theta = theta;
  return solveTheorem1(paperData(), kPaperPoint, o);
}

// Theorem 1 in double precision, from the matrices alone.
void expectCertified(const LmiSolution& s, const char* what) {
  const Theorem1Data d = paperData();
  ASSERT_TRUE(s.feasible) << what << ": " << s.reason;
  const Theorem1Margins m = theorem1Margins(d.N, s.P, s.F, s.H, kPaperPoint);
  EXPECT_GT(m.min(), 0.0) << what;
  EXPECT_NEAR(s.P.trace(), 1.0, 1e-12) << what;  // every objective on the same scale
  EXPECT_LT((s.H - (d.M - s.P.llt().solve(s.R * d.C))).norm(), 1e-9) << what;  // H = M - P⁻¹RC
}

}  // namespace

TEST(LmiObjective, MaxMarginIsTheDefaultAndUnchanged) {
  const LmiSolution plain = solveTheorem1(paperData(), kPaperPoint);
  const LmiSolution named = solve(LmiObjective::kMaxMargin);
  EXPECT_EQ(plain.t, named.t);  // bit for bit
  EXPECT_EQ((plain.P - named.P).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(plain.t_max, plain.t);
  EXPECT_FALSE(plain.objective_applied);
  EXPECT_NEAR(plain.t, 0.1887, 1e-3);  // test_lmi_design's value
  EXPECT_EQ(plain.objective_value, plain.margins.min());
  // The other objectives start from the same first solve.
  EXPECT_EQ(solve(LmiObjective::kMaxSector).t_max, plain.t);
  EXPECT_EQ(solve(LmiObjective::kMinJump).t_max, plain.t);
}

TEST(LmiObjective, MaxSectorLowersTraceFWithinItsBound) {
  const LmiSolution base = solve(LmiObjective::kMaxMargin), s = solve(LmiObjective::kMaxSector);
  expectCertified(s, "max_sector");
  EXPECT_TRUE(s.objective_applied);
  EXPECT_GE(s.t, 0.1 * s.t_max - 1e-7);  // t ≥ θ t*
  EXPECT_LT(s.t, 0.5 * s.t_max);         // the margin was spent on the objective
  EXPECT_DOUBLE_EQ(s.objective_value, s.F.trace());
  EXPECT_LT(s.F.trace(), base.F.trace() - 0.1);  // measured: -0.62 against 2.04
  // trace F ≥ (n t - λ_j)/τ_j (top-left block of LMI-stab2 ⪰ tI, trace P = 1).
  EXPECT_GE(s.F.trace(), (3.0 * s.t - kPaperPoint.lambda_j) / kPaperPoint.tau_j - 1e-7);
  EXPECT_TRUE(s.f_indefinite);
  EXPECT_GT(s.sector_share, base.sector_share + 0.3);  // measured: 81 % against 6 %
  // A smaller θ leaves more room: trace F no larger.
  EXPECT_LE(solve(LmiObjective::kMaxSector, 0.05).F.trace(), s.F.trace() + 1e-7);
}

TEST(LmiObjective, MinJumpLowersNormOfPHWithinItsBound) {
  const Theorem1Data d = paperData();
  const LmiSolution base = solve(LmiObjective::kMaxMargin), s = solve(LmiObjective::kMinJump);
  expectCertified(s, "min_jump");
  EXPECT_TRUE(s.objective_applied);
  EXPECT_GE(s.t, 0.1 * s.t_max - 1e-7);
  const double norm_ph = (s.P * s.H).operatorNorm(), base_ph = (base.P * base.H).operatorNorm();
  EXPECT_NEAR(s.objective_value, norm_ph, 1e-12);
  EXPECT_LT(norm_ph, base_ph - 0.1);  // measured: 0.082 against 0.76
  // ‖PH‖₂ = ‖PM - RC‖₂ ≥ ‖PMΠ‖₂, Π = I - C⁺C (the jump is the identity on ker C).
  const Matrix Pi = Matrix::Identity(3, 3) - d.C.completeOrthogonalDecomposition().pseudoInverse() * d.C;
  EXPECT_GE(norm_ph, (s.P * d.M * Pi).operatorNorm() - 1e-9);
  EXPECT_LT((s.H * Pi - Pi).norm(), 1e-9);
  // The max-margin and max-sector solutions satisfy the same LMIs: neither beats min_jump.
  const LmiSolution sector = solve(LmiObjective::kMaxSector);
  EXPECT_LE(norm_ph, (sector.P * sector.H).operatorNorm() + 1e-7);
}

TEST(LmiObjective, NoRoomForTheObjectiveKeepsTheMaxMarginSolution) {
  LmiOptions o;
  o.objective = LmiObjective::kMaxSector;
  o.margin = 0.05;  // above θ t* = 0.019, below t* = 0.189
  const LmiSolution s = solveTheorem1(paperData(), kPaperPoint, o);
  EXPECT_FALSE(s.objective_applied);
  EXPECT_EQ(s.t, s.t_max);
  EXPECT_TRUE(s.feasible) << s.reason;
  EXPECT_DOUBLE_EQ(s.objective_value, s.F.trace());
}

TEST(LmiObjective, ParallelGridEqualsSerial) {
  LmiGrid g;
  g.lambda_f = {1.1, 2.1, 4.1};  // 4.1 fails: its objective solve is skipped
  g.lambda_j = {0.8, 1.0};
  g.tau_j = {1, 5};
  LmiOptions serial;
  serial.objective = LmiObjective::kMinJump;
  LmiOptions parallel = serial;
  parallel.jobs = 2;
  const auto a = solveGrid(paperData(), g, serial), b = solveGrid(paperData(), g, parallel);
  ASSERT_EQ(a.size(), b.size());
  int applied = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t) << i;
    EXPECT_EQ(a[i].t_max, b[i].t_max) << i;  // carried through the fork-pool record
    EXPECT_EQ(a[i].objective_applied, b[i].objective_applied) << i;
    EXPECT_EQ(a[i].feasible, b[i].feasible) << i;
    EXPECT_EQ(a[i].objective, LmiObjective::kMinJump);
    if (a[i].objective_applied) {
      EXPECT_GT(a[i].t_max, a[i].t) << i;
    }
    applied += a[i].objective_applied;
    if (a[i].point.lambda_f > 4.0) {
      EXPECT_FALSE(a[i].objective_applied || a[i].feasible) << i;
    }
  }
  EXPECT_GE(applied, 4);  // the λ_f = 1.1 row at least
}

TEST(LmiObjective, NamesAndYamlKeys) {
  for (LmiObjective o : {LmiObjective::kMaxMargin, LmiObjective::kMaxSector, LmiObjective::kMinJump})
    EXPECT_EQ(lmiObjectiveFromString(toString(o)), o);
  test::expectErrorNaming("objective", [] { lmiObjectiveFromString("widest", "objective"); });
  const LmiSection s = parseLmiSection(YAML::Load("lmi: {objective: min_jump, objective_theta: 0.25}"));
  EXPECT_EQ(s.options.objective, LmiObjective::kMinJump);
  EXPECT_DOUBLE_EQ(s.options.objective_theta, 0.25);
  EXPECT_EQ(parseLmiSection(YAML::Load("lmi: {margin: 1e-6}")).options.objective, LmiObjective::kMaxMargin);
  auto fieldOf = [](const char* text) {
    try {
      parseLmiSection(YAML::Load(text));
    } catch (const Error& e) {
      return e.field() + ": " + e.reason();
    }
    return std::string("no error");
  };
  EXPECT_EQ(fieldOf("lmi: {objective: widest}"),
            "lmi/objective: unknown objective 'widest' (expected max_margin, max_sector or min_jump)");
  EXPECT_EQ(fieldOf("lmi: {objective: [max_sector]}"), "lmi/objective: expected a string");
  EXPECT_EQ(fieldOf("lmi: {objective_theta: 1}"), "lmi/objective_theta: must be in (0, 1)");
  EXPECT_EQ(fieldOf("lmi: {objective_theta: 0}"), "lmi/objective_theta: must be in (0, 1)");
  EXPECT_EQ(fieldOf("lmi: {objective_theta: .nan}").rfind("lmi/objective_theta", 0), 0u);
}
