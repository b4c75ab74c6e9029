// ruio_design design | check | evaluate, run as a user would (exit codes, stdout, files).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "paper_fixture.h"
#include "reset_uio/core/numerics/sdp.h"

namespace {

using reset_uio::test::smallGridPlant;
using reset_uio::test::TempDir;
using reset_uio::test::ToolRun;
using reset_uio::test::write;

ToolRun ruio(const std::string& args, const TempDir& dir) {
  return reset_uio::test::runDesignTool(args, dir.path());
}

const std::string kPaperObserver = std::string(RUIO_SOURCE_DIR) + "/config/paper_example_observer.yaml";
const std::string kPaperPlant = std::string(RUIO_SOURCE_DIR) + "/config/paper_example_plant.yaml";
using reset_uio::test::changedYaml;
}  // namespace

TEST(CliCheck, PaperObserverPasses) {
  TempDir dir;
  const ToolRun r = ruio("check '" + kPaperObserver + "'", dir);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("all checks hold"), std::string::npos);
  const ToolRun j = ruio("check '" + kPaperObserver + "' --json", dir);
  ASSERT_EQ(j.code, 0);
  const auto json = nlohmann::json::parse(j.out);
  EXPECT_TRUE(json["ok"].get<bool>());
  for (const auto& c : json["checks"])
    if (c["name"] == "LMI-stab1") EXPECT_NEAR(c["value"].get<double>(), 0.3594, 1e-3);
}

TEST(CliCheck, PerturbedObserversFailWithTheReason) {
  TempDir dir;
  const std::string negF = changedYaml(dir, kPaperObserver, "negF.yaml", [](YAML::Node& r) {
    for (auto row : r["reset"]["F"])
      for (size_t j = 0; j < row.size(); ++j) row[j] = -row[j].as<double>();
  });
  ToolRun r = ruio("check '" + negF + "'", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("LMI-stab2 fails"), std::string::npos) << r.err;  // -F: LMI-stab1 still holds
  EXPECT_NE(r.err.find("LMI-stab3 fails"), std::string::npos) << r.err;

  const std::string badAR = changedYaml(dir, kPaperObserver, "badAR.yaml", [](YAML::Node& r) {
    r["reset"]["A_R"][1][1] = 1.5;  // paper: 0.3264
  });
  r = ruio("check '" + badAR + "'", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("LMI-stab2 fails"), std::string::npos) << r.err;

  const std::string badTau = changedYaml(dir, kPaperObserver, "tau.yaml", [](YAML::Node& r) { r["reset"]["tau_j"] = 2; });
  r = ruio("check '" + badTau + "' --json", dir);
  EXPECT_EQ(r.code, 1);
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_FALSE(json["ok"].get<bool>());

  const std::string nanP = changedYaml(dir, kPaperObserver, "nan.yaml", [](YAML::Node& r) { r["reset"]["P"][0][0] = ".nan"; });
  r = ruio("check '" + nanP + "'", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("reset/P"), std::string::npos) << r.err;
}

TEST(CliEvaluate, JsonShapeAndNumbers) {
  TempDir dir;
  const ToolRun r = ruio("evaluate '" + kPaperObserver + "' --trials=200 --seed=3 --law=1 --json --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["laws"].size(), 1u);
  for (int k = 0; k < 1; ++k) {
    const auto& law = json["laws"][k];
    EXPECT_EQ(law["law"].get<int>(), k + 1);
    double l2 = 0, ts = 0;
    ASSERT_EQ(law["l2_bands"].size(), 5u);
    for (int b = 0; b < 5; ++b) {
      l2 += law["l2_bands"][b].get<double>();
      ts += law["ts_bands"][b].get<double>();
    }
    EXPECT_NEAR(l2, 100.0, 1e-9);
    EXPECT_NEAR(ts, 100.0, 1e-9);
    EXPECT_GT(law["avg_l2_improvement"].get<double>(), 10.0);  // every law improves on average
    EXPECT_GE(law["worse_share"].get<double>(), 0.0);
  }
  EXPECT_EQ(ruio("evaluate '" + kPaperObserver + "' --law=5", dir).code, 2);
  EXPECT_EQ(ruio("evaluate '" + kPaperObserver + "' --trials=abc", dir).code, 2);
}

TEST(CliDesign, SmallGridEndToEndPassesCheck) {
  TempDir dir;
  const std::string plant = smallGridPlant(dir, "{lambda_f: [1.1], lambda_j: [0.6, 0.8], tau_j: [1, 2]}");
  const std::string obs = dir.file("observer.yaml"), report = dir.file("report.md");
  const ToolRun r = ruio("design '" + plant + "' -o '" + obs + "' --report='" + report +
                         "' --trials=100 --json --quiet --no-pictures", dir);  // pictures: test_design_report
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["feasible"].size(), 4u);  // all four points satisfy Theorem 1
  for (const char* key : {"lambda_f", "lambda_j", "tau_j", "margin", "f_indefinite", "stab3",
                          "l2_improved_share", "ts_improved_share"})
    EXPECT_TRUE(json["feasible"][0].contains(key)) << key;
  EXPECT_TRUE(json["chosen"]["f_indefinite"].get<bool>());
  EXPECT_GT(json["chosen"]["margin"].get<double>(), 0.1);
  const ToolRun c = ruio("check '" + obs + "'", dir);
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  std::ifstream md(report);
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("| # | lambda_f"), std::string::npos);
  // --no-pictures: the data but no picture, and no warning about it.
  EXPECT_NE(ss.str().find("skipped (--no-pictures)"), std::string::npos);
  EXPECT_FALSE(std::ifstream(dir.file("report_map.png")).good());
  EXPECT_TRUE(std::ifstream(dir.file("report_data/grid.csv")).good());
  EXPECT_EQ(r.err.find("pictures"), std::string::npos) << r.err;
  const YAML::Node written = YAML::LoadFile(obs);
  EXPECT_DOUBLE_EQ(written["reset"]["lambda_f"].as<double>(), 1.1);
  EXPECT_TRUE(written["notes"]["monte_carlo"].IsDefined());
}

TEST(CliDesign, BadInputLeavesNoFile) {
  TempDir dir;
  const std::string obs = dir.file("observer.yaml");
  auto noOutput = [&] {
    EXPECT_FALSE(std::ifstream(obs).good());
    EXPECT_FALSE(std::ifstream(obs + ".tmp").good());
  };
  // No feasible point: λ_f = 9.1 only.
  std::string plant = smallGridPlant(dir, "{lambda_f: [9.1], lambda_j: [0.5], tau_j: [1]}", "p1.yaml");
  ToolRun r = ruio("design '" + plant + "' -o '" + obs + "' --quiet", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("no grid point satisfies Theorem 1"), std::string::npos) << r.err;
  noOutput();
  // A grid of zero points.
  plant = smallGridPlant(dir, "{lambda_j: []}", "p2.yaml");
  r = ruio("design '" + plant + "' -o '" + obs + "' --quiet", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("lmi/grid/lambda_j"), std::string::npos) << r.err;
  noOutput();
  // NaN in the model.
  write(dir.file("p3.yaml"), "A: [[-1, 1, 0], [-1, .nan, 0], [0, -1, -1]]\nB: [[0], [0], [1]]\n"
                             "C: [[1, 0, 0], [0, 0, 1]]\nD: [[-1], [0], [0]]\nuio: {Y: [[1, 1], [1, 1], [1, 1]]}\n");
  r = ruio("design '" + dir.file("p3.yaml") + "' -o '" + obs + "' --quiet", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("A"), std::string::npos) << r.err;
  noOutput();
  // Rank condition: C D = 0 while D ≠ 0.
  write(dir.file("p4.yaml"), "A: [[-1, 1, 0], [-1, 0, 0], [0, -1, -1]]\nB: [[0], [0], [1]]\n"
                             "C: [[1, 0, 0], [0, 0, 1]]\nD: [[0], [1], [0]]\nuio: {Y: [[1, 1], [1, 1], [1, 1]]}\n");
  r = ruio("design '" + dir.file("p4.yaml") + "' -o '" + obs + "' --quiet", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("rank"), std::string::npos) << r.err;
  noOutput();
  // An unknown objective, on the command line (bad arguments) and in the plant file (bad model).
  r = ruio("design '" + kPaperPlant + "' -o '" + obs + "' --objective=widest --quiet", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--objective: unknown objective 'widest'"), std::string::npos) << r.err;
  plant = smallGridPlant(dir, "{lambda_f: [1.1], lambda_j: [0.8], tau_j: [1]}\n  objective: widest", "p5.yaml");
  r = ruio("design '" + plant + "' -o '" + obs + "' --quiet", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("lmi/objective"), std::string::npos) << r.err;
  noOutput();
  // An unknown --gain; joint without the noisy Monte Carlo (the paper plant declares no noise).
  r = ruio("design '" + kPaperPlant + "' -o '" + obs + "' --gain=jiont --quiet", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--gain: must be declared, lqr, optimal or joint (got 'jiont')"), std::string::npos) << r.err;
  r = ruio("design '" + kPaperPlant + "' -o '" + obs + "' --gain=joint --quiet", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--gain: joint needs the sampled Monte Carlo with noise_sigma > 0"), std::string::npos) << r.err;
  noOutput();
  // An unknown SDP backend, as --sdp and in the environment (both bad arguments).
  r = ruio("design '" + kPaperPlant + "' -o '" + obs + "' --sdp=mosek --quiet", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--sdp: unknown SDP backend 'mosek' (expected csdp or dsdp"), std::string::npos) << r.err;
  r = reset_uio::test::runDesignTool("design '" + kPaperPlant + "' -o '" + obs + "' --quiet", dir.path(),
                                     "RESET_UIO_SDP=mosek ");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("RESET_UIO_SDP: unknown SDP backend 'mosek'"), std::string::npos) << r.err;
  noOutput();
  // Missing -o, bad --jobs.
  EXPECT_EQ(ruio("design '" + kPaperPlant + "'", dir).code, 2);
  EXPECT_EQ(ruio("design '" + kPaperPlant + "' -o '" + obs + "' --jobs=0", dir).code, 2);
  noOutput();
}

// --sdp picks the backend, over RESET_UIO_SDP, over the configured default; the observer's notes
// say which ran, and both backends design the same point (one grid point, a few trials).
TEST(CliDesign, SdpBackendFlagAndEnvironment) {
  TempDir dir;
  const std::string plant = smallGridPlant(dir, "{lambda_f: [1.1], lambda_j: [0.8], tau_j: [1]}");
  auto design = [&](const std::string& flags, const std::string& env, const std::string& name) {
    const std::string obs = dir.file(name + ".yaml");
    const ToolRun r = reset_uio::test::runDesignTool("design '" + plant + "' -o '" + obs + "' --trials=20 --json --quiet " +
                                                     flags, dir.path(), env);
    EXPECT_EQ(r.code, 0) << flags << " " << env << ": " << r.err;
    return std::make_pair(YAML::LoadFile(obs)["notes"]["sdp"].as<std::string>(),
                          nlohmann::json::parse(r.out)["chosen"]["margin"].get<double>());
  };
  const std::string fallback = reset_uio::toString(reset_uio::defaultSdpBackend());
  const auto by_default = design("", "", "default");
  EXPECT_EQ(by_default.first, fallback);
  for (reset_uio::SdpBackend b : reset_uio::builtSdpBackends()) {
    const std::string name = reset_uio::toString(b);
    const auto flag = design("--sdp=" + name, "RESET_UIO_SDP=mosek ", name);  // the flag wins
    EXPECT_EQ(flag.first, name);
    EXPECT_NEAR(flag.second, by_default.second, 1e-5) << name;  // the point's t ≈ 0.217
    EXPECT_EQ(design("", "RESET_UIO_SDP=" + name + " ", name + "_env").first, name);
  }
  for (reset_uio::SdpBackend b : {reset_uio::SdpBackend::kCsdp, reset_uio::SdpBackend::kDsdp}) {
    if (reset_uio::sdpBackendBuilt(b)) continue;
    const ToolRun r = ruio("design '" + plant + "' -o '" + dir.file("x.yaml") + "' --quiet --sdp=" +
                           reset_uio::toString(b), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("is not built in"), std::string::npos) << r.err;
  }
}
