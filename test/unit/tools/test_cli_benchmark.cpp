// ruio_design benchmark, run as a user would: --quick on config/benchmark.yaml (the summary,
// the JSON, the report with its data and pictures) and the bad flags and files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "paper_fixture.h"

namespace {

using reset_uio::test::expectPng;
using reset_uio::test::pythonWithMatplotlib;
using reset_uio::test::ScopedEnv;
using reset_uio::test::slurp;
using reset_uio::test::sourcePath;
using reset_uio::test::TempDir;
using reset_uio::test::ToolRun;

ToolRun ruio(const std::string& args, const TempDir& dir) {
  return reset_uio::test::runDesignTool(args, dir.path());
}

const std::string kSuite = sourcePath("config/benchmark.yaml");

}  // namespace

TEST(CliBenchmark, QuickRunJsonAndSummary) {
  TempDir dir;
  const ToolRun j = ruio("benchmark '" + kSuite + "' --quick --json --quiet", dir);
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_TRUE(j.err.empty()) << j.err;  // --quiet
  const auto json = nlohmann::json::parse(j.out);
  EXPECT_EQ(json["trials"], 1);
  EXPECT_EQ(json["noise_sigmas"], nlohmann::json({0.0, 0.2}));  // the first and last sigma
  ASSERT_EQ(json["cells"].size(), 3u * 2u * 2u);               // plants x first two signals x sigmas
  for (const auto& cell : json["cells"]) {
    const auto& c = cell["estimators"]["C-UIO"];
    const auto& r = cell["estimators"]["R-UIO"];
    EXPECT_TRUE(c["v_hat_rms"].is_null());  // no v̂ from the UIOs (yet): null, the table's "-"
    EXPECT_TRUE(r["v_hat_rms"].is_null());
    for (const char* kalman : {"augmented KF", "GDM"}) {
      EXPECT_TRUE(cell["estimators"][kalman]["v_hat_rms"].is_number()) << cell.dump();
      EXPECT_EQ(cell["estimators"][kalman]["resets"], 0.0);
    }
    const double rt = r["transient_l2"].get<double>(), ct = c["transient_l2"].get<double>();
    EXPECT_GT(ct, 0.0);
    // From y(0) (x_hat0: from_output, doc/benchmark.md): the paper's R-UIO beats its C-UIO;
    // the motor's cannot (y(0) leaves only the current unknown, an interval centred on x̂(0):
    // no jump helps, no reset, the same error); the vehicle's wins without noise and is within
    // 5 % of its C-UIO at σ = 0.2.
    if (cell["plant"] == "paper" || (cell["plant"] == "vehicle_lateral" && cell["noise_sigma"] == 0.0)) {
      EXPECT_LT(rt, ct) << cell.dump();
      EXPECT_GE(r["resets"].get<double>(), 1.0);
    } else if (cell["plant"] == "dc_motor") {
      EXPECT_NEAR(rt, ct, 1e-9 * ct) << cell.dump();
      EXPECT_EQ(r["resets"].get<double>(), 0.0);
    } else {
      EXPECT_NEAR(rt, ct, 0.05 * ct) << cell.dump();
    }
  }
  EXPECT_EQ(json["cells"][0]["plant"], "paper");
  EXPECT_EQ(json["cells"][0]["signal"], "slow_sine");

  const ToolRun s = ruio("benchmark '" + kSuite + "' --quick --plants=dc_motor", dir);
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("| dc_motor | 0 | "), std::string::npos) << s.out;
  EXPECT_EQ(s.out.find("| paper |"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("dc_motor: R-UIO transient ‖e‖₂ below the C-UIO's in 0/4 cells"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("within 2× of the better Kalman filter's in 4/4"), std::string::npos) << s.out;
  EXPECT_NE(s.err.find("benchmark (4 cells x 1 trials)"), std::string::npos) << s.err;  // progress on stderr
}

TEST(CliBenchmark, ReportWithDataAndPictures) {
  const std::string python = pythonWithMatplotlib();
  if (python.empty()) GTEST_SKIP() << "no python3 with matplotlib and numpy (python3-matplotlib)";
  const ScopedEnv use_python("RUIO_PYTHON", python.c_str());
  const ScopedEnv default_script("RUIO_PLOT_BENCHMARK", nullptr);
  TempDir dir;
  const ToolRun r = ruio("benchmark '" + kSuite + "' --quick --plants=paper,vehicle_lateral --quiet --report='" +
                             dir.file("bench.md") + "'",
                         dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::string md = slurp(dir.file("bench.md"));
  EXPECT_NE(md.find("## Summary"), std::string::npos);
  EXPECT_NE(md.find("## paper"), std::string::npos);
  EXPECT_NE(md.find("## vehicle_lateral"), std::string::npos);
  EXPECT_EQ(md.find("## dc_motor"), std::string::npos);
  EXPECT_NE(md.find("(img/bench_paper.png)"), std::string::npos);  // relative to the Markdown
  EXPECT_NE(md.find("| slow_sine | 0.2 | R-UIO | "), std::string::npos);
  EXPECT_NE(md.find("| slow_sine | 0.2 | GDM | "), std::string::npos);
  EXPECT_NE(md.find("transient ‖e‖₂: C-UIO / R-UIO / sampled C-UIO / sampled R-UIO / augmented KF / GDM"),
            std::string::npos);
  EXPECT_NE(md.find("| slow_sine | 0.2 | sampled R-UIO | "), std::string::npos);  // the suite has the discrete designs
  EXPECT_NE(md.find("Sampled R-UIO: noise-free transient"), std::string::npos);
  expectPng(dir.file("img/bench_paper.png"), 10000);
  expectPng(dir.file("img/bench_vehicle_lateral.png"), 10000);
  const std::string csv = slurp(dir.file("bench_data/cells.csv"));
  EXPECT_EQ(csv.rfind("plant,signal,noise_sigma,estimator,transient_l2,", 0), 0u) << csv.substr(0, 80);
  EXPECT_NE(csv.find("vehicle_lateral,fast_sine,0.2,R-UIO,"), std::string::npos);

  // A script that fails is a warning: the Markdown says why, the exit code stays 0.
  TempDir other;
  reset_uio::test::write(other.file("broken.py"), "raise SystemExit('broken on purpose')\n");
  const ScopedEnv broken("RUIO_PLOT_BENCHMARK", other.file("broken.py").c_str());
  const ToolRun b = ruio("benchmark '" + kSuite + "' --quick --plants=paper --quiet --report='" +
                             other.file("b.md") + "'",
                         other);
  EXPECT_EQ(b.code, 0) << b.err;
  EXPECT_NE(b.err.find("warning: benchmark pictures missing"), std::string::npos) << b.err;
  EXPECT_NE(slurp(other.file("b.md")).find("*No picture:"), std::string::npos);
}

TEST(CliBenchmark, BadFlagsAndFiles) {
  TempDir dir;
  ToolRun r = ruio("benchmark '" + kSuite + "' --quick --plants=nope", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--plants: no plant 'nope'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paper, dc_motor, vehicle_lateral"), std::string::npos) << r.err;
  r = ruio("benchmark '" + kSuite + "' --trials=0", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--trials"), std::string::npos) << r.err;
  r = ruio("benchmark '" + kSuite + "' --quick --no-pictures", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--no-pictures needs --report"), std::string::npos) << r.err;
  r = ruio("benchmark '" + kSuite + "' --quick --bogus", dir);
  EXPECT_EQ(r.code, 2);
  r = ruio("benchmark", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("BENCHMARK.yaml"), std::string::npos) << r.err;
  r = ruio("benchmark '" + dir.file("missing.yaml") + "'", dir);
  EXPECT_EQ(r.code, 4);
  reset_uio::test::write(dir.file("bad.yaml"), "trials: 1\nnoise_sigmas: [0, -1]\nplants: []\n");
  r = ruio("benchmark '" + dir.file("bad.yaml") + "'", dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("noise_sigmas"), std::string::npos) << r.err;
  r = ruio("benchmark '" + kSuite + "' --quick --quiet --report='" + dir.file("no/such/dir/b.md") + "'", dir);
  EXPECT_EQ(r.code, 4) << r.err;
}
