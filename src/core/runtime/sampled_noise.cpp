#include "reset_uio/core/runtime/sampled_noise.h"

#include <algorithm>
#include <cmath>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/lyapunov.h"
#include "reset_uio/core/observer/observer_flow.h"

namespace reset_uio {

namespace {

constexpr double kPeriodWindow = 1.0;     // s, the EWMA of the sample period
constexpr double kPeriodTolerance = 0.05;  // relative move of h̄ before the model is due

DiscreteStep noiseStep(const ObserverConfig& config, double h) {
  if (!(std::isfinite(h) && h > 0.0))
    throw Error(ErrorKind::kInput, "dt", "the sample period must be finite and > 0");
  if (config.domain == DesignDomain::kDiscrete)  // ε_{k+1} = N(h) ε_k + L(h) n_k: Γ₀ = L, Γ₁ = 0
    return ObserverFlow(config, FlowInputs::kOutput).step(h);
  return discretize(config.cuio.N, config.cuio.L, h);  // y linear: Γ₀, Γ₁
}

}  // namespace

SampledNoiseModel::SampledNoiseModel(const ObserverConfig& config, double h) : step(noiseStep(config, h)) {
  const Matrix B_xi = step.Phi * step.Gamma1 + step.Gamma0 - step.Gamma1;  // ξ_{k+1} = Φ ξ_k + B_ξ n_k
  const Matrix Q = B_xi * B_xi.transpose();
  Xi = solveDiscreteLyapunov(step.Phi, 0.5 * (Q + Q.transpose()), "noise Ξ").X;
}

Matrix SampledNoiseModel::residualCovariance(const ObserverConfig& config) const {
  const Matrix& C = config.plant.C;
  const Matrix D_r = directNoiseMap(config) - C * step.Gamma1;  // r = D_r n_k - C ξ_k
  return D_r * D_r.transpose() + C * Xi * C.transpose();        // R₁ = D_r D_rᵀ + C Ξ₁ Cᵀ
}

Matrix SampledNoiseModel::estimateCovariance(const ObserverConfig& config) const {
  const Matrix direct = step.Gamma1 - config.cuio.E;  // x̂-noise = ξ_k + (Γ₁ - E) n_k
  return Xi + direct * direct.transpose();            // Σ₁
}

Matrix directNoiseMap(const ObserverConfig& config) {
  const Matrix& C = config.plant.C;
  const Matrix direct = Matrix::Identity(C.rows(), C.rows()) + C * config.cuio.E;
  if (!(direct.norm() > 1e-9 * std::max(1.0, (C * config.cuio.E).norm())))
    throw Error(ErrorKind::kConfig, "noise_sigma",
                "auto cannot estimate sigma for this design: I + C E = 0 (rank CD = p, the unknown "
                "input reaches every output), so y - C x_hat carries no direct noise; give a number");
  return direct;
}

Matrix residualCovariance(const ObserverConfig& config, double h) {
  return SampledNoiseModel(config, h).residualCovariance(config);
}

Matrix estimateNoiseCovariance(const ObserverConfig& config, double h) {
  return SampledNoiseModel(config, h).estimateCovariance(config);
}

void SamplePeriodCache::add(double dt) {
  if (!(std::isfinite(dt) && dt > 0.0 && dt <= max_period_)) return;
  ++count_;
  if (dt != weight_dt_) {  // bit-equal dt only: the same weight as recomputing it
    weight_ = -std::expm1(-dt / kPeriodWindow);
    weight_dt_ = dt;
  }
  h_mean_ += std::max(1.0 / static_cast<double>(count_), weight_) * (dt - h_mean_);
}

bool SamplePeriodCache::due() const {
  return h_mean_ > 0.0 && !(h_model_ > 0.0 && std::abs(h_mean_ - h_model_) <= kPeriodTolerance * h_model_);
}

}  // namespace reset_uio
