#pragma once
// The Kalman baselines run beside the R-UIO and its C-UIO on the very samples the
// SampledEstimator accepted (one copy for reset_uio_node, `ruio_design replay` and the
// sampled simulation): (a) the augmented-state Kalman filter (augmented_kalman.h) and
// (b) the Gillijns-De Moor filter (gillijns_de_moor.h). They start where the observers do,
// from x̂(0), with P0 = the mean square error of x̂(0) for x(0) uniform on the box
// (initialCovariance), and restart whenever the estimator does (gap, reinitialize()).
#include <memory>
#include <string>

#include "reset_uio/core/baselines/augmented_kalman.h"
#include "reset_uio/core/baselines/gillijns_de_moor.h"
#include "reset_uio/core/baselines/kalman_options.h"
#include "reset_uio/core/runtime/sampled_estimator.h"

namespace reset_uio {

// P0 = E[(x(0) - x̂(0))(x(0) - x̂(0))ᵀ] for x(0) uniform on the box, independent axes:
// diag((c_i - x̂_i)² + (upper_i - lower_i)²/12), c the box centre. It is the uniform's
// variance (upper - lower)²/12 when x̂(0) is the centre; a pinned axis far from x̂(0)
// keeps its offset² (the filter must not believe a wrong x̂(0) exactly).
// Error(kSize) naming x_hat0 or the box (InitialBox::validate).
Matrix initialCovariance(const Vector& x_hat0, const Vector& lower, const Vector& upper);

class KalmanBaselines {
 public:
  // The filters of options.mode for the plant, R from noise_sigma. Errors: the filters'
  // (Error(kRank, "D") for the Gillijns-De Moor filter) and KalmanOptions::validate's.
  KalmanBaselines(const LinearSystem& plant, const KalmanOptions& options, double noise_sigma);

  // After estimator.process(sample) returned `step`: the same sample to every filter,
  // restarted at the estimator's x̂(0) (initialSet(): given or from_output) and box when it
  // (re)initialised (or a filter dropped out on a numerical failure); nothing when it
  // rejected the sample. The noise σ in force is the estimator's noiseSigmaInUse()
  // (dynamic_reconfigure may change it; with auto σ̂, 0 until valid). Never throws.
  void follow(const SampledEstimator& estimator, const Sample& sample, const EstimatorStep& step);

  const KalmanOptions& options() const { return options_; }
  const AugmentedKalman* augmented() const { return augmented_.get(); }  // null when off
  const GillijnsDeMoor* gdm() const { return gdm_.get(); }               // null when off

 private:
  KalmanOptions options_;
  std::unique_ptr<AugmentedKalman> augmented_;
  std::unique_ptr<GillijnsDeMoor> gdm_;
};

}  // namespace reset_uio
