// Numerical robustness of the design tool: ill-conditioned but valid plants,
// a near-singular CD, a nearly singular P. Each must give a correct design, a warning
// with the number, or a refusal naming the field: never a silently wrong observer.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "paper_fixture.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/design/uio_design.h"

using namespace reset_uio;
using test::rows;

namespace {

// The paper's A with full state output (C = I, so (C, MA) is detectable whatever M) and two
// unknown inputs, CD = D = [[1, 1], [0, 0], [1, 1 + delta]]: cond(CD) ≈ 4/delta.
LinearSystem cdPlant(double delta) {
  LinearSystem s;
  s.A = rows({{-1, 1, 0}, {-1, 0, 0}, {0, -1, -1}});
  s.B = rows({{0}, {0}, {1}});
  s.C = Matrix::Identity(3, 3);
  s.D = rows({{1, 1}, {0, 0}, {1, 1 + delta}});
  return s;
}
// CD = D = [[1, 0], [0, 0], [0, eps]]: cond(CD) = 1/eps exactly.
LinearSystem diagCdPlant(double eps) {
  LinearSystem s;
  s.A = rows({{-1, 1, 0}, {-1, 0, 0}, {0, -1, -1}});
  s.B = rows({{0}, {0}, {1}});
  s.C = Matrix::Identity(3, 3);
  s.D = rows({{1, 0}, {0, 0}, {0, eps}});
  return s;
}
// Time scales 1e-3 ... 1e3 in A (the paper's structure, rescaled rows).
LinearSystem stiffPlant() {
  LinearSystem s;
  s.A = rows({{-1e3, 1e3, 0}, {-1e-3, -1e-3, 0}, {0, -1, -1}});
  s.B = rows({{0}, {0}, {1}});
  s.C = rows({{1, 0, 0}, {0, 0, 1}});
  s.D = rows({{-1}, {0}, {0}});
  return s;
}

Matrix ones(long r, long c) { return Matrix::Constant(r, c, 1.0); }

Error errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& err) {
    return err;
  }
  ADD_FAILURE() << "no reset_uio::Error thrown";
  return Error(ErrorKind::kInput, "none", "none");
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& w : v) s += w + "\n";
  return s;
}

}  // namespace

TEST(CdConditioning, ConditionNumberIsComputed) {
  EXPECT_NEAR(conditionCD(diagCdPlant(1e-10)) / 1e10, 1.0, 1e-6);
  EXPECT_NEAR(conditionCD(test::paperPlant().sys), 1.0, 1e-12);  // CD is a 2x1 column
}

TEST(CdConditioning, WellConditionedDesignHasNoWarningAndExactIdentities) {
  const PlantConfig plant = test::paperPlant();
  const CuioDesign d = designCuio(plant.sys, plant.Y, plant.gain);
  EXPECT_TRUE(d.warnings.empty()) << joined(d.warnings);
  const CuioResiduals r = cuioResiduals(plant.sys, d);
  EXPECT_LT(r.md, 1e-15);
  EXPECT_LT(r.lc, 1e-15);
}

TEST(CdConditioning, Cond1e10WarnsWithTheNumberAndStaysExact) {
  const LinearSystem sys = diagCdPlant(1e-10);
  const CuioDesign d = designCuio(sys, ones(3, 3), GainSpec{});
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("C*D"), std::string::npos) << d.warnings[0];
  EXPECT_NE(d.warnings[0].find("1e+10"), std::string::npos) << d.warnings[0];
  const CuioResiduals r = cuioResiduals(sys, d);
  EXPECT_LT(r.md, 1e-12);
  EXPECT_LT(r.lc, 1e-12);
  EXPECT_TRUE(isHurwitz(d.N));
}

TEST(CdConditioning, NearlyCollinearCdWarnsOrRefusesButNeverSilentlyWrong) {
  // cond ≈ 4/delta: 4e5 (quiet), 4e9 (warn), 4e13 (refused before (CD)⁺ is formed).
  {
    const LinearSystem sys = cdPlant(1e-5);
    const CuioDesign d = designCuio(sys, ones(3, 3), GainSpec{});
    EXPECT_TRUE(d.warnings.empty()) << joined(d.warnings);
    EXPECT_LT(cuioResiduals(sys, d).md, 1e-8);
  }
  {
    const LinearSystem sys = cdPlant(1e-9);
    EXPECT_NEAR(conditionCD(sys) / 4e9, 1.0, 1e-3);
    try {
      const CuioDesign d = designCuio(sys, ones(3, 3), GainSpec{});
      ASSERT_EQ(d.warnings.size(), 1u);
      EXPECT_NE(d.warnings[0].find("condition number 4e+09"), std::string::npos) << d.warnings[0];
      const CuioResiduals r = cuioResiduals(sys, d);
      EXPECT_LE(r.md, kCuioIdentityTolerance);
      EXPECT_LE(r.lc, kCuioIdentityTolerance);
    } catch (const Error& e) {  // a refusal is acceptable, but it must name the field
      EXPECT_FALSE(e.field().empty()) << e.what();
    }
  }
  const Error e = errorOf([] { designCuio(cdPlant(1e-13), ones(3, 3), GainSpec{}); });
  EXPECT_EQ(e.kind(), ErrorKind::kRank);
  EXPECT_EQ(e.field(), "C*D");
  EXPECT_NE(std::string(e.what()).find("condition number"), std::string::npos) << e.what();
}

TEST(CdConditioning, Cond1e13IsRefusedAsRankErrorNamingCD) {
  const LinearSystem sys = diagCdPlant(1e-13);
  EXPECT_EQ(numericalRank(sys.C * sys.D), 2);  // 3 * eps * 1 < 1e-13  // the plain rank test still passes
  const Error e = errorOf([&] { uioE(sys, ones(3, 3)); });
  EXPECT_EQ(e.kind(), ErrorKind::kRank);
  EXPECT_EQ(e.field(), "C*D");
  EXPECT_NE(std::string(e.what()).find("1e+13"), std::string::npos) << e.what();
}

TEST(StiffPlant, TimeScales1e3To1e_3GiveAnExactDesign) {
  const LinearSystem sys = stiffPlant();
  const CuioDesign d = designCuio(sys, ones(3, 2), GainSpec{});
  EXPECT_TRUE(d.warnings.empty()) << joined(d.warnings);
  const CuioResiduals r = cuioResiduals(sys, d);
  EXPECT_LT(r.md, 1e-14);
  EXPECT_LT(r.lc, 1e-12);
  EXPECT_TRUE(isHurwitz(d.N));
  // e = Z - Mx: e' = Ne on a random (x, Z), i.e. NZ + Ly - MAx - N(Z - Mx) = 0 (u = v = 0).
  const Vector x = (Vector(3) << 0.3, -2.0, 1.5).finished();
  const Vector Z = (Vector(3) << 1.0, 0.2, -0.7).finished();
  const Vector lhs = d.N * Z + d.L * (sys.C * x) - d.M * sys.A * x;
  EXPECT_LT((lhs - d.N * (Z - d.M * x)).norm(), 1e-9 * (1.0 + d.N.norm() + d.L.norm()));
}

TEST(StiffPlant, LmiGridPointsAreCertifiedOnlyWithTheirReason) {
  const LinearSystem sys = stiffPlant();
  const CuioDesign d = designCuio(sys, ones(3, 2), GainSpec{});
  const Theorem1Data data{d.N, d.M, d.E, sys.C};
  LmiGrid grid;
  grid.lambda_f = {0.1, 1.1};
  grid.lambda_j = {0.8};
  grid.tau_j = {1.0};
  LmiOptions opt;
  opt.sector_samples = 100;
  for (const LmiSolution& s : solveGrid(data, grid, opt)) {
    EXPECT_EQ(s.feasible, s.reason.empty()) << s.reason;
    if (!s.feasible) continue;
    const Theorem1Margins m = theorem1Margins(d.N, s.P, s.F, s.H, s.point);
    EXPECT_GT(m.min(), 0.0);
    EXPECT_GE(m.p_ratio, kMinPConditionRatio);
  }
}

TEST(PConditioning, NearlySingularPIsNotCertified) {
  // N = -I, F = 0, H = 0: every margin is positive, but P = diag(1, 1e-10) is singular
  // to rounding.
  const Matrix N = -Matrix::Identity(2, 2), F = Matrix::Zero(2, 2), H = Matrix::Zero(2, 2);
  const LmiGridPoint pt{1.0, 0.5, 1.0};
  const Matrix P_bad = rows({{1, 0}, {0, 1e-10}});
  const Theorem1Margins bad = theorem1Margins(N, P_bad, F, H, pt);
  EXPECT_GT(bad.min(), 0.0);
  EXPECT_NEAR(bad.p_ratio, 1e-10, 1e-16);
  const std::string why = certificationIssue(bad, 1e-3, 1e-6);
  EXPECT_NE(why.find("P is nearly singular"), std::string::npos) << why;
  EXPECT_NE(why.find("1e-10"), std::string::npos) << why;

  const Matrix P_ok = rows({{1, 0}, {0, 1e-6}});
  const Theorem1Margins ok = theorem1Margins(N, P_ok, F, H, pt);
  EXPECT_NEAR(ok.p_ratio, 1e-6, 1e-12);
  EXPECT_EQ(certificationIssue(ok, 1e-3, 1e-6), "");
  // The other reasons, in order.
  EXPECT_NE(certificationIssue(ok, 1e-7, 1e-6).find("SDP margin t"), std::string::npos);
  Theorem1Margins neg = ok;
  neg.lmi2 = -1e-3;
  EXPECT_NE(certificationIssue(neg, 1e-3, 1e-6).find("LMI-stab2"), std::string::npos);
}

TEST(PConditioning, PaperGridPointIsCertifiedWithAWellConditionedP) {
  const PlantConfig plant = test::paperPlant();
  const CuioDesign d = designCuio(plant.sys, plant.Y, plant.gain);
  LmiOptions opt;
  opt.sector_samples = 100;
  const LmiSolution s = solveTheorem1({d.N, d.M, d.E, plant.sys.C}, {1.1, 0.8, 1.0}, opt);
  EXPECT_TRUE(s.feasible) << s.reason;
  EXPECT_EQ(s.reason, "");
  EXPECT_GT(s.margins.p_ratio, 1e-2);
  EXPECT_LE(s.margins.p_ratio, 1.0);
}

TEST(CuioIdentities, CorruptedDesignsAreRefusedNamingTheIdentity) {
  const PlantConfig plant = test::paperPlant();
  const CuioDesign good = designCuio(plant.sys, plant.Y, plant.gain);
  EXPECT_NO_THROW(verifyCuioIdentities(plant.sys, good));

  CuioDesign badL = good;
  badL.L(0, 1) *= 1.0 + 1e-6;
  Error e = errorOf([&] { verifyCuioIdentities(plant.sys, badL); });
  EXPECT_EQ(e.kind(), ErrorKind::kSolver);
  EXPECT_EQ(e.field(), "L*C - M*A + N*M");
  EXPECT_GT(cuioResiduals(plant.sys, badL).lc, 1e-8);

  CuioDesign badM = good;
  badM.M(0, 0) += 1e-6;  // paper: M(0,0) = 0, so MD = M(:,0) * (-1) is no longer zero
  e = errorOf([&] { verifyCuioIdentities(plant.sys, badM); });
  EXPECT_EQ(e.kind(), ErrorKind::kRank);
  EXPECT_EQ(e.field(), "M*D");
  EXPECT_NE(std::string(e.what()).find("|MD|/(|M||D|)"), std::string::npos) << e.what();

  CuioDesign nanN = good;
  nanN.N(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(errorOf([&] { verifyCuioIdentities(plant.sys, nanN); }).field(), "L*C - M*A + N*M");
}

// ---------------------------------------------------------------------------------------
// The CLI surfaces warnings on stderr and as a --json "warnings" list.

namespace {

using test::ToolRun;

std::string tempDir() {
  char tmpl[] = "/tmp/ruio_robust_XXXXXX";
  return mkdtemp(tmpl);
}

ToolRun ruio(const std::string& args, const std::string& dir) { return test::runDesignTool(args, dir); }

std::string plantYaml(const std::string& dir, const std::string& name, const std::string& D) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << "A: [[-1, 1, 0], [-1, 0, 0], [0, -1, -1]]\nB: [[0], [0], [1]]\n"
                         "C: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\nD: "
                      << D << "\nuio:\n  Y: [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n  gain: {method: lqr}\n";
  return path;
}

}  // namespace

TEST(CliWarnings, CuioReportsCdConditioning) {
  const std::string dir = tempDir();
  const ToolRun ok = ruio("cuio '" + test::sourcePath("config/paper_example_plant.yaml") + "' --json", dir);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_TRUE(j["warnings"].is_array());
  EXPECT_TRUE(j["warnings"].empty());
  EXPECT_LT(j["checks"]["MD_relative"].get<double>(), 1e-15);

  const std::string warn = plantYaml(dir, "warn.yaml", "[[1, 0], [0, 0], [0, 1e-10]]");
  const ToolRun w = ruio("cuio '" + warn + "' --json", dir);
  ASSERT_EQ(w.code, 0) << w.err;
  const auto jw = nlohmann::json::parse(w.out);
  ASSERT_EQ(jw["warnings"].size(), 1u);
  EXPECT_NE(jw["warnings"][0].get<std::string>().find("C*D"), std::string::npos);
  EXPECT_NEAR(jw["checks"]["cond_CD"].get<double>() / 1e10, 1.0, 1e-6);
  EXPECT_NE(w.err.find("warning: C*D is ill-conditioned: condition number 1e+10"), std::string::npos)
      << w.err;

  const std::string refuse = plantYaml(dir, "refuse.yaml", "[[1, 0], [0, 0], [0, 1e-13]]");
  const ToolRun r = ruio("cuio '" + refuse + "'", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("C*D"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("condition number 1e+13"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(CliWarnings, CheckFlagsNearlySingularPAndListsWarnings) {
  const std::string dir = tempDir();
  const std::string paper = test::sourcePath("config/paper_example_observer.yaml");
  const ToolRun ok = ruio("check '" + paper + "' --json", dir);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_TRUE(j["warnings"].is_array() && j["warnings"].empty());
  int seen = 0;
  for (const auto& c : j["checks"]) {
    if (c["name"] == "P_conditioning" || c["name"] == "MD_zero" || c["name"] == "error_identity") {
      ++seen;
      EXPECT_TRUE(c["ok"].get<bool>()) << c.dump();
    }
    if (c["name"] == "MD_zero") {
      EXPECT_LT(c["value"].get<double>(), 1e-15);
    }
  }
  EXPECT_EQ(seen, 3);

  YAML::Node root = YAML::LoadFile(paper);
  root["reset"]["P"] = YAML::Load("[[0.6, 0, 0], [0, 0.4, 0], [0, 0, 1e-10]]");
  YAML::Emitter e;
  e << root;
  const std::string bad = dir + "/singularP.yaml";
  std::ofstream(bad) << e.c_str();
  const ToolRun r = ruio("check '" + bad + "' --json", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("P_conditioning fails"), std::string::npos) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);  // must outlive the loop (ASan)
  for (const auto& c : report["checks"])
    if (c["name"] == "P_conditioning") {
      EXPECT_FALSE(c["ok"].get<bool>());
      EXPECT_NEAR(c["value"].get<double>(), 1e-10 / 0.6, 1e-14);
    }
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(CliWarnings, DesignJsonHasAWarningsList) {
  const std::string dir = tempDir();
  std::stringstream ss;
  ss << std::ifstream(test::sourcePath("config/paper_example_plant.yaml")).rdbuf()
     << "\nlmi:\n  grid: {lambda_f: [1.1], lambda_j: [0.8], tau_j: [1]}\n";
  const std::string plant = dir + "/plant.yaml";
  std::ofstream(plant) << ss.str();
  const ToolRun r =
      ruio("design '" + plant + "' -o '" + dir + "/obs.yaml' --trials=10 --jobs=1 --json --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["warnings"].is_array());
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  std::system(("rm -rf '" + dir + "'").c_str());
}
