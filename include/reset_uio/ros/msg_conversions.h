#pragma once
// Core results → reset_uio messages. Pure functions: no publishing, no params.
#include <std_msgs/Header.h>

#include "reset_uio/DesignSummary.h"
#include "reset_uio/FaultStatus.h"
#include "reset_uio/LyapunovValues.h"
#include "reset_uio/ResetEvent.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "reset_uio/core/diagnosis/diagnosis_outputs.h"
#include "reset_uio/core/runtime/sampled_estimator.h"

namespace reset_uio::ros_io {

std::vector<double> toStd(const Vector& v);

// The R-UIO estimate with its reset count, jump-set flag and max_i V_i.
StateEstimate toEstimateMsg(const SampledEstimator& est, const std_msgs::Header& header);
// The C-UIO baseline (reset_count 0, no jump set).
StateEstimate toBaselineMsg(const SampledEstimator& est, const std_msgs::Header& header);
// A Kalman baseline's x̂ (kalman_baselines.h), timed like the estimator (reset_count 0).
StateEstimate toFilterMsg(const Vector& x_hat, const SampledEstimator& est, const std_msgs::Header& header);
LyapunovValues toLyapunovMsg(const SampledEstimator& est, const std_msgs::Header& header);
ResetEvent toResetEventMsg(const ResetRecord& record, const SupervisorOptions& options,
                           const std_msgs::Header& header);
Signal toSignalMsg(const Vector& data, const std_msgs::Header& header);
// The residual detector's state at the last sample (diagnosis_outputs.h).
FaultStatus toFaultMsg(const DiagnosisOutputs& diagnosis, const std_msgs::Header& header);
DesignSummary toDesignSummaryMsg(const ObserverConfig& config, const EstimatorOptions& options,
                                 const std_msgs::Header& header);

}  // namespace reset_uio::ros_io
