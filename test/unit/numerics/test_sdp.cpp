// The SDP wrapper, on every backend built in (CSDP, DSDP: each case runs once per backend):
// known optima, infeasible / unbounded detection, input checks, no dependence on
// ./param.csdp, silence, serialised concurrent use; and the backend's name and selection.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/numerics/sdp.h"

using namespace reset_uio;

namespace {

Matrix m1(double v) { return Matrix::Constant(1, 1, v); }

// min y1 + y2  s.t. [[y1, 1], [1, y2]] ⪰ 0  →  y1 = y2 = 1, objective 2.
SdpProblem hyperbola() {
  SdpProblem p;
  p.cost = Vector::Ones(2);
  Matrix F0(2, 2), F1 = Matrix::Zero(2, 2), F2 = Matrix::Zero(2, 2);
  F0 << 0, 1, 1, 0;
  F1(0, 0) = 1;
  F2(1, 1) = 1;
  p.blocks.push_back({"hyperbola", F0, {F1, F2}});
  return p;
}

// min t  s.t. tI - A ⪰ 0 (λ_max of A), and t - floor ≥ 0 in a second block.
SdpProblem lambdaMax(const Matrix& A, double floor) {
  SdpProblem p;
  p.cost = Vector::Ones(1);
  p.blocks.push_back({"tI-A", -A, {Matrix::Identity(A.rows(), A.cols())}});
  p.blocks.push_back({"floor", m1(-floor), {m1(1.0)}});
  return p;
}

SdpOptions on(SdpBackend backend) {
  SdpOptions o;
  o.backend = backend;
  return o;
}

Matrix randomSymmetric(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Matrix A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = u(rng);
  return 0.5 * (A + A.transpose());
}

// Each case of this fixture runs on every built backend (GetParam()).
class Sdp : public testing::TestWithParam<SdpBackend> {
 protected:
  SdpResult solve(const SdpProblem& p) const { return solveSdp(p, on(GetParam())); }
};

}  // namespace

TEST_P(Sdp, HyperbolaOptimum) {
  const SdpResult r = solve(hyperbola());
  ASSERT_EQ(r.status, SdpStatus::kSolved) << toString(r.status);
  EXPECT_EQ(r.backend, GetParam());
  EXPECT_NEAR(r.y(0), 1.0, 1e-6);
  EXPECT_NEAR(r.y(1), 1.0, 1e-6);
  EXPECT_NEAR(r.objective, 2.0, 1e-6);
}

TEST_P(Sdp, LargestEigenvalueOverTwoBlocks) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Matrix A = randomSymmetric(5, seed);
    const double lmax = Eigen::SelfAdjointEigenSolver<Matrix>(A).eigenvalues().maxCoeff();
    const SdpResult r = solve(lambdaMax(A, -10.0));
    ASSERT_TRUE(r.usable());
    EXPECT_NEAR(r.y(0), lmax, 1e-6) << "seed " << seed;
    // With the second block active the floor wins.
    const SdpResult r2 = solve(lambdaMax(A, lmax + 3.0));
    ASSERT_TRUE(r2.usable());
    EXPECT_NEAR(r2.y(0), lmax + 3.0, 1e-6);
    const Matrix slack = evaluateBlock(lambdaMax(A, -10.0).blocks[0], r.y);  // tI - A
    EXPECT_NEAR(Eigen::SelfAdjointEigenSolver<Matrix>(slack).eigenvalues().minCoeff(), 0.0, 1e-6);
  }
}

TEST_P(Sdp, InfeasibleAndUnbounded) {
  SdpProblem infeasible;  // y ≥ 1 and y ≤ 0
  infeasible.cost = Vector::Zero(1);
  infeasible.blocks.push_back({"y>=1", m1(-1.0), {m1(1.0)}});
  infeasible.blocks.push_back({"y<=0", m1(0.0), {m1(-1.0)}});
  EXPECT_EQ(solve(infeasible).status, SdpStatus::kInfeasible);

  SdpProblem unbounded;  // min y s.t. 1 - y ≥ 0
  unbounded.cost = Vector::Ones(1);
  unbounded.blocks.push_back({"y<=1", m1(1.0), {m1(-1.0)}});
  EXPECT_EQ(solve(unbounded).status, SdpStatus::kUnbounded);
}

TEST_P(Sdp, UnusedVariableIsZeroOrUnbounded) {
  SdpProblem p = hyperbola();
  p.cost.conservativeResize(3);
  p.cost(2) = 0.0;
  p.blocks[0].F.push_back(Matrix::Zero(2, 2));
  const SdpResult r = solve(p);
  ASSERT_EQ(r.status, SdpStatus::kSolved);
  EXPECT_EQ(r.y(2), 0.0);
  EXPECT_NEAR(r.objective, 2.0, 1e-6);
  p.cost(2) = 1.0;  // cost on a free variable: min is -∞
  EXPECT_EQ(solve(p).status, SdpStatus::kUnbounded);
}

TEST_P(Sdp, MalformedInputNamesTheField) {
  SdpProblem p = hyperbola();
  p.blocks[0].F0(0, 1) = 2.0;  // not symmetric
  try {
    solve(p);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "sdp/hyperbola/F0");
  }
  p = hyperbola();
  p.blocks[0].F.pop_back();
  EXPECT_THROW(solve(p), Error);
  p = hyperbola();
  p.blocks[0].F[1](1, 1) = std::nan("");
  try {
    solve(p);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNonFinite);
    EXPECT_EQ(e.field(), "sdp/hyperbola/F2");
  }
  EXPECT_THROW(solve(SdpProblem{Vector::Ones(1), {}}), Error);
}

// CSDP's easy_sdp() reads ./param.csdp and prints; the wrapper does neither (nor on DSDP).
TEST_P(Sdp, IgnoresParamFileInCwdAndIsSilent) {
  char dir_template[] = "/tmp/ruio_sdp_XXXXXX";
  const char* dir = mkdtemp(dir_template);
  ASSERT_NE(dir, nullptr);
  char old_cwd[4096];
  ASSERT_NE(getcwd(old_cwd, sizeof(old_cwd)), nullptr);
  {
    std::ofstream param(std::string(dir) + "/param.csdp");
    param << "axtol=1.0e-1\natytol=1.0e-1\nobjtol=1.0e-1\npinftol=1.0e8\ndinftol=1.0e8\n"
             "maxiter=1\nminstepfrac=0.90\nmaxstepfrac=0.97\nminstepp=1.0e-8\nminstepd=1.0e-8\n"
             "usexzgap=1\ntweakgap=0\naffine=0\nprintlevel=5\nperturbobj=1\nfastmode=0\n";
  }
  ASSERT_EQ(chdir(dir), 0);
  testing::internal::CaptureStdout();
  const SdpResult r = solve(hyperbola());
  const std::string printed = testing::internal::GetCapturedStdout();
  ASSERT_EQ(chdir(old_cwd), 0);
  std::remove((std::string(dir) + "/param.csdp").c_str());
  rmdir(dir);
  EXPECT_EQ(printed, "");
  ASSERT_EQ(r.status, SdpStatus::kSolved);  // maxiter=1 would have failed
  EXPECT_NEAR(r.objective, 2.0, 1e-6);
}

// CSDP's op_o() keeps a static work pointer, DSDP a static event log: concurrent callers are
// serialised and get exactly the serial answers.
TEST_P(Sdp, ConcurrentCallersGetSerialResults) {
  std::vector<Matrix> As;
  for (unsigned s = 0; s < 40; ++s) As.push_back(randomSymmetric(6, 100 + s));
  std::vector<double> serial(As.size()), parallel(As.size());
  for (size_t i = 0; i < As.size(); ++i) serial[i] = solve(lambdaMax(As[i], -10)).y(0);
  auto work = [&](size_t first) {
    for (size_t i = first; i < As.size(); i += 2) parallel[i] = solve(lambdaMax(As[i], -10)).y(0);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (size_t i = 0; i < As.size(); ++i) EXPECT_EQ(serial[i], parallel[i]) << i;
}

INSTANTIATE_TEST_SUITE_P(Backends, Sdp, testing::ValuesIn(builtSdpBackends()),
                         [](const testing::TestParamInfo<SdpBackend>& info) { return std::string(toString(info.param)); });

// Names, the default, and errors naming `sdp` (or the field given) for unknown and unbuilt names.
TEST(SdpBackendChoice, NamesDefaultAndErrors) {
  const std::vector<SdpBackend> built = builtSdpBackends();
  ASSERT_FALSE(built.empty());
  EXPECT_EQ(defaultSdpBackend(), built.front());
  EXPECT_EQ(SdpOptions{}.backend, built.front());
  EXPECT_EQ(sdpBackendBuilt(SdpBackend::kCsdp), built.front() == SdpBackend::kCsdp);  // CSDP first when built
  for (SdpBackend b : built) EXPECT_EQ(sdpBackendFromString(toString(b)), b);
  try {
    sdpBackendFromString("mosek");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kConfig);
    EXPECT_EQ(e.field(), "sdp");
    EXPECT_NE(std::string(e.what()).find("expected csdp or dsdp"), std::string::npos) << e.what();
  }
  try {
    sdpBackendFromString("CSDP", "RESET_UIO_SDP");  // names are lower case
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "RESET_UIO_SDP");
  }
  for (SdpBackend b : {SdpBackend::kCsdp, SdpBackend::kDsdp}) {
    if (sdpBackendBuilt(b)) continue;
    EXPECT_THROW(sdpBackendFromString(toString(b)), Error);
    try {
      solveSdp(hyperbola(), on(b));
      FAIL() << "solved on the unbuilt " << toString(b);
    } catch (const Error& e) {
      EXPECT_EQ(e.field(), "sdp");
      EXPECT_NE(std::string(e.what()).find("not built in"), std::string::npos) << e.what();
    }
  }
}
