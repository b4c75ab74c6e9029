// x_hat0 from_output (output_initialization.h): the vertices of the box cut by the measurement
// slab against hand-written lists, x̂(0) = c + C⁺(y(0) - C c), the fallback when y(0) is
// inconsistent with the box, the wiring into SampledEstimator / simulate / Monte Carlo, the
// paper run (the C-UIO's ‖e‖₂ against the closed form sqrt(e(0)ᵀ W e(0)), Nᵀ W + W N = -I),
// and bad inputs named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "core/numerics/lyapunov.h"
#include "reset_uio/core/evaluation/monte_carlo.h"
#include "reset_uio/core/observer/output_initialization.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::rows;

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<long>(v.size()));
  long i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

// The columns of `got` are the points of `expected`, in any order, to 1e-12.
void expectSameVertices(const Matrix& got, const std::vector<Vector>& expected) {
  ASSERT_EQ(got.cols(), static_cast<long>(expected.size())) << got;
  std::set<long> used;
  for (const Vector& e : expected) {
    long match = -1;
    for (long c = 0; c < got.cols() && match < 0; ++c)
      if (!used.count(c) && (got.col(c) - e).cwiseAbs().maxCoeff() <= 1e-12) match = c;
    EXPECT_GE(match, 0) << "vertex " << e.transpose() << " missing in\n" << got;
    used.insert(match);
  }
}

// Edges as unordered pairs of vertex positions (so the check does not depend on the order).
std::set<std::pair<std::vector<double>, std::vector<double>>> edgeSet(const InitialVertexSet& s) {
  std::set<std::pair<std::vector<double>, std::vector<double>>> out;
  for (const auto& [i, j] : s.edges) {
    std::vector<double> a(s.vertices.col(i).data(), s.vertices.col(i).data() + s.vertices.rows());
    std::vector<double> b(s.vertices.col(j).data(), s.vertices.col(j).data() + s.vertices.rows());
    out.insert(a < b ? std::pair(a, b) : std::pair(b, a));
  }
  return out;
}

const Matrix kPaperC = rows({{1, 0, 0}, {0, 0, 1}});

// The 8 corners of the 3-D box x1s × x2s × x3s (two values each), written out by hand.
std::vector<Vector> prismCorners(std::pair<double, double> x1s, std::pair<double, double> x2s,
                                 std::pair<double, double> x3s) {
  std::vector<Vector> out;
  for (double x1 : {x1s.first, x1s.second})
    for (double x2 : {x2s.first, x2s.second})
      for (double x3 : {x3s.first, x3s.second}) out.push_back(vec({x1, x2, x3}));
  return out;
}

TEST(OutputInitialization, SigmaZeroGivesTheFaceThroughY0) {
  const InitialBox box{vec({-10, -5, 0}), vec({10, 5, 20})};
  const InitialVertexSet s = initialFromOutput(kPaperC, box, vec({1, 7}), Vector::Zero(2));
  expectSameVertices(s.vertices, {vec({1, -5, 7}), vec({1, 5, 7})});  // x2 the face's only free axis
  EXPECT_LT((s.x_hat0 - vec({1, 0, 7})).norm(), 1e-12);  // y(0) measured, the centre 0 in x2
  EXPECT_FALSE(s.fallback);
  EXPECT_FALSE(s.moved);
  EXPECT_TRUE(s.note.empty()) << s.note;
  EXPECT_EQ(s.edges.size(), 1u);
  EXPECT_LT((s.vertexErrors().col(0) - (s.x_hat0 - s.vertices.col(0))).norm(), 1e-15);

  // Two free unmeasured directions (n = 4, x1 and x3 measured): the square face, 4 edges.
  const InitialBox box4{Vector::Constant(4, -1.0), Vector::Constant(4, 1.0)};
  const InitialVertexSet s4 =
      initialFromOutput(rows({{1, 0, 0, 0}, {0, 0, 1, 0}}), box4, vec({0.5, -0.25}), Vector::Zero(2));
  expectSameVertices(s4.vertices, {vec({0.5, -1, -0.25, -1}), vec({0.5, 1, -0.25, -1}),
                                   vec({0.5, -1, -0.25, 1}), vec({0.5, 1, -0.25, 1})});
  EXPECT_LT((s4.x_hat0 - vec({0.5, 0, -0.25, 0})).norm(), 1e-12);
  EXPECT_EQ(s4.edges.size(), 4u);  // a square: no diagonals
  for (const auto& [i, j] : s4.edges)
    EXPECT_EQ(((s4.vertices.col(i) - s4.vertices.col(j)).array() != 0.0).count(), 1);
}

TEST(OutputInitialization, SlabGivesThePrism) {
  const InitialBox box{vec({-10, -5, 0}), vec({10, 5, 20})};
  const InitialVertexSet s = initialFromOutput(kPaperC, box, vec({1, 7}), vec({0.5, 0.25}));
  expectSameVertices(s.vertices, prismCorners({0.5, 1.5}, {-5, 5}, {6.75, 7.25}));
  EXPECT_EQ(s.edges.size(), 12u);  // a box has 12 edges
  // The slab reaches past the box face x1 = 10: the box face bounds it there.
  const InitialVertexSet cut = initialFromOutput(kPaperC, box, vec({9.8, 7}), vec({0.5, 0.25}));
  expectSameVertices(cut.vertices, prismCorners({9.3, 10}, {-5, 5}, {6.75, 7.25}));
  EXPECT_FALSE(cut.moved);  // x̂(0) = (9.8, 0, 7) is inside
}

TEST(OutputInitialization, GeneralOutputMatrixPolygons) {
  // C = [1 1], box [0,2] x [0,1], |x1 + x2 - 1.5| <= 0.75: the box corners (2,0), (0,1) and the
  // four crossings of x1 + x2 = 0.75 and 2.25 with the box's edges: a hexagon.
  const InitialBox box2{vec({0, 0}), vec({2, 1})};
  const InitialVertexSet hex = initialFromOutput(rows({{1, 1}}), box2, vec({1.5}), vec({0.75}));
  expectSameVertices(hex.vertices, {vec({0.75, 0}), vec({2, 0}), vec({2, 0.25}), vec({1.25, 1}),
                                    vec({0, 1}), vec({0, 0.75})});
  EXPECT_LT((hex.x_hat0 - vec({1, 0.5})).norm(), 1e-12);  // C c = y(0): the centre itself
  const auto edges = edgeSet(hex);
  EXPECT_EQ(edges.size(), 6u);  // the hexagon's sides, no chords
  EXPECT_TRUE(edges.count({{0, 0.75}, {0.75, 0}}));  // along x1 + x2 = 0.75
  EXPECT_TRUE(edges.count({{1.25, 1}, {2, 0.25}}));  // along x1 + x2 = 2.25
  EXPECT_FALSE(edges.count({{0, 1}, {2, 0}}));

  // C = [1 1 0], sigma 0, y(0) = 2: the segment (2,0)-(1,1) of x1 + x2 = 2 times x3 in [0, 1].
  const InitialBox box3{vec({0, 0, 0}), vec({2, 1, 1})};
  const InitialVertexSet rect = initialFromOutput(rows({{1, 1, 0}}), box3, vec({2}), Vector::Zero(1));
  expectSameVertices(rect.vertices, {vec({2, 0, 0}), vec({1, 1, 0}), vec({2, 0, 1}), vec({1, 1, 1})});
  // c = (1, 0.5, 0.5), C⁺ = [0.5 0.5 0]ᵀ: x̂(0) = c + 0.5 (0.5, 0.5, 0)
  EXPECT_LT((rect.x_hat0 - vec({1.25, 0.75, 0.5})).norm(), 1e-12);
  EXPECT_EQ(rect.edges.size(), 4u);

  // The least-norm point leaves the box: clipped onto P, reported.
  const InitialBox unit{vec({0, 0}), vec({1, 1})};
  const InitialVertexSet corner = initialFromOutput(rows({{1, 1}}), unit, vec({2.05}), vec({0.1}));
  expectSameVertices(corner.vertices, {vec({0.95, 1}), vec({1, 0.95}), vec({1, 1})});
  EXPECT_TRUE(corner.moved);
  EXPECT_LT((corner.x_hat0 - vec({1, 1})).norm(), 1e-12);  // (1.025, 1.025) clipped
  EXPECT_NE(corner.note.find("clipped"), std::string::npos) << corner.note;
}

TEST(OutputInitialization, InconsistentY0FallsBackToTheBoxCorners) {
  // The paper's box pins x1 = -5 and x3 = 10; a y(0) = (0, 10) contradicts it with sigma 0.
  const InitialBox paper{vec({-5, -5, 10}), vec({-5, 5, 10})};
  const InitialVertexSet s = initialFromOutput(kPaperC, paper, vec({0, 10}), Vector::Zero(2));
  EXPECT_TRUE(s.fallback);
  expectSameVertices(s.vertices, {vec({-5, -5, 10}), vec({-5, 5, 10})});
  EXPECT_LT((s.x_hat0 - vec({-5, 0, 10})).norm(), 1e-12);  // c + C⁺(y(0) - C c) = (0, 0, 10) clipped
  EXPECT_NE(s.note.find("inconsistent"), std::string::npos) << s.note;
  // ... and within the slab it is consistent again: |0 - (-5)| <= 6.
  const InitialVertexSet wide = initialFromOutput(kPaperC, paper, vec({0, 10}), vec({6, 6}));
  EXPECT_FALSE(wide.fallback);
  expectSameVertices(wide.vertices, {vec({-5, -5, 10}), vec({-5, 5, 10})});
  EXPECT_TRUE(wide.moved);  // (0, 0, 10) is outside the box: clipped
  // y(0) outside C·box for a free box.
  const InitialBox free_box{Vector::Constant(3, -1.0), Vector::Constant(3, 1.0)};
  const InitialVertexSet out = initialFromOutput(kPaperC, free_box, vec({5, 0}), vec({0.3, 0.3}));
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(out.vertices.cols(), 8);
  EXPECT_EQ(out.edges.size(), 12u);
  EXPECT_LT((out.x_hat0 - vec({1, 0, 0})).norm(), 1e-12);
}

TEST(OutputInitialization, BadInputsAreNamed) {
  const InitialBox box{vec({-1, -1, -1}), vec({1, 1, 1})};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectErrorNaming("y0", [&] { initialFromOutput(kPaperC, box, vec({1}), Vector::Zero(2)); });
  expectErrorNaming("y0", [&] { initialFromOutput(kPaperC, box, vec({nan, 0}), Vector::Zero(2)); });
  expectErrorNaming("delta", [&] { initialFromOutput(kPaperC, box, vec({0, 0}), vec({-1, 0})); });
  expectErrorNaming("delta", [&] { initialFromOutput(kPaperC, box, vec({0, 0}), vec({0})); });
  expectErrorNaming("C", [&] { initialFromOutput(rows({{1, 0}}), box, vec({0}), Vector::Zero(1)); });
  expectErrorNaming("initial_state_box/lower", [&] {
    initialFromOutput(kPaperC, InitialBox{vec({2, 0, 0}), vec({1, 1, 1})}, vec({0, 0}), Vector::Zero(2));
  });
  expectErrorNaming("slab_k", [] { validateSlabK(-1.0); });
  expectErrorNaming("slab_k", [&] { validateSlabK(nan); });
  expectErrorNaming("x_hat0", [&] { initialFromEstimate(vec({0, 0}), box); });
  // The work limit: 12 free axes, every one measured with a slab: C(24, 12) 2^12 active sets.
  const InitialBox big{Vector::Zero(12), Vector::Ones(12)};
  const Matrix I = Matrix::Identity(12, 12);
  try {
    outputActiveSets(I, big, Vector::Constant(12, 0.1));
    FAIL() << "expected the work limit";
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kConfig);
    EXPECT_EQ(err.field(), "x_hat0");
    EXPECT_NE(std::string(err.what()).find("4194304"), std::string::npos) << err.what();
  }
  // The same outputs with sigma 0 are 12 equalities: one active set, the point y(0).
  EXPECT_EQ(outputActiveSets(I, big, Vector::Zero(12)), 1.0);
  const InitialVertexSet point = initialFromOutput(I, big, Vector::Constant(12, 0.5), Vector::Zero(12));
  EXPECT_EQ(point.vertices.cols(), 1);
  EXPECT_LT((point.vertices.col(0) - Vector::Constant(12, 0.5)).norm(), 1e-12);
  // SampledEstimator refuses it at construction, naming x_hat0.
  const ObserverConfig config = test::paperObserver();
  EstimatorOptions o = test::paperOptions();
  o.x_hat0_mode = InitialEstimate::kFromOutput;
  o.slab_k = -2.0;
  expectErrorNaming("slab_k", [&] { SampledEstimator est(config, o); });
}

TEST(OutputInitialization, YamlAndOptions) {
  const std::string box = "initial_state_box: {lower: [-5, -5, 10], upper: [-5, 5, 10]}";
  const auto parse = [&](const std::string& extra) {
    return parseEstimatorOptions(YAML::Load("{" + box + extra + "}"), 3, "~");
  };
  EXPECT_EQ(parse("").x_hat0_mode, InitialEstimate::kFromOutput);  // the default for user plants
  EXPECT_EQ(parse(", x_hat0: from_output, slab_k: 2").slab_k, 2.0);
  const EstimatorOptions given = parse(", x_hat0: [1, 2, 3]");
  EXPECT_EQ(given.x_hat0_mode, InitialEstimate::kGiven);
  EXPECT_EQ(given.x_hat0, vec({1, 2, 3}));
  expectErrorNaming("~x_hat0", [&] { parse(", x_hat0: from_ouput"); });
  expectErrorNaming("~x_hat0", [&] { parse(", x_hat0: [1, 2]"); });
  expectErrorNaming("slab_k", [&] { parse(", slab_k: -1"); });
  const Matrix C = kPaperC;
  const MonteCarloOptions mc = parseMonteCarloSection(YAML::Load("{monte_carlo: {x_hat0: from_output, slab_k: 1}}"), C);
  EXPECT_EQ(mc.x_hat0_mode, InitialEstimate::kFromOutput);
  EXPECT_EQ(mc.slab_k, 1.0);
  EXPECT_EQ(parseMonteCarloSection(YAML::Load("{monte_carlo: {trials: 3}}"), C).x_hat0_mode,
            InitialEstimate::kGiven);  // the paper's protocol
  expectErrorNaming("monte_carlo/x_hat0", [&] { parseMonteCarloSection(YAML::Load("{monte_carlo: {x_hat0: 7}}"), C); });
  expectErrorNaming("monte_carlo/slab_k", [&] { parseMonteCarloSection(YAML::Load("{monte_carlo: {slab_k: -1}}"), C); });
}

// C-UIO: e' = N e, so ‖e‖₂² over [0, ∞) = e(0)ᵀ W e(0) with Nᵀ W + W N + I = 0.
double cuioL2(const ObserverConfig& c, const Vector& e0) {
  const Matrix W = solveLyapunovTransposed(c.cuio.N, Matrix::Identity(3, 3)).X;
  return std::sqrt(e0.dot(W * e0));
}

TEST(OutputInitialization, PaperRunFromOutput) {
  const ObserverConfig config = test::paperObserver();
  const Vector x0 = vec({-5, -5, 10});
  SimulationOptions sim;
  sim.x0 = x0;
  sim.box_lower = vec({-5, -5, 10});
  sim.box_upper = vec({-5, 5, 10});
  sim.t_end = 20.0;  // e^{2 Re λ_max(N) 20} ~ 1e-17: the infinite horizon
  sim.record = false;
  SamplingOptions sampling;
  sampling.sample_rate = 100.0;
  sim.x_hat0 = Vector::Zero(3);
  const SimulationResult zero = simulateSampled(config, sim, sampling);
  sim.x_hat0_mode = InitialEstimate::kFromOutput;
  const SimulationResult from_y = simulateSampled(config, sim, sampling);
  const SimulationResult exact = simulate(config, sim);
  EXPECT_LT((from_y.x_hat0 - vec({-5, 0, 10})).norm(), 1e-12);  // (y1(0), 0, y2(0))
  EXPECT_LT((exact.x_hat0 - vec({-5, 0, 10})).norm(), 1e-12);
  // The C-UIO against the closed form: e(0) = -x(0) = (5, 5, -10) vs (0, 5, 0).
  EXPECT_NEAR(zero.baseline.l2_norm, cuioL2(config, -x0), 1e-3 * cuioL2(config, -x0));
  EXPECT_NEAR(from_y.baseline.l2_norm, cuioL2(config, vec({0, 5, 0})), 1e-3 * cuioL2(config, vec({0, 5, 0})));
  EXPECT_NEAR(exact.baseline.l2_norm, cuioL2(config, vec({0, 5, 0})), 1e-9);
  EXPECT_NEAR(zero.baseline.l2_norm, 8.196, 2e-3);    // measured: 8.1959 (the paper: 8.1944)
  EXPECT_NEAR(from_y.baseline.l2_norm, 4.173, 2e-3);  // measured: 4.1731
  // The R-UIO (measured, 100 Hz): 5.1896 -> 4.1639; from y(0) the first reset comes at 2.90 s.
  EXPECT_NEAR(zero.reset.l2_norm, 5.190, 2e-3);
  EXPECT_NEAR(from_y.reset.l2_norm, 4.164, 2e-3);
  ASSERT_FALSE(from_y.resets.empty());
  EXPECT_NEAR(from_y.resets.front().t, 2.896, 2e-3);
  EXPECT_LT(from_y.reset.l2_norm, from_y.baseline.l2_norm);
}

TEST(OutputInitialization, SampledEstimatorStartsFromEveryY) {
  const ObserverConfig config = test::paperObserver();
  EstimatorOptions o;
  o.box_lower = Vector::Constant(3, -20.0);  // the honest box: x(0) somewhere in [-20, 20]^3
  o.box_upper = Vector::Constant(3, 20.0);
  o.x_hat0_mode = InitialEstimate::kFromOutput;
  SampledEstimator est(config, o);
  const Vector x0 = vec({3, -7, 12});
  EstimatorStep step = est.process({0.0, Vector::Zero(1), config.plant.C * x0});
  ASSERT_EQ(step.status, SampleStatus::kInitialized);
  EXPECT_TRUE(step.detail.empty()) << step.detail;
  expectSameVertices(est.initialSet().vertices, {vec({3, -20, 12}), vec({3, 20, 12})});
  EXPECT_LT((est.estimate() - vec({3, 0, 12})).norm(), 1e-12);
  // Theorem 3 at t = 0: e(0) = x̂(0) - x(0) in the hull of the e_vi(0) (here a segment).
  const Matrix& ev = est.supervisor().vertices();
  const Vector e0 = est.estimate() - x0;
  const double lambda = (e0 - ev.col(1)).dot(ev.col(0) - ev.col(1)) / (ev.col(0) - ev.col(1)).squaredNorm();
  EXPECT_GE(lambda, 0.0);
  EXPECT_LE(lambda, 1.0);
  EXPECT_LT((lambda * ev.col(0) + (1 - lambda) * ev.col(1) - e0).norm(), 1e-12);

  // A gap restarts from that sample's y; so does reinitialize().
  step = est.process({5.0, Vector::Zero(1), vec({-1, 2})});
  ASSERT_EQ(step.reason, RejectReason::kGap);
  EXPECT_LT((est.estimate() - vec({-1, 0, 2})).norm(), 1e-12);
  est.reinitialize();
  step = est.process({5.5, Vector::Zero(1), vec({4, -3})});
  ASSERT_EQ(step.status, SampleStatus::kInitialized);
  EXPECT_LT((est.estimate() - vec({4, 0, -3})).norm(), 1e-12);
  // A declared noise widens the face to the prism: 8 vertices, y(0) ± 3 σ in x1, x3.
  est.setNoiseOptions(0.05, 0.0, 1.0);
  est.reinitialize();
  est.process({6.0, Vector::Zero(1), vec({4, -3})});
  const Matrix& v = est.initialSet().vertices;
  ASSERT_EQ(v.cols(), 8);
  EXPECT_NEAR(v.row(0).maxCoeff() - v.row(0).minCoeff(), 2 * 3 * 0.05, 1e-12);
  EXPECT_NEAR(v.row(2).maxCoeff() - v.row(2).minCoeff(), 2 * 3 * 0.05, 1e-12);
  // A given x̂(0) switches from_output off.
  est.reinitialize(vec({1, 1, 1}));
  est.process({7.0, Vector::Zero(1), vec({4, -3})});
  EXPECT_EQ(est.options().x_hat0_mode, InitialEstimate::kGiven);
  EXPECT_LT((est.estimate() - vec({1, 1, 1})).norm(), 1e-12);
  EXPECT_EQ(est.initialSet().vertices.cols(), 8);  // the box corners
  // y(0) outside the box: the corners, with the reason in the step's detail (not a throw).
  EstimatorOptions paper_box = o;
  paper_box.box_lower = vec({-5, -5, 10});
  paper_box.box_upper = vec({-5, 5, 10});
  SampledEstimator pinned(config, paper_box);
  step = pinned.process({0.0, Vector::Zero(1), vec({0, 10})});
  ASSERT_EQ(step.status, SampleStatus::kInitialized);
  EXPECT_NE(step.detail.find("inconsistent"), std::string::npos) << step.detail;
  EXPECT_TRUE(pinned.initialSet().fallback);
}

TEST(OutputInitialization, MonteCarloUsesTheHonestBox) {
  const ObserverConfig config = test::paperObserver();
  MonteCarloOptions o;
  o.trials = 8;
  o.t_end = 20.0;
  o.supervisor.enable_reset = false;
  o.x_hat0_mode = InitialEstimate::kFromOutput;
  std::vector<RunComparison> runs;
  runMonteCarlo(config, o, {}, &runs);
  const Matrix X0 = monteCarloInitialStates(3, o);
  // x̂(0) = (x1, 0, x3): e(0) = (0, -x2, 0), the centre of [-20, 20] in x2. With the per-trial
  // box (centred on x2) it would be 0: the oracle.
  for (int k = 0; k < o.trials; ++k)
    EXPECT_NEAR(runs[k].baseline.l2_norm, cuioL2(config, vec({0, -X0(1, k), 0})), 1e-9) << k;
}

TEST(OutputInitialization, CliFlags) {
  const std::string dir = ::testing::TempDir();
  const std::string sim = "simulate " + test::sourcePath("config/paper_example_observer.yaml") +
                          " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10 --t-end=5 --json";
  const test::ToolRun by_default = test::runDesignTool(sim, dir);  // from_output: the default
  ASSERT_EQ(by_default.code, 0) << by_default.err;
  const auto j = nlohmann::json::parse(by_default.out);
  EXPECT_EQ(j["start"]["x_hat0_mode"], "from_output");
  EXPECT_EQ(j["start"]["x_hat0"], nlohmann::json::parse("[-5.0, 0.0, 10.0]"));
  const test::ToolRun paper = test::runDesignTool(sim + " --xhat0=0,0,0", dir);
  ASSERT_EQ(paper.code, 0) << paper.err;
  EXPECT_EQ(nlohmann::json::parse(paper.out)["start"]["x_hat0_mode"], "given");
  for (const auto& [args, flag] : {std::pair{" --xhat0=from_y", "--xhat0"}, std::pair{" --xhat0=1,2", "--xhat0"},
                                   std::pair{" --slab-k=-1", "--slab-k"}}) {
    const test::ToolRun r = test::runDesignTool(sim + args, dir);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << args << ": " << r.err;
  }
  const test::ToolRun mc = test::runDesignTool(
      "evaluate " + test::sourcePath("config/paper_example_observer.yaml") +
          " --trials=4 --xhat0=from_output --json --quiet", dir);
  ASSERT_EQ(mc.code, 0) << mc.err;
  EXPECT_EQ(nlohmann::json::parse(mc.out)["x_hat0"], "from_output");
  const test::ToolRun bad_mc = test::runDesignTool(
      "evaluate " + test::sourcePath("config/paper_example_observer.yaml") + " --trials=4 --xhat0=1 --quiet", dir);
  EXPECT_EQ(bad_mc.code, 2) << bad_mc.err;
  EXPECT_NE(bad_mc.err.find("--xhat0"), std::string::npos) << bad_mc.err;
}

}  // namespace
}  // namespace reset_uio
