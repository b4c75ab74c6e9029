// Table tble-ISE: x(0) = (-5, -5, 10), x2 ∈ [-5, 5], x̂(0) = 0, ε = 0.005, t_end = 20.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "paper_fixture.h"
#include "reset_uio/core/simulation/simulator.h"

using namespace reset_uio;

namespace {

SimulationResult run(int law, double dt = 1e-2) {
  SimulationOptions o;
  o.x0 = (Vector(3) << -5, -5, 10).finished();
  o.box_lower = (Vector(3) << -5, -5, 10).finished();
  o.box_upper = (Vector(3) << -5, 5, 10).finished();
  o.supervisor.law = resetLawFromInt(law);
  o.supervisor.epsilon = 0.005;
  o.t_end = 20.0;
  o.dt = dt;
  o.record = false;
  return simulate(test::paperObserver(), o);
}

}  // namespace

TEST(PaperScenario, ConventionalUioMatchesTable) {
  const SimulationResult r = run(1);
  EXPECT_NEAR(r.baseline.l2_norm, 8.1944, 8.1944 * 0.002);
  EXPECT_NEAR(r.baseline.settling_time, 6.715, 6.715 * 0.01);
}

TEST(PaperScenario, FirstResetTimesOfTheFourLaws) {
  const double paper[] = {0.236, 0.182, 0.193, 0.148};
  // the paper gives 3 decimals; ours are within 0.6 ms of them (README's "to 1 ms")
  for (int law = 1; law <= 4; ++law) EXPECT_NEAR(run(law).firstResetTime(), paper[law - 1], 0.001) << "law " << law;
}

TEST(PaperScenario, L2NormsOfLaws1And4) {
  // ours -0.13 % and +0.01 % off the paper's (README's "to 0.13 %"): asserted to 0.2 %
  EXPECT_NEAR(run(1).reset.l2_norm, 5.1992, 5.1992 * 0.002);
  EXPECT_NEAR(run(4).reset.l2_norm, 4.3270, 4.3270 * 0.002);
  for (int law = 1; law <= 4; ++law) {
    const SimulationResult r = run(law);
    EXPECT_LT(r.reset.l2_norm, r.baseline.l2_norm) << "law " << law;
    EXPECT_LT(r.reset.settling_time, r.baseline.settling_time) << "law " << law;
  }
}

TEST(PaperScenario, ResultsDoNotDependOnTheStep) {
  for (int law = 1; law <= 4; ++law) {
    const SimulationResult a = run(law, 1e-2), b = run(law, 1e-3);
    EXPECT_NEAR(a.reset.l2_norm, b.reset.l2_norm, 1e-4) << "law " << law;
    EXPECT_NEAR(a.reset.settling_time, b.reset.settling_time, 1e-4) << "law " << law;
    ASSERT_EQ(a.resets.size(), b.resets.size()) << "law " << law;
    for (size_t k = 0; k < a.resets.size(); ++k) EXPECT_NEAR(a.resets[k].t, b.resets[k].t, 1e-4);
  }
}

TEST(PaperScenario, EveryResetLowersEveryVertexLyapunovValue) {
  const SimulationResult r = run(1);
  ASSERT_GE(r.resets.size(), 1u);
  for (const ResetRecord& rec : r.resets) {
    EXPECT_TRUE((rec.V_after.array() < rec.V_before.array()).all()) << "reset " << rec.index;
    EXPECT_TRUE((rec.V_before.array() <= (1 - 0.005) * rec.V_tau.array() + 1e-9).all());  // (lyap-trm2)
  }
}

TEST(PaperScenario, TrueErrorStaysInVertexHull) {
  // x2(0) = 0 lies mid-box: its error is the midpoint of the two vertex errors for all t.
  SimulationOptions o;
  o.x0 = (Vector(3) << -5, 0, 10).finished();
  o.box_lower = (Vector(3) << -5, -5, 10).finished();
  o.box_upper = (Vector(3) << -5, 5, 10).finished();
  o.t_end = 6.0;
  const ObserverConfig cfg = test::paperObserver();
  const SimulationResult r = simulate(cfg, o);
  ASSERT_GE(r.resets.size(), 1u);
  // V of the midpoint ≤ max vertex V (convexity), checked along the recorded trajectory.
  for (size_t k = 0; k < r.trajectory.t.size(); ++k) {
    const Vector& e = r.trajectory.e[k];
    EXPECT_LE(e.dot(cfg.reset.P * e), r.trajectory.V[k].maxCoeff() * (1 + 1e-9) + 1e-9);
  }
}

TEST(SimulateCli, JsonShapeAndExitCodes) {
  const std::string cmd = std::string(RUIO_DESIGN_EXE) + " simulate " +
                          test::sourcePath("config/paper_example_observer.yaml") +
                          " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10 --law=4 --json";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe.get())) out += buf;
  for (const char* key : {"\"baseline\"", "\"l2_norm\"", "\"first_reset_time\"", "\"reset_times\"",
                          "\"reset_count\"", "\"settling_time\"", "\"epsilon\""})
    EXPECT_NE(out.find(key), std::string::npos) << key;
  const auto code = [](const std::string& args) {
    const int status = std::system((std::string(RUIO_DESIGN_EXE) + " " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;  // a signal is no exit code
  };
  const std::string obs = test::sourcePath("config/paper_example_observer.yaml");
  EXPECT_EQ(code("simulate " + obs + " --x0=1,2 --box-lower=0,0,0 --box-upper=1,1,1"), 2);
  EXPECT_EQ(code("simulate /nonexistent.yaml --x0=1,2,3 --box-lower=0,0,0 --box-upper=1,1,1"), 4);  // I/O
  EXPECT_EQ(code("simulate " + obs + " --x0=1,x,2 --box-lower=0,0,0 --box-upper=1,1,1"), 2);
  EXPECT_EQ(code("simulate " + obs + " --bogus"), 2);
  EXPECT_EQ(code("simulate"), 2);
  EXPECT_EQ(code("cuio " + test::sourcePath("config/paper_example_plant.yaml")), 0);
  EXPECT_EQ(code("cuio /nonexistent.yaml"), 4);
  // A core option's error is reported under the flag that set it (exit 2), a file error is 4.
  const std::string box = " --x0=1,2,3 --box-lower=0,0,0 --box-upper=1,1,1";
  EXPECT_EQ(code("simulate " + obs + box + " --t-end=-1"), 2);
  EXPECT_EQ(code("simulate " + obs + box + " --dt=0"), 2);
  EXPECT_EQ(code("simulate " + obs + box + " --epsilon=1.5"), 2);
  EXPECT_EQ(code("simulate " + obs + box + " --law=7"), 2);
  EXPECT_EQ(code("simulate " + obs + box + " --csv=/nonexistent-dir/run.csv"), 4);
  EXPECT_EQ(code("replay " + obs + " --samples=/nonexistent.csv --box-lower=0,0,0 --box-upper=1,1,1"), 4);
  EXPECT_EQ(code("evaluate " + obs + " --trials=0"), 2);
  EXPECT_EQ(code("evaluate " + obs + " --half-width=-1"), 2);
  EXPECT_EQ(code("design " + test::sourcePath("config/paper_example_plant.yaml") + " -o /tmp/x.yaml --criterion=best"), 2);
  EXPECT_EQ(code("simulate --help"), 0);
}
