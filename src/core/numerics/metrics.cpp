#include "reset_uio/core/numerics/metrics.h"

#include <unsupported/Eigen/MatrixFunctions>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

Matrix errorGramian(const Matrix& N, double h) {
  return weightedGramian(N, Matrix::Identity(N.rows(), N.rows()), h);
}

Matrix weightedGramian(const Matrix& N, const Matrix& Q, double h) {
  // Van Loan's block exponential grows like e^{|λ|h} in its -Nᵀ block: for a long segment
  // compute W(h/2^k) and double it back, W(2s) = W(s) + Φ(s)ᵀ W(s) Φ(s), Φ(s) = e^{Ns}.
  const double scale = h * std::max(1.0, N.cwiseAbs().rowwise().sum().maxCoeff());
  if (scale > 4.0) {
    const int k = static_cast<int>(std::ceil(std::log2(scale / 4.0)));
    const double s = std::ldexp(h, -k);
    Matrix W = weightedGramian(N, Q, s), Phi = (N * s).exp();
    for (int i = 0; i < k; ++i) {
      W += Phi.transpose() * W * Phi;
      Phi = Phi * Phi;
    }
    return W;
  }
  // Van Loan (1978): exp([[-Nᵀ, Q], [0, N]] h) = [[·, F12], [0, e^{Nh}]], W = e^{Nh}ᵀ F12.
  const long n = N.rows();
  Matrix big = Matrix::Zero(2 * n, 2 * n);
  big.topLeftCorner(n, n) = -N.transpose() * h;
  big.topRightCorner(n, n) = Q * h;
  big.bottomRightCorner(n, n) = N * h;
  const Matrix ex = big.exp();
  const Matrix W = ex.bottomRightCorner(n, n).transpose() * ex.topRightCorner(n, n);
  return 0.5 * (W + W.transpose());
}

ErrorMetrics::ErrorMetrics(const Matrix& N, SettlingOptions options) : N_(N), options_(options) {
  if (!(options_.threshold > 0.0))
    throw Error(ErrorKind::kConfig, "settling threshold", "must be > 0");
}

double ErrorMetrics::threshold(const Vector& e0) {
  if (abs_threshold_ < 0.0)  // fixed at the first segment: relative to ‖e(0)‖₂
    abs_threshold_ = options_.relative ? options_.threshold * e0.norm() : options_.threshold;
  return abs_threshold_;
}

void ErrorMetrics::addFlow(double t, const Vector& e0, double h) {
  if (h <= 0.0) return;
  if (h != cached_h_) {
    cached_W_ = errorGramian(N_, h);
    cached_Phi_ = (N_ * h).exp();
    cached_h_ = h;
  }
  l2_squared_ += std::max(0.0, e0.dot(cached_W_ * e0));  // ∫₀ʰ eᵀe = e₀ᵀ W(h) e₀
  const double thr = threshold(e0);
  const double n0 = e0.norm(), n1 = (cached_Phi_ * e0).norm();
  if (n1 > thr) {
    settling_ = t + h;
  } else if (n0 > thr) {  // the last downward crossing of the band inside this segment
    double a = 0.0, b = h;
    while (b - a > 1e-10) {
      const double mid = 0.5 * (a + b);
      (((N_ * mid).exp() * e0).norm() > thr ? a : b) = mid;
    }
    settling_ = std::max(settling_, t + a);
  }
}

double ErrorMetrics::l2Norm() const { return std::sqrt(l2_squared_); }

}  // namespace reset_uio
