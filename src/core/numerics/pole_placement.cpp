#include "core/numerics/pole_placement.h"

#include <algorithm>
#include <string>

#include "reset_uio/core/common/errors.h"

extern "C" {
// SLICOT SB01BD: F such that A + B F has the eigenvalues WR + i WI (Varga 1981).
void sb01bd_(const char* dico, const int* n, const int* m, const int* np, const double* alpha,
             double* a, const int* lda, double* b, const int* ldb, double* wr, double* wi,
             int* nfp, int* nap, int* nup, double* f, const int* ldf, double* z, const int* ldz,
             const double* tol, double* dwork, const int* ldwork, int* iwarn, int* info, size_t);
}

namespace reset_uio {

PolePlacement placePolesDiscrete(const Matrix& A_in, const Matrix& B_in, const std::vector<double>& poles) {
  const int n = static_cast<int>(A_in.rows()), m = static_cast<int>(B_in.cols());
  requireShape(A_in, n, n, "pole A");
  requireShape(B_in, n, m, "pole B");
  if (static_cast<int>(poles.size()) != n)
    throw Error(ErrorKind::kSize, "poles", "needs " + std::to_string(n) + " eigenvalues, got " +
                                               std::to_string(poles.size()));
  Matrix A = A_in, B = B_in;  // SB01BD overwrites both
  std::vector<double> wr(poles), wi(n, 0.0), dwork(std::max({1, 5 * m, 5 * n, 2 * n + 4 * m}) * 2);
  const double alpha = 0.0;  // discrete: eigenvalues of modulus < α are kept; α = 0 keeps none
  const double tol = 0.0;    // SLICOT's default tolerance
  const int ldf = std::max(1, m), ldwork = static_cast<int>(dwork.size());
  int nfp = 0, nap = 0, nup = 0, iwarn = 0, info = 0;
  Matrix F = Matrix::Zero(m, n), Z(n, n);
  sb01bd_("D", &n, &m, &n, &alpha, A.data(), &n, B.data(), &n, wr.data(), wi.data(), &nfp, &nap,
          &nup, F.data(), &ldf, Z.data(), &n, &tol, dwork.data(), &ldwork, &iwarn, &info, 1);
  if (info != 0)
    throw Error(ErrorKind::kSolver, "pole placement",
                "SLICOT SB01BD failed (INFO = " + std::to_string(info) + ")");
  return {F, nap, nup, iwarn};
}

}  // namespace reset_uio
