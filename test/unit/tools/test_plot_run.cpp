// scripts/plot_run.py on a real run (the CSV of `ruio_design simulate --csv`): the four
// figures exist and are non-trivial PNGs, and the summary it prints/parses has the run's
// numbers; a bag without the node's topics is refused with a clear message.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "paper_fixture.h"

namespace fs = std::filesystem;

namespace {

struct Output {
  int code;
  std::string text;
};

Output run(const std::string& cmd) {
  Output out{0, ""};
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) out.text += buf;
  const int status = pclose(pipe);
  out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;  // a signal is no exit code
  return out;
}

const std::string kPlot = "/usr/bin/python3 " + reset_uio::test::sourcePath("scripts/plot_run.py");

class PlotRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ruio_plot_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(PlotRun, WritesFiguresAndSummaryFromSimulateCsv) {
  const fs::path csv = dir_ / "run.csv", json = dir_ / "summary.json";
  const std::string observer = reset_uio::test::sourcePath("config/paper_example_observer.yaml");
  ASSERT_EQ(run(std::string(RUIO_DESIGN_EXE) + " simulate " + observer +
                " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10 --xhat0=0,0,0 --csv=" + csv.string())
                .code, 0);
  std::string header;
  std::getline(std::ifstream(csv), header);  // the CSV convention (doc/design.md "CSV files"), 1-based
  EXPECT_EQ(header.rfind("t,x_1,x_2,x_3,x_hat_1,x_hat_2,x_hat_3,x_hat_baseline_1,", 0), 0u) << header;
  EXPECT_NE(header.find(",e_3,V_1,V_2,s_1,s_2,e_v1_1,"), std::string::npos) << header;
  EXPECT_NE(header.find(",e_v2_3,x_lower_1,"), std::string::npos) << header;
  EXPECT_NE(header.find(",x_upper_baseline_3,residual_1,residual_2"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - 11), ",residual_2") << header;
  const reset_uio::Matrix C = reset_uio::test::paperObserver().plant.C;
  {  // the certified intervals hold the plant's x in every row (exact path, x(0) in the box)
    std::ifstream rows(csv);
    std::string line;
    std::getline(rows, line);
    int checked = 0;
    while (std::getline(rows, line)) {
      std::vector<double> v;
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
      ASSERT_EQ(v.size(), 37u);
      const reset_uio::Vector e = Eigen::Map<const reset_uio::Vector>(v.data() + 10, 3);
      const reset_uio::Vector r = Eigen::Map<const reset_uio::Vector>(v.data() + 35, 2);
      EXPECT_LT((r + C * e).norm(), 1e-9 * (1.0 + e.norm()));  // r = y - C x̂ = -C e
      for (int i = 0; i < 3; ++i) {  // x_i at 1 + i; x_lower_i at 23 + i, x_upper_i 26 + i, baseline 29, 32
        EXPECT_LE(v[23 + i], v[1 + i] + 1e-9);
        EXPECT_GE(v[26 + i], v[1 + i] - 1e-9);
        EXPECT_LE(v[29 + i], v[1 + i] + 1e-9);
        EXPECT_GE(v[32 + i], v[1 + i] - 1e-9);
      }
      ++checked;
    }
    EXPECT_GT(checked, 2000);
  }
  const Output out = run(kPlot + " " + csv.string() + " -o " + (dir_ / "fig").string() +
                         " --observer " + observer + " --summary-json " + json.string());
  ASSERT_EQ(out.code, 0) << out.text;
  for (const char* name : {"states_errors.png", "error_plane.png", "lyapunov.png", "rse.png"}) {
    const fs::path png = dir_ / "fig" / name;
    ASSERT_TRUE(fs::exists(png)) << name;
    EXPECT_GT(fs::file_size(png), 20000u) << name << " looks empty";
    std::ifstream file(png, std::ios::binary);
    char sig[8];
    file.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << name;
  }
  EXPECT_NE(out.text.find("||e||_2"), std::string::npos);
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(json));
  // Sampled at dt = 0.01, the trapezoid ‖e‖₂ agrees with the exact one to 0.5 %.
  EXPECT_NEAR(s["baseline"]["l2_norm"].get<double>(), 8.1957, 0.04);
  EXPECT_NEAR(s["reset"]["l2_norm"].get<double>(), 5.1926, 0.03);
  EXPECT_EQ(s["reset"]["reset_count"].get<int>(), 7);
  EXPECT_NEAR(s["resets"][0]["t"].get<double>(), 0.2354, 1e-3);
  EXPECT_GT(s["l2_norm_improvement_percent"].get<double>(), 30.0);
}

TEST_F(PlotRun, DrawsAndSummarisesTheKalmanBaselinesOfASampledRun) {
  // `simulate --sample-rate` writes the Kalman columns (doc/kalman.md); plot_run draws them
  // and its trapezoid ||e||2 of each filter is simulate's (the same samples).
  const fs::path csv = dir_ / "sampled.csv", json = dir_ / "summary.json";
  const std::string observer = reset_uio::test::sourcePath("config/paper_example_observer.yaml");
  const Output sim = run(std::string(RUIO_DESIGN_EXE) + " simulate " + observer +
                         " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10 --t-end=5"
                         " --sample-rate=100 --noise-sigma=0.05 --json --csv=" + csv.string());
  ASSERT_EQ(sim.code, 0) << sim.text;
  const nlohmann::json r = nlohmann::json::parse(sim.text.substr(sim.text.find('{')));
  std::string header;
  std::getline(std::ifstream(csv), header);
  EXPECT_NE(header.find(",x_hat_kf_1,x_hat_kf_2,x_hat_kf_3,x_hat_gdm_1,x_hat_gdm_2,x_hat_gdm_3,v_hat_gdm_1"),
            std::string::npos) << header;
  // the fault-diagnosis outputs of the node (diagnosis_outputs.h), drawn in fdi.png
  EXPECT_NE(header.find(",v_1,v_hat_1,residual_1,residual_2,residual_threshold,fault"), std::string::npos) << header;
  const Output out = run(kPlot + " " + csv.string() + " -o " + (dir_ / "fig").string() +
                         " --summary-json " + json.string());
  ASSERT_EQ(out.code, 0) << out.text;
  EXPECT_NE(out.text.find("Gillijns-De Moor"), std::string::npos) << out.text;
  EXPECT_TRUE(fs::exists(dir_ / "fig" / "fdi.png")) << out.text;
  EXPECT_GT(fs::file_size(dir_ / "fig" / "fdi.png"), 20000u);
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(json));
  for (const auto& [mine, theirs] : {std::pair{"kalman", "augmented"}, std::pair{"gdm", "gdm"}}) {
    const double l2 = r["kalman"][theirs]["l2_norm"].get<double>();
    EXPECT_NEAR(s[mine]["l2_norm"].get<double>(), l2, 1e-6 * l2) << mine;
  }
}

TEST_F(PlotRun, RefusesBagWithoutTheNodeTopics) {
  const fs::path bag = dir_ / "empty.bag";
  ASSERT_EQ(run("/usr/bin/python3 -c \"import rosbag; rosbag.Bag('" + bag.string() + "', 'w').close()\"").code, 0);
  const Output out = run(kPlot + " " + bag.string() + " -o " + (dir_ / "fig").string());
  EXPECT_EQ(out.code, 2);
  EXPECT_NE(out.text.find("lacks the topics"), std::string::npos) << out.text;
  const Output missing = run(kPlot + " /nonexistent.csv -o " + dir_.string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.text.find("does not exist"), std::string::npos);
}
