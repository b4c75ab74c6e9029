#include "reset_uio/core/runtime/interval_inflation.h"

#include <algorithm>
#include <cmath>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/lyapunov.h"
#include "reset_uio/core/observer/reset_observer.h"

namespace reset_uio {

namespace {

constexpr double kFadingDecayShare = 0.25;  // 1/T_f = |α(N)| / 4
constexpr double kTailContraction = 0.5;    // ‖e^{T1/T_f} |e^{N T1}|‖_∞ ≤ this on [0, T1]
constexpr long kQuadratureSteps = 4000;     // per [0, T1]
constexpr double kQuadratureMargin = 1.02;  // the trapezoid rule on |·| (kinks at zeros)
constexpr double kSameStep = 1e-12;         // relative: a cached e^{-dt/T} is reused (as CachedDiscretizer)

bool sameStep(double dt, double cached) { return std::abs(dt - cached) <= kSameStep * cached; }

// The std of the second divided difference of three samples with white noise of std 1:
// y'' ≈ 2 [(y_k - y_{k-1}) / h1 - (y_{k-1} - y_{k-2}) / h2] / (h1 + h2)  (√6 / h² at h1 = h2).
double curvatureNoiseStd(double h1, double h2) {
  const double a = 2.0 / (h1 * (h1 + h2)), b = 2.0 / (h1 * h2), c = 2.0 / (h2 * (h1 + h2));
  return std::sqrt(a * a + b * b + c * c);
}

}  // namespace

Matrix fadingGain(const Matrix& N, const Matrix& L, double T_f) {
  const double alpha = spectralAbscissa(N);
  if (!(std::isfinite(alpha) && alpha < 0.0 && 1.0 / T_f < -alpha))
    throw Error(ErrorKind::kNotHurwitz, "N", "the interval's sampling term needs N Hurwitz");
  const long n = N.rows();
  const Matrix none = Matrix::Zero(n, 0);
  // [0, T1] long enough that the tail contracts: with A = e^{T1/T_f} |e^{N T1}| ≥ 0,
  // ∫_{T1}^∞ ≤ A G_f, so G_f ≤ (I - A)⁻¹ G_[0,T1] (a Neumann series of A ≥ 0, ‖A‖_∞ < 1).
  double T1 = 1.0 / -alpha;
  Matrix A;
  for (int i = 0;; ++i) {
    A = std::exp(T1 / T_f) * discretize(N, none, T1).Phi.cwiseAbs();
    if (A.cwiseAbs().rowwise().sum().maxCoeff() <= kTailContraction) break;
    if (i == 40) throw Error(ErrorKind::kNotHurwitz, "N", "the interval's sampling gain does not converge");
    T1 *= 2.0;
  }
  const double ds = T1 / static_cast<double>(kQuadratureSteps);
  const Matrix step = discretize(N, none, ds).Phi;
  Matrix flowed = L, G = 0.5 * L.cwiseAbs(), work;  // flowed = e^{N s} L on the grid
  for (long i = 1; i <= kQuadratureSteps; ++i) {
    work.noalias() = step * flowed;
    flowed.swap(work);
    const double w = (i == kQuadratureSteps ? 0.5 : 1.0) * std::exp(static_cast<double>(i) * ds / T_f);
    G += w * flowed.cwiseAbs();
  }
  G *= ds * kQuadratureMargin;
  return (Matrix::Identity(n, n) - A).inverse() * G;  // (I - A)⁻¹ ≥ 0: the tail folded in
}

SamplingErrorBound::SamplingErrorBound(const ObserverConfig& config) {
  const Matrix& N = config.cuio.N;
  const long n = N.rows(), p = config.plant.p();
  delta_ = Vector::Zero(p);
  delta_bar_ = Vector::Zero(p);
  recent_ = Matrix::Zero(p, kRobustSteps);
  robust_bar_ = Vector::Zero(p);
  if (config.domain == DesignDomain::kDiscrete) {  // the exact sampled model: no chord error
    G_f_ = Matrix::Zero(n, p);
    unit_ = Vector::Zero(n);
    return;
  }
  T_f_ = 1.0 / (kFadingDecayShare * -spectralAbscissa(N));
  G_f_ = fadingGain(N, config.cuio.L, T_f_);  // throws for N not Hurwitz (checked first)
  if (config.reset.A_R.size() > 0) {
    H_abs_ = config.H.cwiseAbs();
    const Matrix I = Matrix::Identity(n, n);
    J_abs_ = ((I - config.reset.A_R) * config.cuio.M * config.cuio.E).cwiseAbs();  // |(I - A_R) M E|
  }
  const Matrix P = solveLyapunovTransposed(N, Matrix::Identity(n, n), "interval P").X;  // Nᵀ P + P N = -I
  lambda_ = 0.5 / Eigen::SelfAdjointEigenSolver<Matrix>(P).eigenvalues().maxCoeff();
  P_abs_ = P.cwiseAbs();
  unit_ = P.inverse().diagonal().cwiseMax(0.0).cwiseSqrt();
}

void SamplingErrorBound::restart() {
  t_ = t_jump_ = r_jump_ = r_jump_robust_ = 0.0;
  delta_.setZero();
  delta_bar_.setZero();
  recent_.setZero();
  robust_bar_.setZero();
  steps_ = 0;
  sigma_last_ = 0.0;
  jumped_ = false;
}

void SamplingErrorBound::addStep(double dt, const Vector& y, const Vector& y_last,
                                 const Vector& y_before, double dt_before, double sigma,
                                 double noise_k) {
  if (!(dt > 0.0 && std::isfinite(dt))) return;
  if (!sameStep(dt, fade_dt_)) {  // a fixed rate pays one exp in all
    fade_ = std::exp(-dt / T_f_);
    fade_dt_ = dt;
  }
  if (sigma > kSigmaRise * sigma_last_) {  // σ became known (auto) or rose: the residual's past
    recent_.setZero();                      // δ_k counted that much noise as curvature
    robust_bar_.setZero();
    steps_ = 0;
  }
  sigma_last_ = sigma;
  const bool curvature = y_before.size() == y.size() && dt_before > 0.0 && std::isfinite(dt_before);
  const double noise_floor =
      curvature && noise_k * sigma > 0.0 ? noise_k * sigma * curvatureNoiseStd(dt, dt_before) : 0.0;
  const double a = 1.0 / dt, b = 1.0 / dt_before, c = 2.0 / (dt + dt_before);
  const double chord = kSamplingSafety * dt * dt / 8.0;
  for (long i = 0; i < delta_.size(); ++i) {
    double d = 0.0;  // δ_k = s h² (|y''| - k σ_{y''})₊ / 8; unknown (0) on the first step
    if (curvature) {
      const double y2 = c * ((y(i) - y_last(i)) * a - (y_last(i) - y_before(i)) * b);  // y''
      d = chord * std::max(0.0, std::abs(y2) - noise_floor);
    }
    delta_(i) = std::isfinite(d) ? d : 0.0;
    delta_bar_(i) = std::max(delta_(i), fade_ * delta_bar_(i));  // δ̄_k
  }
  recent_.col(steps_++ % kRobustSteps) = delta_;
  const long count = std::min<long>(steps_, kRobustSteps);
  for (long i = 0; i < delta_.size(); ++i) {  // the median of the last `count` δ_k (no heap)
    double window[kRobustSteps];
    for (long j = 0; j < count; ++j) window[j] = recent_(i, j);
    std::nth_element(window, window + count / 2, window + count);
    robust_bar_(i) = std::max(window[count / 2], fade_ * robust_bar_(i));
  }
}

void SamplingErrorBound::flow(double h) {
  if (h > 0.0 && std::isfinite(h)) t_ += h;
}

void SamplingErrorBound::jump() {
  if (H_abs_.size() == 0) return;
  // b⁺ = |H| b(t_j⁻) + |J| δ_k, ‖ζ⁺‖_P ≤ r⁺; the residual's the same from its median δ
  r_jump_ = jumpRadius(reset(), delta_);
  r_jump_robust_ = jumpRadius(residualReset(), recent_.col((steps_ + kRobustSteps - 1) % kRobustSteps).cwiseMin(robust_bar_));
  t_jump_ = t_;
  jumped_ = true;
}

double SamplingErrorBound::jumpRadius(const Vector& before, const Vector& delta) const {
  const Vector b = H_abs_ * before + J_abs_ * delta;
  const double r = std::sqrt(b.dot(P_abs_ * b));
  return std::isfinite(r) ? r : 0.0;
}

Vector SamplingErrorBound::jumpPart(double r_jump) const {
  return jumped_ ? Vector(r_jump * std::exp(-lambda_ * (t_ - t_jump_)) * unit_) : Vector::Zero(unit_.size());
}

Vector SamplingErrorBound::reset() const { return G_f_ * delta_bar_ + jumpPart(r_jump_); }

Vector SamplingErrorBound::residualReset() const { return G_f_ * robust_bar_ + jumpPart(r_jump_robust_); }

Vector SamplingErrorBound::baseline() const { return G_f_ * delta_bar_; }

void NoiseIntervalTerm::addStep(double dt) {
  period_.add(dt);
  if (!period_.due()) return;
  try {
    unit_std_ = estimateNoiseCovariance(config_, period_.mean()).diagonal().cwiseMax(0.0).cwiseSqrt();
    period_.taken();
  } catch (const Error&) {  // e.g. a period so short Φ ≈ I: keep the last Σ₁, never throw
  }
}

Vector NoiseIntervalTerm::bound(double sigma, double k) const {
  const long n = config_.cuio.N.rows();
  if (unit_std_.size() != n || !(sigma > 0.0) || !(k > 0.0)) return Vector::Zero(n);
  const Vector b = k * sigma * unit_std_;
  return b.allFinite() ? b : Vector::Zero(n);
}

}  // namespace reset_uio
