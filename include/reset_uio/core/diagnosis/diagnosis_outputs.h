#pragma once
// The fault-diagnosis outputs beside x̂ (doc/fdi.md), followed per sample of a
// SampledEstimator, as reset_uio_node and `ruio_design replay` both run them (one copy):
//   v̂   the unknown input from consecutive R-UIO estimates (unknown_input_estimator.h),
//   r    = y - C x̂ of the R-UIO, the residual, decoupled from v (C-Obs: M D = 0),
//   the alarm of r against b + τ_noise (residual_detector.h), where b, the certified bound on
//        the fault-free noise-free part of ‖r‖, comes from the R-UIO's vertex hull and its
//        sampling term (its median-step form, residualSamplingErrorBound: a jump of y is
//        the fault to see):  r = -C e, e ∈ ζ + conv{e_vi} (hull_interval.h, interval_inflation.h)
//          ⇒ ‖r‖ ≤ max_i ‖C e_vi‖ + ‖ |C| ζ̄ ‖ = b,
//        so the detector is quiet through the transient by construction, not by a delay;
//   σ    the declared noise_sigma, or σ̂ with noise_sigma auto (unknown until valid: the
//        detector then judges nothing).
// A rejected sample changes nothing; a (re)start restarts v̂ and the alarm (a new run).
// Never throws on the per-sample path.
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/diagnosis/residual_detector.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/diagnosis/unknown_input_estimator.h"

namespace reset_uio {

struct DiagnosisOptions {
  double unknown_input_filter = 0.0;   // s, τ of v̂'s first-order low-pass (0 = off)
  ResidualDetectorOptions detector;    // residual_threshold, residual_hold_time, ...
};

// From YAML: parseDiagnosisOptions (io/diagnosis_options_io.h).

class DiagnosisOutputs {
 public:
  // Error naming unknown_input_filter or the detector's key (residual_detector.h).
  DiagnosisOutputs(const ObserverConfig& config, const DiagnosisOptions& options);

  // After est.process(sample) returned step (sample.u: the u held over the interval).
  void follow(const SampledEstimator& est, const Sample& sample, const EstimatorStep& step);
  void setDetectorOptions(const ResidualDetectorOptions& options) { detector_.setOptions(options); }

  const UnknownInputEstimator& unknownInput() const { return unknown_input_; }
  const ResidualDetector& detector() const { return detector_; }
  const Vector& residual() const { return residual_; }  // r of the last accepted sample (p)
  double residualBound() const { return bound_; }       // b at that sample (units of y)
  // σ the detector used at the last sample; empty while unknown (auto, not yet valid).
  std::optional<double> sigma() const { return sigma_; }
  bool hasSample() const { return residual_.size() > 0; }

 private:
  double certifiedBound(const SampledEstimator& est) const;  // b above

  Matrix C_, C_abs_;
  UnknownInputEstimator unknown_input_;
  ResidualDetector detector_;
  Vector residual_;
  double bound_ = 0.0;
  std::optional<double> sigma_;
};

}  // namespace reset_uio
