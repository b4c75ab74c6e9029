#include "reset_uio/core/simulation/sampled_plant.h"

#include <cmath>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {
Matrix inputMatrix(const LinearSystem& sys) {  // [B D]
  Matrix BD(sys.n(), sys.q() + sys.m());
  BD << sys.B, sys.D;
  return BD;
}
}  // namespace

SampledPlant::SampledPlant(const LinearSystem& sys, double h, const Vector& x0,
                           double noise_sigma, unsigned long seed)
    : sys_(sys), x_(x0), sigma_(noise_sigma), rng_(seed) {
  sys_.validate();
  if (!(std::isfinite(h) && h > 0.0)) throw Error(ErrorKind::kConfig, "rate", "must be > 0");
  if (!(std::isfinite(noise_sigma) && noise_sigma >= 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma", "must be ≥ 0");
  requireShape(x0, sys_.n(), 1, "x0");
  requireFinite(x0, "x0");
  step_ = discretize(sys_.A, inputMatrix(sys_), h);
  varying_ = CachedDiscretizer(sys_.A, inputMatrix(sys_));
}

Vector SampledPlant::output() {
  Vector y = sys_.C * x_;
  if (sigma_ > 0.0) {
    std::normal_distribution<double> normal(0.0, sigma_);
    for (int i = 0; i < y.size(); ++i) y(i) += normal(rng_);
  }
  return y;
}

void SampledPlant::step(const Vector& u, const Vector& v) { advance(step_, u, v); }

void SampledPlant::step(const Vector& u, const Vector& v, double h) {
  if (!(std::isfinite(h) && h > 0.0)) throw Error(ErrorKind::kInput, "h", "a step must be finite and > 0");
  advance(varying_.step(h), u, v);
}

void SampledPlant::advance(const DiscreteStep& step, const Vector& u, const Vector& v) {
  requireShape(u, sys_.q(), 1, "u");
  requireShape(v, sys_.m(), 1, "v");
  Vector w(u.size() + v.size());
  w << u, v;
  x_ = step.Phi * x_ + step.Gamma0 * w;  // exact ZOH step
}

}  // namespace reset_uio
