#include "reset_uio/core/diagnosis/diagnosis_outputs.h"

#include <cmath>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {
constexpr double kBoundRoundoff = 1e-9;  // relative: far above double rounding, far below any fault
}  // namespace

DiagnosisOutputs::DiagnosisOutputs(const ObserverConfig& config, const DiagnosisOptions& options)
    : C_(config.plant.C),
      C_abs_(config.plant.C.cwiseAbs()),
      unknown_input_(config, options.unknown_input_filter),
      detector_(config, options.detector) {}

double DiagnosisOutputs::certifiedBound(const SampledEstimator& est) const {
  // max_i ‖C e_vi‖ + ‖ |C| ζ̄ ‖, and the rounding of both: a true x(0) at a box corner makes
  // r = -C e_vi exactly (paper example), so ‖r‖ = b in exact arithmetic through the transient
  const double b = hullResidualBound(C_, est.supervisor().vertices()) +
                   (C_abs_ * est.residualSamplingErrorBound()).norm();
  return b * (1.0 + kBoundRoundoff);
}

void DiagnosisOutputs::follow(const SampledEstimator& est, const Sample& sample, const EstimatorStep& step) {
  if (step.status == SampleStatus::kRejected) return;
  unknown_input_.observe(step, est.estimate(), sample.u);
  if (step.status == SampleStatus::kInitialized) detector_.restart();
  residual_ = sample.y - C_ * est.estimate();  // r = y - C x̂
  bound_ = certifiedBound(est);
  if (est.options().noise_sigma_auto) {
    sigma_ = est.noiseSigmaEstimateValid() ? std::optional<double>(est.noiseSigmaEstimate()) : std::nullopt;
  } else {
    sigma_ = est.options().noise_sigma;
  }
  detector_.update(sample.t, residual_, bound_, sigma_);
}

}  // namespace reset_uio
