// The gain chosen with the reset design (gain_design.h): the choice names, W₀ of the
// from_output start against its closed form, the candidates, the joint criterion on hand
// summaries, and a tiny joint design whose pick is at least as good as the LQR-only pick on
// the criterion, recomputed here from fresh Monte Carlo runs of both observers.
#include <gtest/gtest.h>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/evaluation/gain_design.h"
#include "reset_uio/core/design/gain_optimizer.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::paperPlant;

// The paper plant, from y(0), sampled at 100 Hz with σ = 0.05, a 2-point grid, 4 trials of 3 s.
DesignOptions tinyOptions(const PlantConfig& plant) {
  DesignOptions o =
      parseDesignOptions(loadYamlFile(test::sourcePath("config/paper_example_plant.yaml")), plant.sys.C);
  o.lmi.grid.lambda_f = {2.1};
  o.lmi.grid.lambda_j = {1.0};
  o.lmi.grid.tau_j = {1.0, 5.0};
  o.monte_carlo.trials = 4;
  o.monte_carlo.t_end = 3.0;
  o.monte_carlo.x_hat0_mode = InitialEstimate::kFromOutput;
  o.monte_carlo.sampling.sample_rate = 100.0;
  o.monte_carlo.sampling.noise_sigma = 0.05;
  o.monte_carlo.sampling.transient = 1.0;
  o.criterion = RankCriterion::kSteadyRms;
  return o;
}

TEST(GainDesign, ChoiceNamesRoundTripAndBadOnesAreNamed) {
  for (GainChoice c : {GainChoice::kDeclared, GainChoice::kLqr, GainChoice::kOptimal, GainChoice::kJoint})
    EXPECT_EQ(gainChoiceFromString(toString(c)), c);
  expectErrorNaming("gain: must be declared, lqr, optimal or joint (got 'jiont')", [] { gainChoiceFromString("jiont"); });
  expectErrorNaming("gain", [] { gainChoiceFromString(""); });
}

// from_output on the paper's C = [e1ᵀ; e3ᵀ], box [-20, 20]³: y(0) = C c = 0 leaves x1, x3 in
// ±3σ (the slab) and x2 in ±20, so W₀ = diag((6σ)²/12, 40²/12, (6σ)²/12); given x̂(0) = 0:
// the uniform moment of the whole box, 40²/12 I.
TEST(GainDesign, InitialErrorMomentIsThatOfTheStart) {
  const PlantConfig plant = paperPlant();
  DesignOptions o = tinyOptions(plant);
  const double s = 0.05, box = 40.0 * 40.0 / 12.0, slab = 36.0 * s * s / 12.0;
  Matrix expected = Vector((Vector(3) << slab, box, slab).finished()).asDiagonal();
  EXPECT_LT((designInitialErrorMoment(plant, o) - expected).norm(), 1e-9);
  o.monte_carlo.x_hat0_mode = InitialEstimate::kGiven;
  EXPECT_LT((designInitialErrorMoment(plant, o) - box * Matrix::Identity(3, 3)).norm(), 1e-9);
}

TEST(GainDesign, CandidatesAreTheLqrGainAndTheCeresGainsOfRisingNoiseWeight) {
  const PlantConfig plant = paperPlant();
  const DesignOptions o = tinyOptions(plant);
  const std::vector<GainCandidate> c = gainCandidates(plant, o, GainChoice::kJoint);
  ASSERT_EQ(c.size(), 1u + std::size(kJointWeights));
  const Matrix K_lqr = designCuio(plant.sys, plant.Y, plant.gain).K;  // the plant declares lqr
  EXPECT_EQ(c[0].name, "lqr (declared)");
  EXPECT_LT((c[0].spec.K - K_lqr).norm(), 1e-12);
  EXPECT_EQ(c[2].name, "optimal w=10");
  // A heavier noise weight buys a quieter gain: trace Σ falls along the candidates.
  const Matrix E = designCuio(plant.sys, plant.Y, plant.gain).E;
  const GainObjective measure(plant.sys, E, designInitialErrorMoment(plant, o), 0.05, 1.0);
  double last = INFINITY;
  for (size_t k = 1; k < c.size(); ++k) {
    GainObjectiveValue v;
    ASSERT_TRUE(measure.evaluate(c[k].spec.K, &v, false)) << c[k].name;
    EXPECT_LT(v.trace_sigma, last) << c[k].name;
    last = v.trace_sigma;
  }
  EXPECT_EQ(gainCandidates(plant, o, GainChoice::kOptimal).size(), 1u);
  EXPECT_LT((gainCandidates(plant, o, GainChoice::kLqr)[0].spec.K - K_lqr).norm(), 1e-12);
  DesignOptions quiet = o;
  quiet.monte_carlo.sampling.noise_sigma = 0.0;  // the Ceres gain needs the noise it is tuned for
  expectErrorNaming("gain: joint needs the sampled Monte Carlo with noise_sigma > 0",
                    [&] { gainCandidates(plant, quiet, GainChoice::kJoint); });
  expectErrorNaming("gain: optimal needs", [&] { gainCandidates(plant, quiet, GainChoice::kOptimal); });
}

MonteCarloSummary summary(double transient, double rms_reset, double rms_baseline, double resets_per_s = 1.0) {
  MonteCarloSummary s;
  s.sampled = true;
  s.avg_transient_l2_reset = transient;
  s.avg_steady_rms_reset = rms_reset;
  s.avg_steady_rms_baseline = rms_baseline;
  s.resets_per_second = resets_per_s;
  return s;
}

TEST(GainDesign, JointCriterionHoldsTheSteadyRmsToTheReferenceAndToItsOwnCuio) {
  const double ref = 0.1;
  const MonteCarloSummary lqr = summary(4.0, 0.1, 0.1);
  const MonteCarloSummary fast = summary(1.0, 0.15, 0.15);     // quick, but 1.5 x the reference
  const MonteCarloSummary own = summary(3.0, 0.101, 0.095);    // within the reference, 1.063 x its own C-UIO
  const MonteCarloSummary better = summary(3.0, 0.1015, 0.1);  // admissible, lower transient
  EXPECT_DOUBLE_EQ(jointSteadyRmsRatio(fast, ref), 1.5);
  EXPECT_NEAR(jointSteadyRmsRatio(own, ref), 0.101 / 0.095, 1e-12);
  EXPECT_TRUE(ranksBetterJoint(lqr, fast, ref));
  EXPECT_FALSE(ranksBetterJoint(fast, lqr, ref));
  EXPECT_TRUE(ranksBetterJoint(lqr, own, ref));
  EXPECT_TRUE(ranksBetterJoint(better, lqr, ref));
  EXPECT_FALSE(ranksBetterJoint(lqr, better, ref));
  EXPECT_TRUE(ranksBetterJoint(own, fast, ref));  // both out: the lower ratio first
  EXPECT_TRUE(ranksBetterJoint(summary(3.0, 0.1, 0.1, 0.5), better, ref));  // a tie: fewer resets/s
  EXPECT_DOUBLE_EQ(jointSteadyRmsRatio(summary(1.0, 0.0, 0.0), 0.0), 1.0);  // noise-free: as quiet
}

TEST(GainDesign, TinyJointDesignIsAtLeastAsGoodAsTheLqrPickOnTheCriterion) {
  const PlantConfig plant = paperPlant();
  const DesignOptions o = tinyOptions(plant);
  const GainDesignResult joint = designObserverWithGain(plant, o, GainChoice::kJoint);
  const GainDesignResult lqr = designObserverWithGain(plant, o, GainChoice::kLqr);
  ASSERT_EQ(joint.designs.size(), joint.candidates.size());
  ASSERT_EQ(lqr.designs.size(), 1u);
  const ObserverConfig& picked = joint.best().observer;
  EXPECT_LT((picked.cuio.K - joint.candidates[joint.chosen].spec.K).norm(), 1e-12);  // the winner's K is written
  EXPECT_NE(picked.notes.at("gain").find("joint: " + joint.candidates[joint.chosen].name), std::string::npos);

  // Independently: fresh Monte Carlo runs of both picks and of the reference C-UIO.
  const MonteCarloSummary mj = runMonteCarlo(picked, o.monte_carlo);
  const MonteCarloSummary ml = runMonteCarlo(lqr.best().observer, o.monte_carlo);
  const double reference = ml.avg_steady_rms_baseline;  // the declared gain is the LQR one
  EXPECT_NEAR(joint.reference_steady_rms, reference, 1e-12);
  const auto ratio = [&](const MonteCarloSummary& s) {
    return s.avg_steady_rms_reset / std::min(reference, s.avg_steady_rms_baseline);
  };
  // The LQR-only pick under the joint criterion: the best of its ranked points.
  double lqr_best = INFINITY;
  for (const DesignCandidate& c : lqr.best().feasible)
    if (c.ranked && ratio(c.mc) <= kSteadyRmsTolerance) lqr_best = std::min(lqr_best, c.mc.avg_transient_l2_reset);
  ASSERT_TRUE(std::isfinite(lqr_best)) << "no admissible LQR point on the tiny grid";
  EXPECT_LE(ratio(mj), kSteadyRmsTolerance);
  EXPECT_LE(mj.avg_transient_l2_reset, lqr_best * (1.0 + 1e-12));
  EXPECT_LE(ml.avg_transient_l2_reset, ml.avg_transient_l2_baseline);  // sanity: LQR's R-UIO helps its C-UIO
}

TEST(GainDesign, JointNeedsTheNoisyMonteCarlo) {
  const PlantConfig plant = paperPlant();
  DesignOptions o = tinyOptions(plant);
  o.criterion = RankCriterion::kBoth;
  o.monte_carlo.sampling = SamplingOptions();  // the exact path
  expectErrorNaming("gain", [&] { designObserverWithGain(plant, o, GainChoice::kJoint); });
}

}  // namespace
}  // namespace reset_uio
