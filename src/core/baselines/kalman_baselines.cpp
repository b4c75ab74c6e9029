#include "reset_uio/core/baselines/kalman_baselines.h"

#include <cmath>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/model/initial_box.h"

namespace reset_uio {

Matrix initialCovariance(const Vector& x_hat0, const Vector& lower, const Vector& upper) {
  InitialBox{lower, upper}.validate(lower.size());
  if (x_hat0.size() != lower.size())
    throw Error(ErrorKind::kSize, "x_hat0", "has " + std::to_string(x_hat0.size()) +
                                                " entries, expected " + std::to_string(lower.size()));
  const Vector offset = 0.5 * (lower + upper) - x_hat0, width = upper - lower;
  return (offset.array().square() + width.array().square() / 12.0).matrix().asDiagonal();
}

KalmanBaselines::KalmanBaselines(const LinearSystem& plant, const KalmanOptions& options,
                                 double noise_sigma)
    : options_(options) {
  options_.validate();
  if (options_.augmented())
    augmented_ = std::make_unique<AugmentedKalman>(
        plant, AugmentedKalmanOptions{options_.q_v, options_.v_variance0, noise_sigma});
  if (options_.gdm()) gdm_ = std::make_unique<GillijnsDeMoor>(plant, noise_sigma);
}

void KalmanBaselines::follow(const SampledEstimator& estimator, const Sample& sample,
                             const EstimatorStep& step) {
  if (step.status == SampleStatus::kRejected) return;
  const EstimatorOptions& o = estimator.options();
  for (SampleFilter* filter : {static_cast<SampleFilter*>(augmented_.get()),
                               static_cast<SampleFilter*>(gdm_.get())}) {
    if (!filter) continue;
    try {  // the estimator validated both; a throw here would be a bug, not a bad sample
      filter->setNoiseSigma(estimator.noiseSigmaInUse());  // declared, or σ̂ (auto; 0 until valid)
      if (step.status == SampleStatus::kInitialized || !filter->initialized()) {
        const Vector& x_hat0 = estimator.initialSet().x_hat0;  // given, or from_output's from y(0)
        filter->reset(x_hat0, initialCovariance(x_hat0, o.box_lower, o.box_upper));
      }
    } catch (const Error&) {
      continue;
    }
    filter->step(sample);
  }
}

}  // namespace reset_uio
