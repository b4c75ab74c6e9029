// The paper's printed P, F, A_R (λ_f = 1.1, λ_j = 0.8, τ_j = 1, τ_f = 1) against Theorem 1,
// checked by eigenvalues independently of the SDP code.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "paper_fixture.h"
#include "reset_uio/core/observer/reset_observer.h"

using namespace reset_uio;

namespace {
Vector eigs(const Matrix& S) {
  return Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (S + S.transpose())).eigenvalues();
}
}  // namespace

TEST(PaperDesign, SatisfiesLmiStab1) {
  const ObserverConfig c = test::paperObserver();
  const Matrix& P = c.reset.P;
  const Matrix lmi1 = c.cuio.N.transpose() * P + P * c.cuio.N + 1.1 * P + c.reset.F;  // (LMI-stab1)
  EXPECT_LT(eigs(lmi1).maxCoeff(), 0.0);
  EXPECT_GT(eigs(P).minCoeff(), 0.0);
}

TEST(PaperDesign, SatisfiesLmiStab2) {
  const ObserverConfig c = test::paperObserver();
  const Matrix& P = c.reset.P;
  const Matrix Q = P * c.reset.A_R;  // change of variable Q = P A_R
  const Matrix off = Q - Q * c.cuio.M + P * c.cuio.M;
  Matrix lmi2(6, 6);  // (LMI-stab2)
  lmi2 << 0.8 * P + 1.0 * c.reset.F, off.transpose(), off, P;
  // ≥ 0 up to the paper's 4-decimal rounding of P, F and A_R.
  EXPECT_GT(eigs(lmi2).minCoeff(), -1e-3);
  // Equivalently HᵀPH - λ_j P - τ_j F ≤ 0 (LMI-2-S-pro).
  const Matrix H = jumpMatrixH(c.reset.A_R, c.cuio.M);
  EXPECT_LT(eigs(H.transpose() * P * H - 0.8 * P - c.reset.F).maxCoeff(), 1e-3);
}

TEST(PaperDesign, FIsIndefinite) {
  const Vector f = eigs(test::paperObserver().reset.F);
  EXPECT_LT(f.minCoeff(), 0.0);
  EXPECT_GT(f.maxCoeff(), 0.0);
}
