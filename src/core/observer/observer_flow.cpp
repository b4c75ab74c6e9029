#include "reset_uio/core/observer/observer_flow.h"

#include <cmath>

namespace reset_uio {

ObserverFlow::ObserverFlow(const ObserverConfig& config, FlowInputs inputs)
    : discrete_(config.domain == DesignDomain::kDiscrete), inputs_(inputs), N_(config.cuio.N) {
  const long n = config.cuio.N.rows(), p = config.plant.p(), q = config.cuio.G.cols();
  if (!discrete_) {
    Matrix B(n, 0);
    if (inputs == FlowInputs::kOutput) B = config.cuio.L;
    if (inputs == FlowInputs::kInputAndOutput) {
      B.resize(n, q + p);
      B << config.cuio.G, config.cuio.L;
    }
    continuous_ = CachedDiscretizer(config.cuio.N, B);
    return;
  }
  const Matrix& C = config.plant.C;
  M_ = config.cuio.M;
  E_ = config.cuio.E;
  KJ_ = config.cuio.K * (Matrix::Identity(p, p) + C * config.cuio.E);  // K (I + C E)
  KC_ = config.cuio.K * C;
  continuous_ = CachedDiscretizer(config.plant.A, config.plant.B);  // Φ(h), Γ_u(h)
}

ObserverFlow ObserverFlow::continuous(const Matrix& N, const Matrix& B) {
  ObserverFlow f;
  f.N_ = N;
  f.inputs_ = B.cols() > 0 ? FlowInputs::kInputAndOutput : FlowInputs::kNone;
  f.continuous_ = CachedDiscretizer(N, B);
  return f;
}

const DiscreteStep& ObserverFlow::step(double h) {
  if (!discrete_) return continuous_.step(h);
  if (valid_ && std::abs(h - cached_.h) <= 1e-12 * std::max(1.0, std::abs(h))) return cached_;
  const DiscreteStep& plant = continuous_.step(h);
  const Matrix MPhi = M_ * plant.Phi;
  const long n = N_.rows();
  cached_.h = h;
  cached_.Phi = MPhi - KC_;                      // (C-Obs_d) N(h) = M Φ(h) - K C
  const Matrix L = KJ_ - MPhi * E_;              // (C-Obs_d) L(h) = K (I + C E) - M Φ(h) E
  if (inputs_ == FlowInputs::kNone) {
    cached_.Gamma0 = Matrix::Zero(n, 0);
  } else if (inputs_ == FlowInputs::kOutput) {
    cached_.Gamma0 = L;
  } else {
    cached_.Gamma0.resize(n, plant.Gamma0.cols() + L.cols());
    cached_.Gamma0 << M_ * plant.Gamma0, L;      // (C-Obs_d) G(h) = M Γ_u(h)
  }
  cached_.Gamma1 = Matrix::Zero(n, cached_.Gamma0.cols());  // z_{k+1} uses y_k, u_k only
  valid_ = true;
  return cached_;
}

}  // namespace reset_uio
