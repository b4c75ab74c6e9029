#include "reset_uio/core/numerics/discretization.h"

#include <unsupported/Eigen/MatrixFunctions>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

DiscreteStep discretize(const Matrix& A, const Matrix& B, double h) {
  if (!(h >= 0.0) || !std::isfinite(h))
    throw Error(ErrorKind::kInput, "dt", "step must be finite and >= 0");
  const long n = A.rows(), k = B.cols();
  DiscreteStep step;
  step.h = h;
  if (h == 0.0) {
    step.Phi = Matrix::Identity(n, n);
    step.Gamma0 = step.Gamma1 = Matrix::Zero(n, k);
    return step;
  }
  // exp([[A, B, 0], [0, 0, I], [0, 0, 0]] h): the (1,2) block is Γ₀ and the (1,3) block
  // is ∫₀ʰ e^{A(h-s)} B s ds, the response to w's ramp of unit slope.
  Matrix big = Matrix::Zero(n + 2 * k, n + 2 * k);
  big.topLeftCorner(n, n) = A * h;
  big.block(0, n, n, k) = B * h;
  big.block(n, n + k, k, k) = Matrix::Identity(k, k);
  const Matrix ex = big.exp();
  step.Phi = ex.topLeftCorner(n, n);
  step.Gamma0 = ex.block(0, n, n, k);
  step.Gamma1 = ex.block(0, n + k, n, k);  // = (1/h)∫ e^{A(h-s)} B s ds (the h's cancel)
  return step;
}

LinearSystem zohDiscretize(const LinearSystem& sys, double h) {
  sys.validate();
  if (!(h > 0.0) || !std::isfinite(h)) throw Error(ErrorKind::kInput, "h", "sample period must be finite and > 0");
  Matrix BD(sys.n(), sys.q() + sys.m());
  BD << sys.B, sys.D;
  const DiscreteStep step = discretize(sys.A, BD, h);  // Φ = e^{Ah}, Γ₀ = ∫₀ʰ e^{As}ds [B D]
  return {step.Phi, step.Gamma0.leftCols(sys.q()), sys.C, step.Gamma0.rightCols(sys.m())};
}

const DiscreteStep& CachedDiscretizer::step(double h) {
  if (!valid_ || std::abs(h - cached_.h) > 1e-12 * std::max(1.0, std::abs(h))) {
    cached_ = discretize(A_, B_, h);
    valid_ = true;
  }
  return cached_;
}

}  // namespace reset_uio
