#include "reset_uio/core/baselines/sample_filter.h"

#include <algorithm>
#include <cmath>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {

void checkSigma(double sigma) {
  if (!(std::isfinite(sigma) && sigma >= 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma", "must be a finite std >= 0 (units of y)");
}

}  // namespace

Matrix josephUpdate(const Matrix& P_prior, const Matrix& K, const Matrix& H, const Matrix& R) {
  const Matrix I_KH = Matrix::Identity(P_prior.rows(), P_prior.cols()) - K * H;
  const Matrix P = I_KH * P_prior * I_KH.transpose() + K * R * K.transpose();
  return 0.5 * (P + P.transpose());
}

bool isCovariance(const Matrix& P) {
  if (!P.allFinite()) return false;
  const Vector d = P.diagonal();
  return d.size() == 0 || d.minCoeff() >= -1e-9 * std::max(1.0, d.maxCoeff());
}

SampleFilter::SampleFilter(const LinearSystem& plant, double noise_sigma) : plant_(plant) {
  plant_.validate();
  checkSigma(noise_sigma);
  sigma_ = noise_sigma;
}

void SampleFilter::setNoiseSigma(double noise_sigma) {
  checkSigma(noise_sigma);
  sigma_ = noise_sigma;
}

double SampleFilter::measurementVariance() const {
  return sigma_ > 0.0 ? sigma_ * sigma_ : kMinMeasurementVariance;
}

void SampleFilter::reset(const Vector& x_hat0, const Matrix& P0) {
  const long n = plant_.n();
  if (x_hat0.size() != n) throw Error(ErrorKind::kSize, "x_hat0", sizeDetail("x_hat0", x_hat0.size(), n));
  requireFinite(x_hat0, "x_hat0");
  requireShape(P0, n, n, "P0");
  requireFinite(P0, "P0");
  const double scale = std::max(1.0, P0.norm());
  if ((P0 - P0.transpose()).norm() > 1e-9 * scale)
    throw Error(ErrorKind::kConfig, "P0", "must be symmetric");
  if (Eigen::SelfAdjointEigenSolver<Matrix>(P0).eigenvalues().minCoeff() < -1e-9 * scale)
    throw Error(ErrorKind::kConfig, "P0", "must be positive semidefinite (a covariance)");
  prime(x_hat0, 0.5 * (P0 + P0.transpose()));
  publish(x_hat0, 0.5 * (P0 + P0.transpose()));
  primed_ = true;
  initialized_ = false;
}

FilterStep SampleFilter::step(const Sample& sample) {
  if (!primed_ && !initialized_)
    return rejectedStep<FilterStep>({RejectReason::kNone, "no prior: reset(x_hat0, P0) first"});
  SampleRules rules;
  rules.p = plant_.p();
  if (initialized_) rules.after = t_last_;
  if (!primed_) {  // k ≥ 1: u is needed unless B = 0
    rules.input = SampleRules::Input::kHeld;
    rules.q = plant_.q();
    rules.input_needed = plant_.q() > 0 && !plant_.B.isZero(0.0);
  }
  if (auto bad = checkSample(sample, rules)) return rejectedStep<FilterStep>(std::move(*bad));
  FilterStep step;
  Vector u = sample.u.size() == 0 ? Vector(Vector::Zero(plant_.q())) : sample.u;  // checked: B = 0
  if (!primed_) step.dt = sample.t - t_last_;
  bool ok = false;
  try {  // the maths allocates; nothing else can throw
    ok = primed_ ? start(sample.y) : advance(step.dt, u, sample.y);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) {
    initialized_ = primed_ = false;
    return rejectedStep<FilterStep>(
        {RejectReason::kNumerical, "estimate turned non-finite; reset() to restart"});
  }
  step.status = primed_ ? SampleStatus::kInitialized : SampleStatus::kFlowed;
  primed_ = false;
  initialized_ = true;
  t_last_ = sample.t;
  return step;
}

}  // namespace reset_uio
