#include "core/simulation/sampled_metrics.h"

#include <cmath>
#include <limits>

namespace reset_uio {

void SampledMetrics::add(long k, const Vector& e) { addAt(k, static_cast<double>(k) * h_, e); }

void SampledMetrics::addAt(long k, double t, const Vector& e) {
  const double sq = e.squaredNorm();
  if (k == 0) {
    threshold_ = settling_.relative ? settling_.threshold * std::sqrt(sq) : settling_.threshold;
  } else {
    const double area = 0.5 * (t - last_t_) * (last_sq_ + sq);  // trapezoid over [t_{k-1}, t_k]
    l2_sq_ += area;
    if (t <= transient_ + 1e-9 * h_) transient_sq_ += area;
  }
  if (t > transient_ + 1e-9 * h_) {
    steady_sum_ += sq;
    ++steady_count_;
  }
  if (std::sqrt(sq) > threshold_) settling_time_ = t;
  last_sq_ = sq;
  last_t_ = t;
}

RunMetrics SampledMetrics::result() const {
  RunMetrics m;
  m.l2_norm = std::sqrt(l2_sq_);
  m.settling_time = settling_time_;
  m.transient_l2 = std::sqrt(transient_sq_);
  m.steady_rms = steady_count_ ? std::sqrt(steady_sum_ / static_cast<double>(steady_count_))
                               : std::numeric_limits<double>::quiet_NaN();
  return m;
}

}  // namespace reset_uio
