// ruio_design design --report: the pictures, the data they are drawn from, and the ways
// drawing can fail without losing the report or the observer (src/tools/design_report.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "paper_fixture.h"
#include "reset_uio/core/io/config_io.h"

namespace {

using reset_uio::test::expectPng;
using reset_uio::test::pythonWithMatplotlib;
using reset_uio::test::ScopedEnv;
using reset_uio::test::slurp;
using reset_uio::test::smallGridPlant;
using reset_uio::test::TempDir;
using reset_uio::test::ToolRun;
using Table = std::vector<std::vector<std::string>>;

ToolRun ruio(const std::string& args, const TempDir& dir) {
  return reset_uio::test::runDesignTool(args, dir.path());
}

// The rows of a CSV file, header first, as text fields.
Table readCsv(const std::string& path) {
  Table rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

size_t column(const Table& t, const std::string& name) {
  for (size_t i = 0; i < t.at(0).size(); ++i)
    if (t[0][i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// λ_f = 5.1 is infeasible (beyond 2.1 the best margin is ≈ 0, doc/design_tool.md) and
// (1.1, 0.6, 1) is feasible with F definite: all three kinds of cell on the map.
const char* kGrid = "{lambda_f: [1.1, 5.1], lambda_j: [0.6, 0.8], tau_j: [1, 2]}";
constexpr int kTrials = 20;

}  // namespace

TEST(DesignReport, PicturesDataAndLinks) {
  const std::string python = pythonWithMatplotlib();
  if (python.empty()) GTEST_SKIP() << "no python3 with matplotlib and numpy (python3-matplotlib)";
  const ScopedEnv use_python("RUIO_PYTHON", python.c_str());
  const ScopedEnv default_script("RUIO_PLOT_DESIGN", nullptr);
  TempDir dir;
  const std::string plant = smallGridPlant(dir, kGrid);
  const ToolRun r = ruio("design '" + plant + "' -o '" + dir.file("obs.yaml") + "' --report='" +
                             dir.file("design.md") + "' --trials=" + std::to_string(kTrials) + " --json --quiet",
                         dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("pictures"), std::string::npos) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  for (const char* kind : {"map", "mc", "run"}) expectPng(dir.file(std::string("design_") + kind + ".png"), 10000);

  // The Markdown links the three, relative to itself, the map before the table.
  const std::string md = slurp(dir.file("design.md"));
  const size_t map = md.find("](design_map.png)"), table = md.find("| # | lambda_f");
  ASSERT_NE(map, std::string::npos) << md;
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(map, table);
  EXPECT_NE(md.find("](design_mc.png)"), std::string::npos);
  EXPECT_NE(md.find("](design_run.png)"), std::string::npos);
  EXPECT_EQ(md.find("No pictures"), std::string::npos);
  EXPECT_NE(md.find("this report's defaults"), std::string::npos);  // the plant has no sample_rate
  // what the residual can see (fault_sensitivity.h): the paper plant's three directions
  EXPECT_NE(md.find("| u_1 | (0, 0) | 0 | transient only |"), std::string::npos) << md;
  EXPECT_NE(md.find("| y_1 | (-0.077, -0.67) | 0.674 | persistent |"), std::string::npos) << md;

  // grid.csv: one row per grid point; feasible / F indefinite as the JSON says.
  const Table grid = readCsv(dir.file("design_data/grid.csv"));
  ASSERT_EQ(grid.size(), json["grid_points"].get<size_t>() + 1);
  ASSERT_EQ(grid.size(), 9u);
  size_t json_indefinite = 0;
  for (const auto& c : json["feasible"]) json_indefinite += c["f_indefinite"].get<bool>();
  const size_t feasible = column(grid, "feasible"), indef = column(grid, "f_indefinite"),
               rank = column(grid, "rank"), chosen = column(grid, "chosen"),
               both = column(grid, "both_improved_share");
  size_t n_feasible = 0, n_indefinite = 0, n_chosen = 0;
  std::vector<std::pair<int, double>> ranked;  // (rank, both-improved share)
  for (size_t k = 1; k < grid.size(); ++k) {
    ASSERT_EQ(grid[k].size(), grid[0].size()) << "row " << k;
    n_feasible += grid[k][feasible] == "1";
    n_indefinite += grid[k][indef] == "1";
    EXPECT_EQ(grid[k][rank].empty(), grid[k][indef] != "1") << "row " << k;  // ranked = F indefinite
    if (!grid[k][rank].empty()) ranked.emplace_back(std::stoi(grid[k][rank]), std::stod(grid[k][both]));
    if (grid[k][chosen] == "1") {
      ++n_chosen;
      EXPECT_EQ(grid[k][rank], "1");
      EXPECT_DOUBLE_EQ(std::stod(grid[k][0]), json["chosen"]["lambda_f"].get<double>());
      EXPECT_DOUBLE_EQ(std::stod(grid[k][1]), json["chosen"]["lambda_j"].get<double>());
      EXPECT_DOUBLE_EQ(std::stod(grid[k][2]), json["chosen"]["tau_j"].get<double>());
    }
  }
  EXPECT_EQ(n_feasible, json["feasible"].size());
  EXPECT_EQ(n_indefinite, json_indefinite);
  EXPECT_EQ(n_chosen, 1u);
  EXPECT_GT(n_feasible, n_indefinite);  // the F-definite cell is there
  EXPECT_LT(n_feasible, 8u);            // and infeasible ones
  // Ranks 1..k, the criterion "both" non-increasing along them.
  std::sort(ranked.begin(), ranked.end());
  for (size_t k = 0; k < ranked.size(); ++k) {
    EXPECT_EQ(ranked[k].first, static_cast<int>(k + 1));
    if (k > 0) {
      EXPECT_LE(ranked[k].second, ranked[k - 1].second);
    }
  }

  // mc_runs.csv: the chosen point's trials; the JSON summary recomputed from them.
  const Table runs = readCsv(dir.file("design_data/mc_runs.csv"));
  ASSERT_EQ(runs.size(), static_cast<size_t>(kTrials) + 1);
  const size_t l2 = column(runs, "l2_improvement"), ts = column(runs, "ts_improvement"),
               rms = column(runs, "steady_rms_reset");
  double avg_l2 = 0.0, both_share = 0.0;
  for (size_t k = 1; k < runs.size(); ++k) {
    const double dl2 = std::stod(runs[k][l2]), dts = std::stod(runs[k][ts]);
    avg_l2 += dl2 / kTrials;
    both_share += (dl2 > 1.0 && dts > 1.0) * 100.0 / kTrials;
    EXPECT_EQ(runs[k][rms], "nan");  // the exact path has no steady RMS
  }
  const auto& mc = json["chosen"]["monte_carlo"];
  EXPECT_NEAR(avg_l2, mc["avg_l2_improvement"].get<double>(), 1e-8);
  EXPECT_NEAR(both_share, mc["both_improved_share"].get<double>(), 1e-9);

  // run.csv: simulate --csv's columns, 100 Hz over the Monte Carlo's 20 s, from the upper corner.
  const Table run = readCsv(dir.file("design_data/run.csv"));
  ASSERT_GE(run.size(), 2u);
  EXPECT_EQ(run[0][0], "t");
  EXPECT_EQ(run[0][1], "x_1");
  EXPECT_EQ(run[0][column(run, "x_hat_baseline_1")], "x_hat_baseline_1");
  EXPECT_EQ(run.size(), 2001u + 1u);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_DOUBLE_EQ(std::stod(run[1][column(run, "x_" + std::to_string(i))]), 20.0);
    EXPECT_DOUBLE_EQ(std::stod(run[1][column(run, "x_hat_" + std::to_string(i))]), 0.0);
  }
  EXPECT_NEAR(std::stod(run.back()[0]), 20.0, 1e-9);
  const auto summary = nlohmann::json::parse(slurp(dir.file("design_data/summary.json")));
  EXPECT_TRUE(summary["run"]["defaulted"].get<bool>());
  EXPECT_DOUBLE_EQ(summary["run"]["sample_rate"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(summary["run"]["noise_sigma"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(summary["run"]["v_floor"].get<double>(), 0.0);  // no noise, no floor
  EXPECT_EQ(summary["run"]["reset_times"].size(), summary["run"]["resets"].get<size_t>());
}

TEST(DesignReport, FailedPicturesAreAWarning) {
  const std::string python = pythonWithMatplotlib();
  const ScopedEnv use_python("RUIO_PYTHON", python.empty() ? "python3" : python.c_str());
  TempDir dir;
  const std::string plant = smallGridPlant(dir, "{lambda_f: [1.1], lambda_j: [0.8], tau_j: [2]}");
  reset_uio::test::write(dir.file("fail.py"),
                         "import sys\nsys.stderr.write('deliberate failure of the test script\\n')\nsys.exit(3)\n");
  const std::string args = "design '" + plant + "' -o '" + dir.file("obs.yaml") + "' --report='" +
                           dir.file("design.md") + "' --trials=5 --quiet";
  const auto expectReportKept = [&](const ToolRun& r, const std::string& cause) {
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: report pictures missing"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(cause), std::string::npos) << r.err;
    const std::string md = slurp(dir.file("design.md"));
    EXPECT_NE(md.find("No pictures"), std::string::npos) << md;
    EXPECT_NE(md.find(cause), std::string::npos) << md;
    EXPECT_EQ(md.find("](design_map.png)"), std::string::npos);
    EXPECT_NE(md.find("| # | lambda_f"), std::string::npos);
    EXPECT_NO_THROW(reset_uio::loadObserverConfig(dir.file("obs.yaml")));
    EXPECT_FALSE(std::ifstream(dir.file("design_map.png")).good());
    EXPECT_TRUE(std::ifstream(dir.file("design_data/grid.csv")).good());
  };
  {
    const ScopedEnv script("RUIO_PLOT_DESIGN", dir.file("fail.py").c_str());
    const ToolRun r = ruio(args, dir);
    expectReportKept(r, "deliberate failure of the test script");
    EXPECT_NE(r.err.find("(exit 3)"), std::string::npos) << r.err;
  }
  {
    const ScopedEnv script("RUIO_PLOT_DESIGN", dir.file("missing.py").c_str());
    expectReportKept(ruio(args, dir), "missing.py (no such file)");
  }
  {
    const ScopedEnv no_python("RUIO_PYTHON", dir.file("no_python3").c_str());
    const ScopedEnv script("RUIO_PLOT_DESIGN", dir.file("fail.py").c_str());
    expectReportKept(ruio(args, dir), "cannot run " + dir.file("no_python3"));
  }
  // A report in a folder that does not exist is still an I/O error (exit 4), found before the
  // design runs: nothing is written (all or nothing).
  const ToolRun r = ruio("design '" + plant + "' -o '" + dir.file("obs2.yaml") + "' --report='" +
                             dir.file("nowhere/design.md") + "' --trials=5 --quiet",
                         dir);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_FALSE(std::ifstream(dir.file("obs2.yaml")).good());
}
