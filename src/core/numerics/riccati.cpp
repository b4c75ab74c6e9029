#include "core/numerics/riccati.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <vector>

#include "reset_uio/core/common/errors.h"

extern "C" {
// SLICOT SB02MD: solves Q + AᵀX + XA - XGX = 0 (DICO = 'C') by the Schur vectors of the
// Hamiltonian (Laub 1979). Fortran calling convention with hidden string lengths.
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g,
             const int* ldg, double* q, const int* ldq, double* rcond, double* wr, double* wi,
             double* s, const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, size_t, size_t, size_t, size_t, size_t);
// SLICOT SB02OD: the CARE or (DICO = 'D') the DARE X = AᵀXA - (L + AᵀXB)(R + BᵀXB)⁻¹(L + AᵀXB)ᵀ + Q
// by the generalised Schur form of the extended (2n+m) pencil (Van Dooren 1981).
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo,
             const char* jobl, const char* sort, const int* n, const int* m, const int* p,
             const double* a, const int* lda, const double* b, const int* ldb, const double* q,
             const int* ldq, const double* r, const int* ldr, const double* l, const int* ldl,
             double* rcond, double* x, const int* ldx, double* alfar, double* alfai, double* beta,
             double* s, const int* lds, double* t, const int* ldt, double* u, const int* ldu,
             const double* tol, int* iwork, double* dwork, const int* ldwork, int* bwork,
             int* info, size_t, size_t, size_t, size_t, size_t, size_t);
}

namespace reset_uio {

CareSolution solveCare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  const int n = static_cast<int>(A.rows());
  requireShape(A, n, n, "CARE A");
  requireShape(B, n, -1, "CARE B");
  requireShape(Q, n, n, "CARE Q");
  requireShape(R, B.cols(), B.cols(), "CARE R");
  Eigen::LLT<Matrix> r_chol(0.5 * (R + R.transpose()));
  if (r_chol.info() != Eigen::Success)
    throw Error(ErrorKind::kRiccati, "R", "must be symmetric positive definite");

  Matrix a = A;
  Matrix g = B * r_chol.solve(B.transpose());  // G = B R⁻¹ Bᵀ
  Matrix q = 0.5 * (Q + Q.transpose());
  const int n2 = 2 * n, ldwork = std::max(2, 6 * n);
  std::vector<double> wr(n2), wi(n2), s(n2 * n2), u(n2 * n2), dwork(ldwork);
  std::vector<int> iwork(n2), bwork(n2);
  double rcond = 0.0;
  int info = 0;
  sb02md_("C", "D", "U", "G", "S", &n, a.data(), &n, g.data(), &n, q.data(), &n, &rcond,
          wr.data(), wi.data(), s.data(), &n2, u.data(), &n2, iwork.data(), dwork.data(),
          &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1);
  if (info != 0)
    throw Error(ErrorKind::kRiccati, "CARE",
                "SLICOT SB02MD failed (INFO = " + std::to_string(info) +
                    "): no stabilising solution (is the pair stabilisable/detectable?)");

  CareSolution sol;
  sol.X = 0.5 * (q + q.transpose());
  const Matrix G = B * r_chol.solve(B.transpose());
  const Matrix res = A.transpose() * sol.X + sol.X * A - sol.X * G * sol.X + Q;
  sol.residual = res.norm() / std::max(1.0, sol.X.norm());
  if (!(sol.residual < 1e-8))
    throw Error(ErrorKind::kRiccati, "CARE",
                "residual " + std::to_string(sol.residual) + " too large (ill-conditioned problem)");
  return sol;
}

namespace {

// SB02OD on the DARE with cross term S (jobl 'N') or without (jobl 'Z', S unused); R is
// only required symmetric here, the callers check its definiteness.
Matrix sb02odDare(const Matrix& A, const Matrix& B, const Matrix& Qs, const Matrix& Rs,
                  const Matrix& S, const char* jobl) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  const int n2 = 2 * n, ld_st = std::max(1, n2 + m), zero_p = 0;
  const int ldwork = std::max({7 * (n2 + 1) + 16, 16 * n, n2 + m, 3 * m, 1}) * 4;
  std::vector<double> alfar(n2), alfai(n2), beta(n2), s(ld_st * ld_st), t(ld_st * n2),
      u(std::max(1, n2) * n2), dwork(ldwork);
  const bool cross = jobl[0] == 'N';
  const Matrix l = cross ? S : Matrix::Zero(1, 1);
  const int ldl = cross ? std::max(1, n) : 1;
  std::vector<int> iwork(std::max({1, m, n2})), bwork(n2);
  Matrix X = Matrix::Zero(n, n);
  double rcond = 0.0, tol = 0.0;
  int info = 0;
  const int ldu = std::max(1, n2);
  sb02od_("D", "B", "N", "U", jobl, "S", &n, &m, &zero_p, A.data(), &n, B.data(), &n, Qs.data(),
          &n, Rs.data(), &m, l.data(), &ldl, &rcond, X.data(), &n, alfar.data(), alfai.data(),
          beta.data(), s.data(), &ld_st, t.data(), &ld_st, u.data(), &ldu, &tol, iwork.data(),
          dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info != 0)
    throw Error(ErrorKind::kRiccati, "DARE",
                "SLICOT SB02OD failed (INFO = " + std::to_string(info) +
                    "): no stabilising solution (is the pair stabilisable/detectable?)");
  return 0.5 * (X + X.transpose());
}

// ‖AᵀXA - (AᵀXB + S)(R + BᵀXB)⁻¹(AᵀXB + S)ᵀ + Q - X‖_F / max(1, ‖X‖_F), refused above 1e-8.
DareSolution checkedDare(const Matrix& A, const Matrix& B, const Matrix& Qs, const Matrix& Rs,
                         const Matrix& S, Matrix X) {
  DareSolution sol;
  sol.X = std::move(X);
  const Matrix AXB = A.transpose() * sol.X * B + S;
  const Matrix res = A.transpose() * sol.X * A -
                     AXB * (Rs + B.transpose() * sol.X * B).ldlt().solve(AXB.transpose()) + Qs - sol.X;
  sol.residual = res.norm() / std::max(1.0, sol.X.norm());
  if (!(sol.residual < 1e-8))
    throw Error(ErrorKind::kRiccati, "DARE",
                "residual " + std::to_string(sol.residual) + " too large (ill-conditioned problem)");
  return sol;
}

}  // namespace

DareSolution solveDare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  requireShape(A, n, n, "DARE A");
  requireShape(B, n, -1, "DARE B");
  requireShape(Q, n, n, "DARE Q");
  requireShape(R, m, m, "DARE R");
  const Matrix Rs = 0.5 * (R + R.transpose()), Qs = 0.5 * (Q + Q.transpose());
  if (Eigen::LLT<Matrix>(Rs).info() != Eigen::Success)
    throw Error(ErrorKind::kRiccati, "R", "must be symmetric positive definite");
  const Matrix S = Matrix::Zero(n, m);
  return checkedDare(A, B, Qs, Rs, S, sb02odDare(A, B, Qs, Rs, S, "Z"));
}

DareSolution solveDare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                       const Matrix& S) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  requireShape(A, n, n, "DARE A");
  requireShape(B, n, -1, "DARE B");
  requireShape(Q, n, n, "DARE Q");
  requireShape(R, m, m, "DARE R");
  requireShape(S, n, m, "DARE S");
  const Matrix Rs = 0.5 * (R + R.transpose()), Qs = 0.5 * (Q + Q.transpose());
  // R ⪰ 0 (may be singular: the extended pencil of JOBB = 'B' only needs R + BᵀXB > 0).
  const double r_scale = std::max(1.0, Rs.norm());
  if (m > 0 && Eigen::SelfAdjointEigenSolver<Matrix>(Rs, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() <
                   -1e-12 * r_scale)
    throw Error(ErrorKind::kRiccati, "R", "must be symmetric positive semidefinite");
  return checkedDare(A, B, Qs, Rs, S, sb02odDare(A, B, Qs, Rs, S, "N"));
}

}  // namespace reset_uio
