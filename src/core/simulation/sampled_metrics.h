#pragma once
// The indices of one estimator over its error samples e_k = x̂(t_k) - x(t_k), t_k = k h, as
// simulateSampled() (sampled_simulation.h) reports them: ‖e‖₂² = trapezoid rule of ‖e_k‖²
// over [0, t_end] (over [0, transient] for the transient index), the steady-state RMS =
// sqrt(mean ‖e_k‖² over t_k > transient), the settling time = the last t_k with ‖e_k‖ above
// the threshold (relative: to ‖e_0‖). Units: seconds, units of x.
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio {

class SampledMetrics {
 public:
  SampledMetrics(double h, double transient, SettlingOptions settling)
      : h_(h), transient_(transient), settling_(settling) {}
  // Samples in order k = 0, 1, 2, ... at t_k = k h, or at the given t_k (a jittered run).
  void add(long k, const Vector& e);
  void addAt(long k, double t, const Vector& e);
  RunMetrics result() const;  // steady_rms is NaN without a sample after the transient

 private:
  double h_, transient_;
  SettlingOptions settling_;
  double threshold_ = 0.0, last_sq_ = 0.0, last_t_ = 0.0, l2_sq_ = 0.0, transient_sq_ = 0.0;
  double steady_sum_ = 0.0, settling_time_ = 0.0;
  long steady_count_ = 0;
};

}  // namespace reset_uio
