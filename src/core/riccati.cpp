#include "reset_uio/core/riccati.h"

#include <vector>

#include "reset_uio/core/errors.h"

extern "C" {
// SLICOT SB02MD: solves Q + AᵀX + XA - XGX = 0 (DICO = 'C') by the Schur vectors of the
// Hamiltonian (Laub 1979). Fortran calling convention with hidden string lengths.
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g,
             const int* ldg, double* q, const int* ldq, double* rcond, double* wr, double* wi,
             double* s, const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, size_t, size_t, size_t, size_t, size_t);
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

}  // namespace reset_uio
