// C-UIO (UIO-Cond) against the paper's printed matrices, and every bad-model path.
#include <gtest/gtest.h>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/evaluation/monte_carlo.h"
#include "core/numerics/riccati.h"
#include "reset_uio/core/design/uio_design.h"

using namespace reset_uio;
using test::rows;
using test::kindOf;
using test::expectErrorNaming;
using test::messageOf;

TEST(CuioDesign, ReproducesPaperMatrices) {
  const PlantConfig plant = test::paperPlant();
  const CuioDesign d = designCuio(plant.sys, plant.Y, plant.gain);
  EXPECT_LT((d.E - rows({{-1, 1}, {0, 1}, {0, 1}})).norm(), 1e-12);
  EXPECT_LT((d.M - rows({{0, 0, 1}, {0, 1, 1}, {0, 0, 2}})).norm(), 1e-12);
  EXPECT_LT((d.G - rows({{1}, {1}, {2}})).norm(), 1e-12);
  EXPECT_LT((d.K - rows({{1.2926, 0.3638}, {-0.7654, -1.0076}, {0.3638, 0.9830}})).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((d.N - rows({{-1.2926, -1.0, -1.3638}, {-0.2346, -1.0, 0.0076}, {-0.3638, -2.0, -2.9830}}))
                .cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((d.L - rows({{0, 4.0202}, {-1.0, 0.2194}, {0, 6.3297}})).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((d.M * plant.sys.D).norm(), 1e-12);  // MD = 0
}

TEST(CuioDesign, ErrorDynamicsIsN) {
  // e' = N e independently of u, v: d/dt (Z - M x) = N (Z - M x) for all x, Z, u, v.
  const PlantConfig plant = test::paperPlant();
  const CuioDesign d = designCuio(plant.sys, plant.Y, plant.gain);
  const Matrix& A = plant.sys.A;
  const Matrix& C = plant.sys.C;
  EXPECT_LT((d.L * C - d.M * A - (-d.N * d.M)).norm(), 1e-12);  // x-coefficient
  EXPECT_LT((d.G - d.M * plant.sys.B).norm(), 1e-12);           // u cancels
}

TEST(Riccati, SolvesCareWithSmallResidual) {
  const Matrix A = rows({{0, 1}, {-2, -3}}), B = rows({{0}, {1}});
  const Matrix Q = Matrix::Identity(2, 2), R = Matrix::Identity(1, 1);
  const CareSolution s = solveCare(A, B, Q, R);
  const Matrix res = A.transpose() * s.X + s.X * A - s.X * B * B.transpose() * s.X + Q;
  EXPECT_LT(res.norm(), 1e-10);
  EXPECT_TRUE(isHurwitz(A - B * B.transpose() * s.X));  // stabilising
  // Scalar check: a = 1, b = 1, q = 1, r = 1: 2x - x² + 1 = 0 → x = 1 + √2.
  EXPECT_NEAR(solveCare(rows({{1}}), rows({{1}}), rows({{1}}), rows({{1}})).X(0, 0), 1 + std::sqrt(2.0), 1e-12);
}

TEST(CuioDesign, RejectsWrongSizes) {
  PlantConfig plant = test::paperPlant();
  plant.sys.B = Matrix::Zero(2, 1);
  EXPECT_EQ(kindOf([&] { designCuio(plant.sys, plant.Y, plant.gain); }), ErrorKind::kSize);
  EXPECT_NE(messageOf([&] { designCuio(plant.sys, plant.Y, plant.gain); }).find("B"), std::string::npos);
  plant = test::paperPlant();
  EXPECT_EQ(kindOf([&] { designCuio(plant.sys, Matrix::Ones(2, 2), plant.gain); }), ErrorKind::kSize);
}

TEST(CuioDesign, RejectsRankConditions) {
  PlantConfig plant = test::paperPlant();
  plant.sys.D = rows({{0}, {1}, {0}});  // CD = 0: x2 is not measured, the UI is invisible
  const std::string msg = messageOf([&] { designCuio(plant.sys, plant.Y, plant.gain); });
  EXPECT_NE(msg.find("rank(CD)"), std::string::npos) << msg;
  plant.sys.D = rows({{-1, -2}, {0, 0}, {0, 0}});  // D not full column rank
  EXPECT_EQ(kindOf([&] { designCuio(plant.sys, plant.Y, plant.gain); }), ErrorKind::kRank);
}

TEST(CuioDesign, RejectsUndetectablePair) {
  LinearSystem sys;
  sys.A = rows({{1, 0}, {0, -1}});  // unstable mode x1 unseen by y = x2
  sys.B = rows({{0}, {1}});
  sys.C = rows({{0, 1}});
  sys.D = rows({{0}, {1}});
  const std::string msg = messageOf([&] { designCuio(sys, Matrix::Zero(2, 1), GainSpec{}); });
  EXPECT_NE(msg.find("detectable"), std::string::npos) << msg;
}

TEST(CuioDesign, RejectsNonHurwitzGivenGain) {
  const PlantConfig plant = test::paperPlant();
  GainSpec gain;
  gain.method = GainSpec::Method::kGiven;
  gain.K = Matrix::Zero(3, 2);
  gain.K(0, 0) = -5.0;
  EXPECT_EQ(kindOf([&] { designCuio(plant.sys, plant.Y, gain); }), ErrorKind::kNotHurwitz);
}

TEST(PlantYaml, NamesMissingKeyBadShapeAndNaN) {
  const auto parse = [](const std::string& text) { return parsePlantConfig(YAML::Load(text)); };
  EXPECT_NE(messageOf([&] { parse("A: [[1]]\nB: [[0]]\nC: [[1]]\n"); }).find("D: missing"), std::string::npos);
  EXPECT_EQ(kindOf([&] { parse("A: [[1, .nan], [0, 1]]\nB: [0, 1]\nC: [[1, 0]]\nD: [1, 0]\n"); }),
            ErrorKind::kNonFinite);
  EXPECT_NE(messageOf([&] { parse("A: [[1, .nan], [0, 1]]\nB: [0, 1]\nC: [[1, 0]]\nD: [1, 0]\n"); })
                .find("A(1,2)"), std::string::npos);
  EXPECT_EQ(kindOf([&] { parse("A: [[1, 0], [0]]\nB: [0, 1]\nC: [[1, 0]]\nD: [1, 0]\n"); }), ErrorKind::kSize);
  EXPECT_EQ(kindOf([&] { parse("A: [[1, 0], [0, 1]]\nB: [0, 1, 2]\nC: [[1, 0]]\nD: [1, 0]\n"); }), ErrorKind::kSize);
  EXPECT_EQ(kindOf([&] { parse("A: [[a, 0], [0, 1]]\nB: [0, 1]\nC: [[1, 0]]\nD: [1, 0]\n"); }), ErrorKind::kConfig);
  EXPECT_EQ(kindOf([&] { loadPlantConfig("/nonexistent/plant.yaml"); }), ErrorKind::kIo);
  const std::string gain = messageOf([&] {
    parse("A: [[1]]\nB: [[0]]\nC: [[1]]\nD: [[1]]\nuio: {gain: {method: magic}}\n");
  });
  EXPECT_NE(gain.find("uio/gain/method"), std::string::npos) << gain;
}

// Strict keys: the file loaders name an unknown key (a typo was silently ignored); the
// node's param tree (parse*, kAllow) shares its namespace with node keys and passes.
TEST(ConfigYaml, UnknownKeysAreNamedByTheLoadersOnly) {
  const ObserverConfig cfg = test::paperObserver();
  YAML::Node obs = YAML::Load(observerConfigToYaml(cfg));  // H, K, Y, notes: all known
  EXPECT_NO_THROW(parseObserverConfig(obs, UnknownKeys::kReject));
  obs["reset_law"] = 1;  // a node key beside the observer sections
  EXPECT_NO_THROW(parseObserverConfig(obs));
  EXPECT_EQ(messageOf([&] { parseObserverConfig(obs, UnknownKeys::kReject); }),
            "unknown key 'reset_law' (known keys: domain, plant, uio, reset, notes, sample_rate, sample_jitter, noise_sigma)");
  obs = YAML::Load(observerConfigToYaml(cfg));
  obs["plant"]["d"] = YAML::Load("[[1]]");
  EXPECT_EQ(messageOf([&] { parseObserverConfig(obs, UnknownKeys::kReject); }),
            "plant: unknown key 'd'; did you mean 'D'?");
  obs = YAML::Load(observerConfigToYaml(cfg));
  obs["uio"]["NN"] = YAML::Load("[[1]]");
  EXPECT_NE(messageOf([&] { parseObserverConfig(obs, UnknownKeys::kReject); }).find("uio: unknown key 'NN'"),
            std::string::npos);

  YAML::Node plant = YAML::LoadFile(test::sourcePath("config/paper_example_plant.yaml"));
  EXPECT_NO_THROW(parsePlantConfig(plant, UnknownKeys::kReject));
  plant["Uio"] = plant["uio"];
  EXPECT_NO_THROW(parsePlantConfig(plant));
  EXPECT_EQ(messageOf([&] { parsePlantConfig(plant, UnknownKeys::kReject); }),
            "unknown key 'Uio'; did you mean 'uio'?");
  plant.remove("Uio");
  plant["uio"]["gain"]["initial_state_box"]["lowr"] = YAML::Load("[0, 0, 0]");
  EXPECT_EQ(messageOf([&] { parsePlantConfig(plant, UnknownKeys::kReject); }),
            "uio/gain/initial_state_box: unknown key 'lowr'; did you mean 'lower'?");
  // The lmi: and monte_carlo: sections exist only in plant files: always checked.
  expectErrorNaming("unknown key 'sector_sample'; did you mean 'sector_samples'?",
                    [] { parseLmiSection(YAML::Load("{lmi: {sector_sample: 10}}")); });
  expectErrorNaming("lmi/grid/tau_j: unknown key 'cnt'",
                    [] { parseLmiSection(YAML::Load("{lmi: {grid: {tau_j: {start: 1, step: 1, cnt: 2}}}}")); });
  expectErrorNaming("monte_carlo/initial_state_box: unknown key 'uper'; did you mean 'upper'?",
                    [] { parseMonteCarloSection(YAML::Load("{monte_carlo: {initial_state_box: {uper: [1]}}}"),
                                                Matrix::Identity(1, 1)); });
  // The hint: a transposition is one edit; nothing near lists the known keys; a non-map passes.
  EXPECT_EQ(messageOf([] { rejectUnknownKeys(YAML::Load("{tirals: 1}"), "mc", {"trials", "seed"}); }),
            "mc: unknown key 'tirals'; did you mean 'trials'?");
  EXPECT_EQ(messageOf([] { rejectUnknownKeys(YAML::Load("{zzz: 1}"), "", {"trials", "seed"}); }),
            "unknown key 'zzz' (known keys: trials, seed)");
  EXPECT_NO_THROW(rejectUnknownKeys(YAML::Load("[1, 2]"), "", {"a"}));
  EXPECT_EQ(kindOf([] { rejectUnknownKeys(YAML::Load("{b: 1}"), "", {"a"}); }), ErrorKind::kConfig);
  // No uio: section: an error naming it, not yaml-cpp's "invalid node".
  EXPECT_EQ(messageOf([] { parsePlantConfig(YAML::Load("{A: [[1]], B: [[0]], C: [[1]], D: [[1]]}")); })
                .rfind("uio: missing", 0), 0u);
}

TEST(ObserverYaml, RoundTripsAndRejectsBadMatrices) {
  const ObserverConfig cfg = test::paperObserver();
  const ObserverConfig again = parseObserverConfig(YAML::Load(observerConfigToYaml(cfg)));
  EXPECT_LT((again.reset.F - cfg.reset.F).norm(), 1e-15);
  EXPECT_LT((again.cuio.N - cfg.cuio.N).norm(), 1e-15);
  YAML::Node bad = YAML::Load(observerConfigToYaml(cfg));
  bad["reset"]["P"][0][0] = -3.0;
  EXPECT_NE(messageOf([&] { parseObserverConfig(bad); }).find("reset/P"), std::string::npos);
  bad = YAML::Load(observerConfigToYaml(cfg));
  bad["uio"].remove("N");
  EXPECT_NE(messageOf([&] { parseObserverConfig(bad); }).find("uio/N: missing"), std::string::npos);
}
