#include "reset_uio/core/runtime/noise_floor.h"

#include <cmath>
#include <string>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/lyapunov.h"
#include "reset_uio/core/runtime/sampled_noise.h"

namespace reset_uio {

namespace {
void requireSigma(double noise_sigma) {
  if (!(std::isfinite(noise_sigma) && noise_sigma >= 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma",
                "must be a finite std >= 0 in units of y (0 = no noise declared), got " +
                    std::to_string(noise_sigma));
}
}  // namespace

Matrix stationaryErrorCovariance(const Matrix& N, const Matrix& L, double noise_sigma) {
  requireSigma(noise_sigma);
  if (noise_sigma == 0.0) return Matrix::Zero(N.rows(), N.cols());
  const double s2 = noise_sigma * noise_sigma;
  return solveLyapunov(N, s2 * L * L.transpose(), "noise covariance Σ").X;  // N Σ + Σ Nᵀ + σ² L Lᵀ = 0
}

double autoResetFloor(const ObserverConfig& config, double noise_sigma, double kappa) {
  requireSigma(noise_sigma);
  if (!(std::isfinite(kappa) && kappa > 0.0))
    throw Error(ErrorKind::kConfig, "reset_floor_kappa",
                "must be a finite number > 0, got " + std::to_string(kappa));
  if (noise_sigma == 0.0) return 0.0;
  const Matrix Sigma = config.domain == DesignDomain::kDiscrete  // Σ of the sampled error at h₀
                           ? Matrix(noise_sigma * noise_sigma * estimateNoiseCovariance(config, config.period()))
                           : stationaryErrorCovariance(config.cuio.N, config.cuio.L, noise_sigma);
  return kappa * (config.reset.P * Sigma).trace();  // V_floor = κ trace(P Σ)
}

}  // namespace reset_uio
