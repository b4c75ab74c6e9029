#include "reset_uio/core/diagnosis/residual_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <boost/math/distributions/chi_squared.hpp>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/runtime/noise_estimate.h"

namespace reset_uio {

namespace {

constexpr double kTimeTolerance = 1e-6;    // s: hold times compared to stamps (ns) at ~1e9 s
constexpr double kInf = std::numeric_limits<double>::infinity();

// χ²_p(1 - α): P(χ²_p > it) = α.
double chiSquaredQuantile(int p, double alpha) {
  const boost::math::chi_squared_distribution<double> chi2(p);
  return boost::math::quantile(boost::math::complement(chi2, alpha));
}

}  // namespace

void ResidualDetectorOptions::validate() const {
  if (threshold && !(std::isfinite(*threshold) && *threshold >= 0.0))
    throw Error(ErrorKind::kConfig, "residual_threshold", "must be auto or a finite number ≥ 0 (units of y)");
  if (!(std::isfinite(hold_time) && hold_time >= 0.0))
    throw Error(ErrorKind::kConfig, "residual_hold_time", "must be a finite number of seconds ≥ 0");
  if (!(false_alarm_rate > 0.0 && false_alarm_rate <= 0.5))
    throw Error(ErrorKind::kConfig, "residual_false_alarm_rate", "must be in (0, 0.5] (per sample)");
}

double hullResidualBound(const Matrix& C, const Matrix& vertex_errors) {
  double b = 0.0;
  for (long i = 0; i < vertex_errors.cols(); ++i) b = std::max(b, (C * vertex_errors.col(i)).norm());
  return b;
}

ResidualDetector::ResidualDetector(const ObserverConfig& config, const ResidualDetectorOptions& options)
    : config_(config) {
  setOptions(options);
}

void ResidualDetector::setOptions(const ResidualDetectorOptions& options) {
  options.validate();
  if (!options.threshold) {
    try {
      residualCovariance(config_, 0.01);  // refuses I + C E = 0 now, not per sample
    } catch (const Error& err) {
      throw Error(ErrorKind::kConfig, "residual_threshold",
                  "auto needs the residual's noise covariance: " + err.reason() + "; give a number");
    }
  }
  options_ = options;
  chi2_ = chiSquaredQuantile(config_.plant.p(), options_.false_alarm_rate);
  run_ = false;
}

void ResidualDetector::restart() {
  const long alarms = status_.alarms;
  status_ = ResidualStatus();
  status_.alarms = alarms;
  started_ = run_ = false;
}

bool ResidualDetector::refreshCovariance(double dt) {
  period_.add(dt);
  if (!period_.due()) return period_.hasModel();
  try {
    const Matrix R1 = residualCovariance(config_, period_.mean());
    const Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (R1 + R1.transpose()));
    if (eig.info() != Eigen::Success || !eig.eigenvalues().allFinite()) return period_.hasModel();
    V_ = eig.eigenvectors();
    lambda_ = eig.eigenvalues().cwiseMax(0.0);  // ascending; R₁ ⪰ 0
    period_.taken();
  } catch (const std::exception&) {  // keep the last one (if any): never throw per sample
  }
  return period_.hasModel();
}

double ResidualDetector::exceedance(const Vector& r, double b, double sigma) {
  const double norm = r.norm();
  if (options_.threshold || sigma == 0.0) {  // ‖r‖ against b + τ (τ_noise = 0 at σ = 0, auto)
    status_.threshold = b + options_.threshold.value_or(0.0);
    return status_.threshold > 0.0 ? norm / status_.threshold : (norm > 0.0 ? kInf : 0.0);
  }
  // S = V diag(s) Vᵀ, s_i = σ²λ_i + b²: ‖r‖_W² = Σ (v_iᵀ r)² / s_i
  rotated_.noalias() = V_.transpose() * r;
  const double b2 = b * b, tiny = std::numeric_limits<double>::min();
  double w2 = 0.0, s_min = kInf, mu_max = 0.0;
  for (long i = 0; i < lambda_.size(); ++i) {
    const double noise = sigma * sigma * lambda_(i), s = std::max(noise + b2, tiny);
    w2 += rotated_(i) * rotated_(i) / s;
    s_min = std::min(s_min, s);
    mu_max = std::max(mu_max, noise / s);
  }
  const double theta = b / std::sqrt(s_min) + std::sqrt(mu_max * chi2_);  // ‖d‖_W + noise quantile
  const double w = std::sqrt(w2);
  status_.threshold = w > 0.0 ? norm * theta / w : theta * std::sqrt(s_min);  // radius along r
  return theta > 0.0 ? w / theta : (w > 0.0 ? kInf : 0.0);
}

void ResidualDetector::hold(double t, bool exceeds) {
  if (!run_ || above_ != exceeds) {
    run_ = true;
    above_ = exceeds;
    t_change_ = t;
  }
  if (exceeds == status_.active || t - t_change_ < options_.hold_time - kTimeTolerance) return;
  status_.active = exceeds;
  if (exceeds) {
    status_.since = t;
    ++status_.alarms;
  }
}

bool ResidualDetector::update(double t, const Vector& r, double bound, std::optional<double> sigma) {
  if (!std::isfinite(t) || (started_ && !(t > t_last_))) return false;
  if (r.size() != config_.plant.p() || !r.allFinite()) return false;
  if (!(std::isfinite(bound) && bound >= 0.0)) return false;
  if (sigma && !(std::isfinite(*sigma) && *sigma >= 0.0)) return false;
  const double dt = started_ ? t - t_last_ : 0.0;
  started_ = true;
  t_last_ = t;
  status_.residual_norm = r.norm();
  const bool auto_noise = !options_.threshold && sigma && *sigma > 0.0;
  const bool have_cov = !options_.threshold ? refreshCovariance(dt) : false;
  status_.judged = options_.threshold || (sigma && (*sigma == 0.0 || have_cov));
  if (!status_.judged) {  // σ unknown (or R₁ not yet known): no rise, no fall, timers restart
    status_.threshold = std::numeric_limits<double>::quiet_NaN();
    status_.ratio = 0.0;
    run_ = false;
    return true;
  }
  status_.ratio = exceedance(r, bound, auto_noise ? *sigma : 0.0);
  hold(t, status_.ratio > 1.0);
  return true;
}

}  // namespace reset_uio
