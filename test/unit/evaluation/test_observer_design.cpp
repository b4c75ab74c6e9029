// designObserver (observer_design.h), the pipeline of `ruio_design design`, called directly
// on the paper plant over a small grid, against an independent run of its stages: every
// grid point solved alone (solveTheorem1), each feasible point with F indefinite ranked by
// its own Monte Carlo, the best picked with ranksBetter. Also the stage callbacks, the
// notes written to observer.yaml, and the infeasible-grid errors.
#include <gtest/gtest.h>

#include <cstdlib>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/evaluation/observer_design.h"
#include "reset_uio/core/observer/reset_observer.h"
#include "reset_uio/core/design/uio_design.h"

using namespace reset_uio;

namespace {

// 16 points by default; `small` keeps 4 (for the second criterion: the run under ASan is long).
DesignOptions smallPaperDesign(RankCriterion criterion, bool small = false) {
  DesignOptions o = parseDesignOptions(loadYamlFile(test::sourcePath("config/paper_example_plant.yaml")),
                                       test::paperPlant().sys.C);
  o.lmi.grid.lambda_f = {0.1, 1.1, 2.1, 6.1};  // 6.1: beyond the feasible range (doc/design_tool.md)
  o.lmi.grid.lambda_j = {0.5, 1.0};
  o.lmi.grid.tau_j = {1.0, 5.0};
  if (small) {
    o.lmi.grid.lambda_f = {0.1, 1.1};
    o.lmi.grid.lambda_j = {1.0};
  }
  o.lmi.options.jobs = 2;
  o.monte_carlo.trials = 20;
  o.monte_carlo.jobs = 2;
  o.criterion = criterion;
  return o;
}

struct Stages {
  size_t grid_calls = 0, grid_done_calls = 0, ranking_calls = 0, last_total = 0;
  bool ranking_before_grid_done = false;
  DesignProgress progress() {
    DesignProgress p;
    p.grid = [this](size_t, size_t total) { ++grid_calls, last_total = total; };
    p.grid_done = [this](const DesignResult&) { ++grid_done_calls; };
    p.ranking = [this](size_t, size_t) {
      ranking_before_grid_done = ranking_before_grid_done || grid_done_calls == 0;
      ++ranking_calls;
    };
    return p;
  }
};

void expectSameMatrix(const Matrix& a, const Matrix& b, const char* what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0) << what;  // the same SDP: bit-identical
}

}  // namespace

TEST(ObserverDesign, PaperPlantSmallGridAgreesWithItsStagesRunAlone) {
  for (RankCriterion criterion : {RankCriterion::kBoth, RankCriterion::kAvgL2}) {
    const PlantConfig plant = test::paperPlant();
    const bool small = criterion != RankCriterion::kBoth;
    const DesignOptions o = smallPaperDesign(criterion, small);
    const size_t points = small ? 4u : 16u;
    Stages stages;
    const DesignResult r = designObserver(plant, o, stages.progress());

    // The independent run: the C-UIO, each point alone, each ranked alone.
    const CuioDesign cuio = designCuio(plant.sys, plant.Y, plant.gain);
    expectSameMatrix(r.cuio.N, cuio.N, "N");
    const Theorem1Data data{cuio.N, cuio.M, cuio.E, plant.sys.C};
    std::vector<LmiSolution> feasible;
    double best_t = -1e300;
    const std::vector<LmiGridPoint> grid = o.lmi.grid.points();
    ASSERT_EQ(r.grid.size(), grid.size());  // every point's verdict, in grid order (the report's map)
    for (size_t k = 0; k < grid.size(); ++k) {
      const LmiSolution s = solveTheorem1(data, grid[k], o.lmi.options);
      best_t = std::max(best_t, s.t);
      if (s.feasible) feasible.push_back(s);
      EXPECT_EQ(r.grid[k].point.lambda_f, s.point.lambda_f);
      EXPECT_EQ(r.grid[k].point.tau_j, s.point.tau_j);
      EXPECT_EQ(r.grid[k].feasible, s.feasible) << k;
      EXPECT_EQ(r.grid[k].f_indefinite, s.feasible && s.f_indefinite) << k;
      if (!r.grid[k].implied) {
        EXPECT_EQ(r.grid[k].t, s.t) << k;
      }
    }
    EXPECT_EQ(r.grid_points, points);
    // λ_f = 6.1 fails (implied by its chain in the pipeline: t is then the failed bound).
    ASSERT_EQ(r.feasible.size(), feasible.size());
    ASSERT_GE(feasible.size(), points / 2);  // every point with λ_f ≤ 1.1 is feasible (test_lmi_design)
    size_t chosen = feasible.size(), indefinite = 0;
    std::vector<MonteCarloSummary> ranks(feasible.size());
    std::vector<std::vector<RunComparison>> runs(feasible.size());
    for (size_t i = 0; i < feasible.size(); ++i) {
      const DesignCandidate& c = r.feasible[i];
      EXPECT_EQ(c.lmi.point.lambda_f, feasible[i].point.lambda_f);
      EXPECT_EQ(c.lmi.point.lambda_j, feasible[i].point.lambda_j);
      EXPECT_EQ(c.lmi.point.tau_j, feasible[i].point.tau_j);
      EXPECT_EQ(c.lmi.t, feasible[i].t);
      expectSameMatrix(c.lmi.P, feasible[i].P, "P");
      // Ranked: F indefinite and LMI-stab3 acceptable (what check accepts).
      const bool rankable = feasible[i].f_indefinite && feasible[i].stab3.acceptable();
      EXPECT_EQ(c.ranked, rankable);
      indefinite += feasible[i].f_indefinite;
      if (!rankable) continue;
      ObserverConfig cfg;
      cfg.plant = plant.sys;
      cfg.cuio = cuio;
      cfg.reset = {feasible[i].P, feasible[i].F, feasible[i].A_R, feasible[i].point.lambda_f,
                   feasible[i].point.lambda_j, feasible[i].point.tau_j, feasible[i].t};
      cfg.H = jumpMatrixH(feasible[i].A_R, cuio.M);  // (error-dynamic)
      ranks[i] = runMonteCarlo(cfg, o.monte_carlo, {}, &runs[i]);
      EXPECT_EQ(c.mc.avg_l2_improvement, ranks[i].avg_l2_improvement);
      EXPECT_EQ(c.mc.both_improved_share, ranks[i].both_improved_share);
      if (chosen == feasible.size() || ranksBetter(ranks[i], ranks[chosen], criterion)) chosen = i;
    }
    EXPECT_GE(r.best_margin, best_t - 1e-12);
    EXPECT_EQ(r.indefinite, indefinite);
    ASSERT_GT(indefinite, 0u);
    EXPECT_EQ(r.chosen, chosen);
    // The chosen point's trials are kept from the ranking: the very runs of its summary.
    ASSERT_EQ(r.chosen_runs.size(), static_cast<size_t>(o.monte_carlo.trials));
    for (size_t k = 0; k < r.chosen_runs.size(); ++k) {
      EXPECT_EQ(r.chosen_runs[k].reset.l2_norm, runs[chosen][k].reset.l2_norm) << k;
      EXPECT_EQ(r.chosen_runs[k].baseline.settling_time, runs[chosen][k].baseline.settling_time) << k;
      EXPECT_EQ(r.chosen_runs[k].resets, runs[chosen][k].resets) << k;
    }

    // The observer is the chosen solution, H from A_R and M, and it validates.
    const ObserverConfig& out = r.observer;
    expectSameMatrix(out.reset.P, feasible[chosen].P, "chosen P");
    expectSameMatrix(out.reset.A_R, feasible[chosen].A_R, "chosen A_R");
    expectSameMatrix(out.H, jumpMatrixH(out.reset.A_R, out.cuio.M), "H");
    EXPECT_EQ(out.reset.lambda_f, feasible[chosen].point.lambda_f);
    EXPECT_EQ(out.reset.margin, feasible[chosen].t);
    EXPECT_NO_THROW(out.validate());
    for (const char* key : {"feasible_points", "lmi_margins", "lmi_objective", "lmi_stab3", "sector_share",
                            "ranking", "monte_carlo"})
      EXPECT_EQ(out.notes.count(key), 1u) << key;
    EXPECT_EQ(out.notes.at("lmi_objective"), "max_margin");
    EXPECT_NE(out.notes.at("ranking").find("criterion " + toString(criterion)), std::string::npos);
    EXPECT_NE(out.notes.at("feasible_points").find(" of " + std::to_string(points) + " ("), std::string::npos);

    // Stages: the grid first (total = 16), its summary once, then one call per ranked point.
    EXPECT_GT(stages.grid_calls, 0u);
    EXPECT_EQ(stages.last_total, points);
    EXPECT_EQ(stages.grid_done_calls, 1u);
    EXPECT_EQ(stages.ranking_calls, r.rankable);
    EXPECT_FALSE(stages.ranking_before_grid_done);
  }
}

TEST(ObserverDesign, InfeasibleGridIsAnErrorAfterTheGridWasReported) {
  const PlantConfig plant = test::paperPlant();
  DesignOptions o = smallPaperDesign(RankCriterion::kBoth);
  o.lmi.grid.lambda_f = {8.1, 9.1};  // beyond every feasible λ_f of the paper plant
  Stages stages;
  size_t feasible_seen = 99;
  DesignProgress p = stages.progress();
  p.grid_done = [&](const DesignResult& partial) { feasible_seen = partial.feasible.size(); };
  try {
    designObserver(plant, o, p);
    ADD_FAILURE() << "an infeasible grid gave a design";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInfeasible);
    EXPECT_EQ(e.field(), "lmi/grid");
    EXPECT_NE(std::string(e.what()).find("best margin"), std::string::npos) << e.what();
  }
  EXPECT_EQ(feasible_seen, 0u);
  EXPECT_EQ(stages.ranking_calls, 0u);
}

TEST(ObserverDesign, BadOptionsAreRefusedBeforeAnySolve) {
  const PlantConfig plant = test::paperPlant();
  DesignOptions o = smallPaperDesign(RankCriterion::kBoth);
  o.lmi.options.jobs = 0;
  try {
    designObserver(plant, o);
    ADD_FAILURE() << "jobs = 0 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "jobs");  // the option, not a command-line flag
  }
  o = smallPaperDesign(RankCriterion::kBoth);
  o.monte_carlo.trials = 0;
  try {
    designObserver(plant, o);
    ADD_FAILURE() << "trials = 0 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "monte_carlo/trials");
  }
}

// The noisy criteria, on summaries written by hand (the rule, not a Monte Carlo).
TEST(ObserverDesign, NoisyCriteriaRankByTheirRules) {
  auto summary = [](double transient_gain, double rms_reset, double resets_per_s) {
    MonteCarloSummary s;
    s.sampled = true;
    s.avg_transient_l2_improvement = transient_gain;
    s.avg_steady_rms_baseline = 0.1;
    s.avg_steady_rms_reset = rms_reset;
    s.resets_per_second = resets_per_s;
    return s;
  };
  const MonteCarloSummary quiet = summary(30.0, 0.1015, 0.5), loud = summary(60.0, 0.16, 600.0),
                          quieter_better = summary(40.0, 0.1019, 2.0), same_fewer = summary(40.0, 0.1019, 1.0);
  // steady_rms: within 1.02 x the C-UIO's RMS first, then the transient gain, then fewer resets/s.
  EXPECT_TRUE(ranksBetter(quiet, loud, RankCriterion::kSteadyRms));
  EXPECT_TRUE(ranksBetter(quieter_better, quiet, RankCriterion::kSteadyRms));
  EXPECT_TRUE(ranksBetter(same_fewer, quieter_better, RankCriterion::kSteadyRms));
  EXPECT_FALSE(ranksBetter(quieter_better, quieter_better, RankCriterion::kSteadyRms));
  // Both outside the tolerance: the lower ratio first.
  EXPECT_TRUE(ranksBetter(summary(0.0, 0.11, 1.0), summary(50.0, 0.12, 1.0), RankCriterion::kSteadyRms));
  // reset_rate: 60 - 600 W against 30 - 0.5 W: loud wins only when a reset/s costs < 0.05 %.
  EXPECT_TRUE(ranksBetter(quiet, loud, RankCriterion::kResetRate, 1.0));
  EXPECT_TRUE(ranksBetter(loud, quiet, RankCriterion::kResetRate, 0.04));
  EXPECT_FALSE(ranksBetter(loud, quiet, RankCriterion::kResetRate, 0.06));
  EXPECT_NEAR(summary(0, 0.102, 0).steadyRmsRatio(), 1.02, 1e-12);
  for (const char* name : {"steady_rms", "reset_rate"})
    EXPECT_EQ(toString(rankCriterionFromString(name)), name);
  // The default: steady_rms only with samples and declared noise, else the paper's rule.
  SamplingOptions sampling;
  EXPECT_EQ(defaultCriterion(sampling), RankCriterion::kBoth);
  sampling.sample_rate = 100.0;
  EXPECT_EQ(defaultCriterion(sampling), RankCriterion::kBoth);
  sampling.noise_sigma = 0.05;
  EXPECT_EQ(defaultCriterion(sampling), RankCriterion::kSteadyRms);
  // The reset_penalty note reads back exactly.
  EXPECT_EQ(formatRoundTrip(0.1), "0.1");
  EXPECT_EQ(formatRoundTrip(2.5e-300), "2.5e-300");
  EXPECT_EQ(std::strtod(formatRoundTrip(1.0 / 3.0).c_str(), nullptr), 1.0 / 3.0);
}

TEST(ObserverDesign, NoisyCriteriaNeedTheSampledMonteCarlo) {
  const PlantConfig plant = test::paperPlant();
  DesignOptions o = smallPaperDesign(RankCriterion::kSteadyRms);
  try {
    designObserver(plant, o);
    ADD_FAILURE() << "steady_rms accepted without a sample rate";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "criterion");
    EXPECT_NE(std::string(e.what()).find("sample_rate"), std::string::npos) << e.what();
  }
  o.monte_carlo.sampling.sample_rate = 100.0;
  o.reset_penalty = -1.0;
  try {
    designObserver(plant, o);
    ADD_FAILURE() << "a negative reset penalty accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "reset_penalty");
  }
}

// A plant file declaring its noise gets the noisy default criterion and a design whose
// choice follows the steady_rms rule, checked against the summaries of every ranked point.
TEST(ObserverDesign, DeclaredNoiseRanksBySteadyRmsThenTransientGain) {
  const YAML::Node paper = loadYamlFile(test::sourcePath("config/paper_example_plant.yaml"));
  YAML::Node root = YAML::Clone(paper);
  root["sample_rate"] = 100.0;
  root["noise_sigma"] = 0.05;
  const PlantConfig plant = parsePlantConfig(root);
  DesignOptions o = parseDesignOptions(root, plant.sys.C);
  EXPECT_EQ(o.criterion, RankCriterion::kSteadyRms);
  EXPECT_EQ(parseDesignOptions(paper, plant.sys.C).criterion, RankCriterion::kBoth);  // no noise: the paper's
  const DesignOptions small = smallPaperDesign(RankCriterion::kBoth, true);
  o.lmi = small.lmi;
  o.monte_carlo.trials = 4;
  o.monte_carlo.t_end = 12.0;
  o.monte_carlo.jobs = 2;
  const DesignResult r = designObserver(plant, o);
  ASSERT_GT(r.indefinite, 0u);
  // The rule by hand: among ranked points with ratio <= 1.02 the largest transient gain
  // (else the smallest ratio).
  size_t expected = r.feasible.size();
  auto better = [](const MonteCarloSummary& a, const MonteCarloSummary& b) {
    const bool qa = a.avg_steady_rms_reset <= 1.02 * a.avg_steady_rms_baseline;
    const bool qb = b.avg_steady_rms_reset <= 1.02 * b.avg_steady_rms_baseline;
    if (qa != qb) return qa;
    if (qa) return a.avg_transient_l2_improvement > b.avg_transient_l2_improvement;
    return a.avg_steady_rms_reset / a.avg_steady_rms_baseline < b.avg_steady_rms_reset / b.avg_steady_rms_baseline;
  };
  for (size_t i = 0; i < r.feasible.size(); ++i) {
    const DesignCandidate& c = r.feasible[i];
    if (!c.ranked) continue;
    EXPECT_TRUE(c.mc.sampled);
    EXPECT_GT(c.mc.avg_steady_rms_baseline, 0.0);
    EXPECT_NEAR(c.mc.resets_per_second, c.mc.avg_resets / 12.0, 1e-12);
    if (expected == r.feasible.size() || better(c.mc, r.feasible[expected].mc)) expected = i;
  }
  EXPECT_EQ(r.chosen, expected);
  EXPECT_EQ(r.observer.notes.count("monte_carlo_sampled"), 1u);
  // The sensor goes to the observer file's top level (the node's noise_sigma), and back.
  EXPECT_EQ(r.observer.noise_sigma, 0.05);
  EXPECT_EQ(r.observer.sample_rate, 100.0);
  const YAML::Node written = YAML::Load(observerConfigToYaml(r.observer));
  EXPECT_EQ(written["noise_sigma"].as<double>(), 0.05);
  EXPECT_EQ(parseObserverConfig(written).noise_sigma, 0.05);
  EXPECT_EQ(parseSamplingKeys(written).sample_rate, 100.0);
  EXPECT_NE(r.observer.notes.at("ranking").find("criterion steady_rms"), std::string::npos);
}

// The paper's printed point (1.1, 0.8, 1) alone, 5 trials, under an LMI objective.
DesignOptions paperPointDesign(LmiObjective objective) {
  DesignOptions o = smallPaperDesign(RankCriterion::kBoth, true);
  o.lmi.grid = {{1.1}, {0.8}, {1.0}};
  o.monte_carlo.trials = 5;
  o.lmi.options.objective = objective;
  return o;
}

// The objective (lmi_sdp.h) reaches the written observer and its notes.
TEST(ObserverDesign, ObjectiveIsAppliedAndRecorded) {
  const PlantConfig plant = test::paperPlant();
  const DesignOptions o = paperPointDesign(LmiObjective::kMaxSector);
  const DesignResult r = designObserver(plant, o);
  const LmiSolution& s = r.best().lmi;
  EXPECT_TRUE(s.objective_applied);
  EXPECT_EQ(r.observer.reset.margin, s.t);
  expectSameMatrix(r.observer.reset.F, s.F, "F");
  const std::string note = r.observer.notes.at("lmi_objective");
  EXPECT_EQ(note.rfind("max_sector, trace F = ", 0), 0u) << note;
  EXPECT_NE(note.find("t >= 0.1 t*"), std::string::npos) << note;
}

// min_jump at the paper's point gives a solution whose LMI-stab3 fails (doc/design.md
// "Which LMI solution"): design refuses to rank it rather than write what check rejects.
TEST(ObserverDesign, PointsWhoseStab3FailsAreNotRanked) {
  const PlantConfig plant = test::paperPlant();
  const DesignOptions o = paperPointDesign(LmiObjective::kMinJump);
  size_t indefinite = 0, rankable = 99;
  DesignProgress p;
  p.grid_done = [&](const DesignResult& partial) { indefinite = partial.indefinite, rankable = partial.rankable; };
  try {
    designObserver(plant, o, p);
    ADD_FAILURE() << "a point whose LMI-stab3 fails was ranked";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInfeasible);
    EXPECT_NE(std::string(e.what()).find("LMI-stab3 fails"), std::string::npos) << e.what();
  }
  EXPECT_EQ(indefinite, 1u);
  EXPECT_EQ(rankable, 0u);
}
