#include "core/numerics/lyapunov.h"

#include <algorithm>
#include <vector>

#include "reset_uio/core/common/errors.h"

extern "C" {
// SLICOT SB03MD: solves op(A)ᵀX + X op(A) = scale·C (DICO = 'C') or op(A)ᵀ X op(A) - X =
// scale·C (DICO = 'D') by Bartels–Stewart on the real Schur form of A. Fortran calling convention, column-major, hidden string lengths.
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana,
             const int* n, double* a, const int* lda, double* u, const int* ldu, double* c,
             const int* ldc, double* scale, double* sep, double* ferr, double* wr, double* wi,
             int* iwork, double* dwork, const int* ldwork, int* info, size_t, size_t, size_t,
             size_t);
}

namespace reset_uio {
namespace {

// dico 'C': solves op(A)ᵀX + X op(A) + Q = 0; trana = 'N' gives AᵀX + XA, 'T' gives AX + XAᵀ.
// dico 'D': solves op(A)ᵀ X op(A) - X + Q = 0; trana = 'T' gives A X Aᵀ - X.
LyapunovSolution solveSb03md(const Matrix& A, const Matrix& Q, const char* dico, const char* trana,
                             const std::string& name) {
  const int n = static_cast<int>(A.rows());
  requireShape(A, n, n, name + " A");
  requireShape(Q, n, n, name + " Q");
  requireFinite(A, name + " A");
  requireFinite(Q, name + " Q");
  LyapunovSolution sol;
  if (n == 0) return sol;
  const double asym = (Q - Q.transpose()).norm();
  if (asym > 1e-10 * std::max(1.0, Q.norm()))
    throw Error(ErrorKind::kSize, name + " Q",
                "must be symmetric (‖Q - Qᵀ‖_F = " + std::to_string(asym) + ")");

  Matrix a = A;                               // overwritten by the Schur form
  Matrix c = -0.5 * (Q + Q.transpose());      // right-hand side C = -Q, overwritten by X
  Matrix u(n, n);
  const int ldwork = std::max({1, n * n, 3 * n}) + 8 * n;  // ≥ max(N², 3N) (FACT = 'N')
  std::vector<double> wr(n), wi(n), dwork(ldwork);
  std::vector<int> iwork(n * n);
  double scale = 1.0, sep = 0.0, ferr = 0.0;
  int info = 0;
  sb03md_(dico, "X", "N", trana, &n, a.data(), &n, u.data(), &n, c.data(), &n, &scale, &sep,
          &ferr, wr.data(), wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  const bool discrete = dico[0] == 'D';
  if (info == n + 1)
    throw Error(ErrorKind::kSolver, name + " A",
                discrete ? "the Stein equation is (nearly) singular: A has eigenvalues with "
                           "λᵢ λⱼ ≈ 1 (SLICOT SB03MD INFO = N+1); is A Schur stable?"
                         : "the Lyapunov equation is (nearly) singular: A has eigenvalues with "
                           "λᵢ + λⱼ ≈ 0 (SLICOT SB03MD INFO = N+1); is A Hurwitz?");
  if (info != 0)
    throw Error(ErrorKind::kSolver, name,
                "SLICOT SB03MD failed (INFO = " + std::to_string(info) + ")");
  if (!(scale > 0.0))
    throw Error(ErrorKind::kSolver, name, "SLICOT SB03MD returned scale = 0 (overflow)");

  sol.X = c / scale;                          // SB03MD solves with scale·C
  sol.X = 0.5 * (sol.X + sol.X.transpose());
  Matrix R;
  double denom = 0.0;
  if (discrete) {  // trana 'T' only: A X Aᵀ - X + Q
    R = A * sol.X * A.transpose() - sol.X + Q;
    denom = (A.squaredNorm() + 1.0) * sol.X.norm() + Q.norm();
  } else {
    R = (trana[0] == 'N') ? Matrix(A.transpose() * sol.X + sol.X * A + Q)
                          : Matrix(A * sol.X + sol.X * A.transpose() + Q);
    denom = 2.0 * A.norm() * sol.X.norm() + Q.norm();
  }
  sol.residual = denom > 0.0 ? R.norm() / denom : R.norm();
  if (!(sol.residual < kLyapunovResidualTolerance))
    throw Error(ErrorKind::kSolver, name,
                "residual " + std::to_string(sol.residual) +
                    " too large (ill-conditioned Lyapunov equation)");
  return sol;
}

}  // namespace

LyapunovSolution solveLyapunov(const Matrix& A, const Matrix& Q, const std::string& name) {
  return solveSb03md(A, Q, "C", "T", name);  // op(A) = Aᵀ: A X + X Aᵀ + Q = 0
}

LyapunovSolution solveLyapunovTransposed(const Matrix& A, const Matrix& Q,
                                         const std::string& name) {
  return solveSb03md(A, Q, "C", "N", name);  // op(A) = A: Aᵀ X + X A + Q = 0
}

LyapunovSolution solveDiscreteLyapunov(const Matrix& A, const Matrix& Q, const std::string& name) {
  return solveSb03md(A, Q, "D", "T", name);  // op(A) = Aᵀ: A X Aᵀ - X + Q = 0
}

}  // namespace reset_uio
