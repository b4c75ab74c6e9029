// Continuous and discrete (Stein) Lyapunov solvers (SLICOT SB03MD) against independent
// computations: the Kronecker-product linear system, closed forms, Van Loan's Gramian
// (metrics.h) and the series Σ_k Aᵏ Q Aᵏᵀ.
#include <gtest/gtest.h>

#include <unsupported/Eigen/KroneckerProduct>
#include <unsupported/Eigen/MatrixFunctions>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/lyapunov.h"
#include "reset_uio/core/numerics/metrics.h"

namespace reset_uio {
namespace {

// vec(A X + X Aᵀ) = (I ⊗ A + A ⊗ I) vec X, solved densely (independent of Schur methods).
Matrix kroneckerLyapunov(const Matrix& A, const Matrix& Q) {
  const long n = A.rows();
  const Matrix I = Matrix::Identity(n, n);
  const Matrix T = Eigen::kroneckerProduct(I, A) + Eigen::kroneckerProduct(A, I);
  const Matrix minusQ = -Q;
  const Vector x = T.fullPivLu().solve(Eigen::Map<const Vector>(minusQ.data(), n * n));
  return Eigen::Map<const Matrix>(x.data(), n, n);
}

Matrix randomSymmetric(int n, unsigned seed) {
  std::srand(seed);
  const Matrix R = Matrix::Random(n, n);
  return R * R.transpose() + Matrix::Identity(n, n);
}

Matrix paperA() {
  Matrix A(3, 3);
  A << -1, 1, 0, -1, 0, 0, 0, -1, -1;
  return A;
}

TEST(Lyapunov, MatchesKroneckerSolveBothForms) {
  std::srand(7);
  const Matrix A = Matrix::Random(5, 5) - 3.0 * Matrix::Identity(5, 5);
  const Matrix Q = randomSymmetric(5, 11);
  const LyapunovSolution s = solveLyapunov(A, Q);
  const Matrix Xk = kroneckerLyapunov(A, Q);
  EXPECT_LT((s.X - Xk).norm(), 1e-11 * Xk.norm());
  EXPECT_LT(s.residual, 1e-13);
  const LyapunovSolution t = solveLyapunovTransposed(A, Q);  // AᵀX + XA + Q = 0
  const Matrix Xt = kroneckerLyapunov(A.transpose(), Q);
  EXPECT_LT((t.X - Xt).norm(), 1e-11 * Xt.norm());
  EXPECT_LT((t.X - t.X.transpose()).norm(), 1e-14 * t.X.norm());
}

TEST(Lyapunov, DiagonalClosedForm) {
  // A = diag(a): X_ij = -Q_ij / (a_i + a_j).
  const Vector a = (Vector(4) << -0.5, -1.0, -2.0, -7.0).finished();
  const Matrix Q = randomSymmetric(4, 3);
  const Matrix X = solveLyapunov(a.asDiagonal(), Q).X;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(X(i, j), -Q(i, j) / (a(i) + a(j)), 1e-13);
}

TEST(Lyapunov, MatchesVanLoanGramianOfPaperA) {
  // AᵀX + XA + I = 0 ⇔ X = ∫₀^∞ e^{Aᵀs} e^{As} ds = Σₖ (Φᵏ)ᵀ W(h) Φᵏ with Φ = e^{Ah} and
  // W(h) = errorGramian(A, h) (Van Loan's block exponential, accurate for short h);
  // 400 steps of 0.25 s: the tail beyond 100 s is below e^{-100}.
  const Matrix A = paperA();
  const Matrix X = solveLyapunovTransposed(A, Matrix::Identity(3, 3)).X;
  const Matrix Wh = errorGramian(A, 0.25), Phi = (0.25 * A).exp();
  Matrix W = Matrix::Zero(3, 3), Phik = Matrix::Identity(3, 3);
  for (int k = 0; k < 400; ++k, Phik = Phi * Phik) W += Phik.transpose() * Wh * Phik;
  EXPECT_LT((X - W).norm(), 1e-9 * X.norm());
}

TEST(Lyapunov, UnstableButRegularEquationIsSolved) {
  // λ(A) = {1, 2}: no λᵢ + λⱼ = 0, so the solution is unique (and indefinite).
  Matrix A(2, 2);
  A << 1, 1, 0, 2;
  const Matrix Q = Matrix::Identity(2, 2);
  EXPECT_LT((solveLyapunov(A, Q).X - kroneckerLyapunov(A, Q)).norm(), 1e-12);
}

TEST(Lyapunov, SingularEquationIsAnError) {
  // λ(A) = {1, -1}: λ₁ + λ₂ = 0, A X + X Aᵀ is singular.
  Matrix A(2, 2);
  A << 1, 0, 0, -1;
  try {
    solveLyapunov(A, Matrix::Identity(2, 2), "test");
    FAIL() << "expected Error";
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kSolver);
    EXPECT_EQ(err.field().rfind("test", 0), 0u) << err.what();
  }
}

TEST(Lyapunov, BadInputsNameTheField) {
  try {
    solveLyapunov(Matrix::Identity(2, 3), Matrix::Identity(2, 2), "L");
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kSize);
    EXPECT_EQ(err.field(), "L A");
  }
  try {
    solveLyapunov(-Matrix::Identity(2, 2), Matrix::Identity(3, 3), "L");
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.field(), "L Q");
  }
  Matrix Q(2, 2);
  Q << 1, 2, 0, 1;
  try {
    solveLyapunovTransposed(-Matrix::Identity(2, 2), Q, "L");
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.field(), "L Q");
    EXPECT_NE(std::string(err.what()).find("symmetric"), std::string::npos);
  }
  Matrix Anan = -Matrix::Identity(2, 2);
  Anan(0, 1) = std::nan("");
  EXPECT_THROW(solveLyapunov(Anan, Matrix::Identity(2, 2)), Error);
}

TEST(DiscreteLyapunov, MatchesKroneckerAndTheSeries) {
  std::srand(3);
  const Matrix A = 0.4 * Matrix::Random(4, 4);  // ‖A‖ < 1: Schur stable
  const Matrix Q = randomSymmetric(4, 5);
  const LyapunovSolution s = solveDiscreteLyapunov(A, Q);
  // vec(A X Aᵀ) = (A ⊗ A) vec X: (I - A ⊗ A) vec X = vec Q.
  const Matrix T = Matrix::Identity(16, 16) - Eigen::kroneckerProduct(A, A);
  const Vector x = T.fullPivLu().solve(Eigen::Map<const Vector>(Q.data(), 16));
  EXPECT_LT((s.X - Eigen::Map<const Matrix>(x.data(), 4, 4)).norm(), 1e-12 * s.X.norm());
  Matrix series = Matrix::Zero(4, 4), Ak = Matrix::Identity(4, 4);
  for (int k = 0; k < 400; ++k, Ak = A * Ak) series += Ak * Q * Ak.transpose();
  EXPECT_LT((s.X - series).norm(), 1e-10 * s.X.norm());
  EXPECT_LT(s.residual, kLyapunovResidualTolerance);
  // Scalar closed form: X = q / (1 - a²).
  EXPECT_NEAR(solveDiscreteLyapunov(Matrix::Constant(1, 1, 0.9), Matrix::Constant(1, 1, 2.0)).X(0, 0),
              2.0 / (1.0 - 0.81), 1e-12);
}

TEST(DiscreteLyapunov, SingularEquationAndBadInputsAreErrors) {
  // λ(A) = {2, 0.5}: λ₁ λ₂ = 1, A X Aᵀ - X is singular.
  Matrix A(2, 2);
  A << 2, 0, 0, 0.5;
  try {
    solveDiscreteLyapunov(A, Matrix::Identity(2, 2), "S");
    FAIL() << "expected Error";
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kSolver);
    EXPECT_EQ(err.field().rfind("S", 0), 0u) << err.what();
    EXPECT_NE(std::string(err.what()).find("Stein"), std::string::npos) << err.what();
  }
  try {
    solveDiscreteLyapunov(0.5 * Matrix::Identity(2, 2), Matrix::Identity(3, 3), "S");
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.field(), "S Q");
  }
}

}  // namespace
}  // namespace reset_uio
