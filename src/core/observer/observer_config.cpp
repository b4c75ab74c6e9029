#include "reset_uio/core/observer/observer_config.h"

#include <cmath>
#include <utility>

#include <Eigen/Eigenvalues>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/observer/reset_observer.h"

namespace reset_uio {

namespace {
void requireSymmetric(const Matrix& M, const std::string& name) {
  if ((M - M.transpose()).norm() > 1e-9 * std::max(1.0, M.norm()))
    throw Error(ErrorKind::kConfig, name, "must be symmetric");
}
}  // namespace

const char* toString(DesignDomain domain) {
  return domain == DesignDomain::kDiscrete ? "discrete" : "continuous";
}

DesignDomain designDomainFromString(const std::string& name, const std::string& field) {
  for (DesignDomain d : {DesignDomain::kContinuous, DesignDomain::kDiscrete})
    if (name == toString(d)) return d;
  throw Error(ErrorKind::kConfig, field, "unknown domain '" + name + "' (expected continuous or discrete)");
}

double errorDecayRate(const ObserverConfig& config) {
  if (config.domain == DesignDomain::kContinuous) return spectralAbscissa(config.cuio.N);
  return std::log(spectralRadius(config.cuio.N)) * config.sample_rate;  // ρ(N)^{t/h₀} = e^{α t}
}

void ObserverConfig::validate() const {
  plant.validate();
  for (const auto& [value, name] : {std::pair{sample_rate, "sample_rate"}, std::pair{noise_sigma, "noise_sigma"}})
    if (!(value >= 0.0) || !std::isfinite(value))
      throw Error(ErrorKind::kConfig, name, "must be a finite number >= 0 (0 = not declared)");
  const long n = plant.n(), p = plant.p();
  const std::pair<const Matrix*, const char*> square[] = {
      {&cuio.M, "uio/M"}, {&cuio.N, "uio/N"}, {&reset.P, "reset/P"},
      {&reset.F, "reset/F"}, {&reset.A_R, "reset/A_R"}};
  for (const auto& [M, name] : square) {
    requireShape(*M, n, n, name);
    requireFinite(*M, name);
  }
  requireShape(cuio.E, n, p, "uio/E");
  requireShape(cuio.L, n, p, "uio/L");
  requireShape(cuio.G, n, plant.q(), "uio/G");
  requireFinite(cuio.E, "uio/E");
  requireFinite(cuio.L, "uio/L");
  requireFinite(cuio.G, "uio/G");
  requireSymmetric(reset.P, "reset/P");
  requireSymmetric(reset.F, "reset/F");
  if (Eigen::SelfAdjointEigenSolver<Matrix>(reset.P, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() <= 0.0)
    throw Error(ErrorKind::kConfig, "reset/P", "must be positive definite");
  if (domain == DesignDomain::kDiscrete) {
    if (!(sample_rate > 0.0))
      throw Error(ErrorKind::kConfig, "sample_rate", "a discrete design needs the rate it was made for (Hz > 0)");
    if (!(std::isfinite(sample_jitter) && sample_jitter >= 0.0 && sample_jitter < 0.5))
      throw Error(ErrorKind::kConfig, "sample_jitter", "must lie in [0, 0.5) (relative to the period)");
    if (!isSchur(cuio.N))
      throw Error(ErrorKind::kNotHurwitz, "uio/N", "is not Schur (spectral radius " +
                                                      std::to_string(spectralRadius(cuio.N)) +
                                                      " >= 1): the discrete C-UIO error would not converge");
  } else if (!isHurwitz(cuio.N)) {
    throw Error(ErrorKind::kNotHurwitz, "uio/N", "is not Hurwitz: the C-UIO error would not converge");
  }
  const Matrix M_expected = Matrix::Identity(n, n) + cuio.E * plant.C;
  if ((M_expected - cuio.M).norm() > 1e-6 * std::max(1.0, cuio.M.norm()))
    throw Error(ErrorKind::kConfig, "uio/M", "does not equal I + E C (UIO-Cond)");
}

}  // namespace reset_uio
