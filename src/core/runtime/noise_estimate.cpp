#include "reset_uio/core/runtime/noise_estimate.h"

#include <algorithm>
#include <deque>
#include <cmath>
#include <string>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {

constexpr int kMedianRefreshes = 64;     // the level's median is refreshed every T_w / 64
// The median of χ²₁ over its mean: the smallest median/mean ratio of s = ‖r‖²/ρ (one degree
// of freedom; more give up to 1), so median / this ≥ σ² for Gaussian noise.
constexpr double kChi2OneMedian = 0.45493642311957283;

// The mean of x over the samples so far, an EWMA of time constant `window` once there are
// enough: α = max(1/count, 1 - e^{-dt/window}).
double weight(long count, double dt, double window) {
  return std::max(1.0 / static_cast<double>(count), -std::expm1(-dt / window));
}

}  // namespace

double noiseGateWindow(const ObserverConfig& config) {
  const double alpha = errorDecayRate(config);
  return alpha < 0.0 && std::isfinite(alpha) ? 0.25 / -alpha : 1.0;  // T_g = 1 / (4 |α(N)|)
}

NoiseEstimator::NoiseEstimator(const ObserverConfig& config, double window)
    : config_(config),
      window_(window),
      gate_window_(noiseGateWindow(config)),
      hold_time_(16.0 * gate_window_) {  // 4 / |α(N)|: the outlier's tail is down to e^{-4}
  if (!(std::isfinite(window) && window > 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma_window",
                "must be a finite number of seconds > 0, got " + std::to_string(window));
  directNoiseMap(config_);  // refuses a design whose residual has no direct noise
}

void NoiseEstimator::restart(const Matrix& vertex_errors) {
  started_ = vertex_errors.size() > 0 && vertex_errors.rows() == config_.cuio.N.rows() &&
             vertex_errors.allFinite();
  gate_open_ = false;
  gate_count_ = 0;
  S_ = B_ = hold_left_ = 0.0;
  b2_ = started_ ? outputBound(vertex_errors) : 0.0;
}

double NoiseEstimator::outputBound(const Matrix& vertex_errors) {
  cv_.noalias() = config_.plant.C * vertex_errors;
  return cv_.colwise().squaredNorm().maxCoeff();  // max_i ‖C e_vi‖²
}

double NoiseEstimator::gain() {
  if (period_.due()) {
    rho_ = residualCovariance(config_, period_.mean()).trace();  // ρ(h̄) = trace R₁
    period_.taken();
  }
  return rho_;
}

bool NoiseEstimator::add(double dt, const Vector& residual, const Matrix& vertex_errors) {
  gate_open_ = false;
  if (!started_ || !(std::isfinite(dt) && dt > 0.0)) return false;
  if (vertex_errors.rows() != config_.cuio.N.rows() || vertex_errors.cols() == 0) return false;
  period_.add(dt);  // ρ's period, jitter smoothed
  b2_ = outputBound(vertex_errors);  // ‖C e_k‖² ≤ b_k², e_k in the hull of the e_vi (Theorem 3)
  if (residual.size() != config_.plant.p() || !residual.allFinite() || !std::isfinite(b2_))
    return false;
  const double r2 = residual.squaredNorm();
  // The gate decides on the levels S, B of the samples before this one, so r_k's own size
  // cannot open it (no selection bias), then takes r_k in (clipped at 16 S, not while S = 0:
  // a spike moves S by 16 a S at most).
  const double lower = std::max(0.0, std::sqrt(S_) - std::sqrt(B_));  // RMS of the noise part ≥
  gate_open_ = gate_count_ > 0 && b2_ <= kNoiseGateDelta * lower * lower;  // b² ≤ δ ℓ
  const double a = weight(++gate_count_, dt, gate_window_);
  S_ += a * ((S_ > 0.0 ? std::min(r2, kNoiseOutlier * S_) : r2) - S_);
  B_ += a * (b2_ - B_);
  if (!gate_open_) return false;
  double rho = 0.0;
  try {
    rho = gain();
  } catch (const Error&) {  // e.g. a period so short Φ ≈ I: skip the sample, never throw
    return false;
  }
  if (!(rho > 0.0 && std::isfinite(rho))) return false;
  const double s = r2 / rho;  // E s = σ² at stationarity
  const double level = robustLevel(dt, s);
  // An outlier (once v rests on enough samples): beyond 16 × the robust level. Every outlier
  // (re)starts the hold-off, so a burst and the tail the C-UIO spreads it into are held until
  // 4/|α(N)| after the last sample beyond 16 × the level.
  if (valid() && level > 0.0 && s > kNoiseOutlier * level) {
    hold_left_ = hold_time_;
    ++outliers_;
    return false;
  }
  if (hold_left_ > 0.0) {  // the tail of an outlier, below 16 × the level by now
    hold_left_ -= dt;
    return false;
  }
  v_ += weight(++used_, dt, window_) * (s - v_);
  return true;
}

double NoiseEstimator::robustLevel(double dt, double s) {
  clock_ += dt;
  recent_.emplace_back(clock_, s);
  while (!recent_.empty() && recent_.front().first < clock_ - window_) recent_.pop_front();
  // The median over the window, refreshed every T_w / 64 (cost O(count) then, not per sample)
  if (median_at_ < 0.0 || clock_ - median_at_ >= window_ / kMedianRefreshes ||
      recent_.size() < static_cast<size_t>(kMedianRefreshes)) {
    sorted_.clear();
    for (const auto& entry : recent_) sorted_.push_back(entry.second);
    auto mid = sorted_.begin() + static_cast<long>(sorted_.size() / 2);
    std::nth_element(sorted_.begin(), mid, sorted_.end());
    median_ = *mid;
    median_at_ = clock_;
  }
  // Before the window holds kNoiseMinSamples samples: v alone (valid() needs as many anyway)
  return recent_.size() >= static_cast<size_t>(kNoiseMinSamples) ? median_ / kChi2OneMedian : v_;
}

double NoiseEstimator::sigma() const { return valid() ? std::sqrt(std::max(0.0, v_)) : 0.0; }

}  // namespace reset_uio
