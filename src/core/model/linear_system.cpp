#include "reset_uio/core/model/linear_system.h"

#include <Eigen/Eigenvalues>
#include <complex>
#include <functional>
#include <limits>
#include <sstream>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

void requireShape(const Matrix& M, long rows, long cols, const std::string& name) {
  if ((rows >= 0 && M.rows() != rows) || (cols >= 0 && M.cols() != cols)) {
    std::ostringstream msg;
    msg << "expected " << (rows >= 0 ? std::to_string(rows) : "any") << "x"
        << (cols >= 0 ? std::to_string(cols) : "any") << ", got " << M.rows() << "x" << M.cols();
    throw Error(ErrorKind::kSize, name, msg.str());
  }
}

void requireFinite(const Matrix& M, const std::string& name) {
  for (long i = 0; i < M.rows(); ++i)
    for (long j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j)))
        throw Error(ErrorKind::kNonFinite, name,
                    "entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                        ") is not a finite number");
}

void requireFinite(const Vector& v, const std::string& name) {
  requireFinite(Matrix(v), name);
}

void LinearSystem::validate() const {
  if (A.rows() < 1) throw Error(ErrorKind::kSize, "A", "must be a non-empty square matrix");
  const long nx = A.rows();
  requireShape(A, nx, nx, "A");
  requireShape(B, nx, -1, "B");
  requireShape(C, -1, nx, "C");
  requireShape(D, nx, -1, "D");
  if (C.rows() < 1) throw Error(ErrorKind::kSize, "C", "needs at least one output row");
  requireFinite(A, "A");
  requireFinite(B, "B");
  requireFinite(C, "C");
  requireFinite(D, "D");
}

int numericalRank(const Matrix& M) {
  if (M.size() == 0) return 0;
  Eigen::JacobiSVD<Matrix> svd(M);
  const auto& sv = svd.singularValues();
  const double tol = static_cast<double>(std::max(M.rows(), M.cols())) *
                     std::numeric_limits<double>::epsilon() * (sv.size() ? sv(0) : 0.0);
  int rank = 0;
  for (long i = 0; i < sv.size(); ++i) rank += sv(i) > tol ? 1 : 0;
  return rank;
}

double spectralAbscissa(const Matrix& M) {
  return Eigen::EigenSolver<Matrix>(M, false).eigenvalues().real().maxCoeff();
}

bool isHurwitz(const Matrix& M) { return spectralAbscissa(M) < 0.0; }

double spectralRadius(const Matrix& M) {
  if (M.size() == 0) return 0.0;
  if (!M.allFinite()) return std::numeric_limits<double>::infinity();
  return Eigen::EigenSolver<Matrix>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

bool isSchur(const Matrix& M) { return spectralRadius(M) < 1.0; }

namespace {

// rank([λI - A; C]) < n for some eigenvalue λ of A that `unstable` selects (PBH).
bool hasHiddenMode(const Matrix& A, const Matrix& C,
                   const std::function<bool(std::complex<double>)>& unstable) {
  const long nx = A.rows();
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
  for (long k = 0; k < lambda.size(); ++k) {
    if (!unstable(lambda(k))) continue;  // stable modes need not be observable
    Eigen::MatrixXcd pbh(nx + C.rows(), nx);  // PBH: [λI - A; C]
    pbh.topRows(nx) = lambda(k) * Eigen::MatrixXcd::Identity(nx, nx) - A.cast<std::complex<double>>();
    pbh.bottomRows(C.rows()) = C.cast<std::complex<double>>();
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(pbh);
    const auto& sv = svd.singularValues();
    const double tol = 1e-9 * std::max(1.0, sv(0));
    if (sv(nx - 1) <= tol) return true;
  }
  return false;
}

}  // namespace

bool isDetectable(const Matrix& A, const Matrix& C) {
  return !hasHiddenMode(A, C, [](std::complex<double> l) { return l.real() >= -1e-12; });
}

bool isDetectableDiscrete(const Matrix& A, const Matrix& C) {
  return !hasHiddenMode(A, C, [](std::complex<double> l) { return std::abs(l) >= 1.0 - 1e-12; });
}

}  // namespace reset_uio
