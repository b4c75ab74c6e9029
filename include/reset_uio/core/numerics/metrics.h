#pragma once
// Performance indices of an error trajectory made of flow segments e' = N e (and jumps):
//   ‖e‖₂ = sqrt(∫₀ᵀ eᵀe dt), exact per segment: ∫₀ʰ eᵀe = e₀ᵀ W(h) e₀ with the Gramian
//   W(h) = ∫₀ʰ e^{Nᵀs} e^{Ns} ds (Van Loan's block exponential, no Lyapunov solve needed);
//   settling time = the last instant with ‖e(t)‖₂ > threshold (absolute 0.02 by default, or
//   relative: threshold·‖e(0)‖₂), the downward crossing located inside the segment.
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

struct SettlingOptions {
  double threshold = 0.02;
  bool relative = false;
};

// Van Loan: W(h) = ∫₀ʰ e^{Nᵀs} e^{Ns} ds.
Matrix errorGramian(const Matrix& N, double h);
// Van Loan with a weight: ∫₀ʰ e^{Nᵀs} Q e^{Ns} ds (Q symmetric n×n). With N = Fᵀ it is the
// covariance ∫₀ʰ e^{Fs} Q e^{Fᵀs} ds a white noise of intensity Q builds up over one step.
Matrix weightedGramian(const Matrix& N, const Matrix& Q, double h);

class ErrorMetrics {
 public:
  ErrorMetrics(const Matrix& N, SettlingOptions options = {});

  // Accounts for the segment [t, t+h] of e' = N e starting at e0 (t is absolute).
  void addFlow(double t, const Vector& e0, double h);

  double l2Norm() const;                              // sqrt(∫ eᵀe)
  double l2Squared() const { return l2_squared_; }
  double settlingTime() const { return settling_; }   // 0 if always inside the band

 private:
  double threshold(const Vector& e0);
  Matrix N_;
  SettlingOptions options_;
  double l2_squared_ = 0.0, settling_ = 0.0, abs_threshold_ = -1.0;
  double cached_h_ = -1.0;
  Matrix cached_W_, cached_Phi_;
};

}  // namespace reset_uio
