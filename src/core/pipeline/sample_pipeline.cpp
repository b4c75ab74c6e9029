#include "reset_uio/core/pipeline/sample_pipeline.h"

#include <string>
#include <utility>

namespace reset_uio {

SamplePipeline::SamplePipeline(const ObserverConfig& config, const EstimatorOptions& estimator,
                               const PipelineOptions& options)
    : estimator_(config, estimator),
      kalman_(config.plant, options.kalman, estimator.noise_sigma),
      held_input_(options.input_history),
      sync_(estimator_.needsInput(), options.sync_timeout) {
  if (options.diagnosis) diagnosis_.emplace(config, *options.diagnosis);
}

void SamplePipeline::setSinks(Sink estimated, Sink followed) {
  estimated_ = std::move(estimated);
  followed_ = std::move(followed);
}

std::optional<EstimatorStep> SamplePipeline::checkU(double t, const Vector& u) const {
  std::optional<SampleRejection> bad =
      checkSample(Sample{t, u, Vector()}, SampleRules::inputMessage(estimator_.q()));
  if (!bad) return std::nullopt;
  EstimatorStep step = rejectedStep<EstimatorStep>(std::move(*bad));
  step.status = SampleStatus::kRejected;
  return step;
}

std::optional<EstimatorStep> SamplePipeline::pushU(double t, const Vector& u, double now) {
  if (std::optional<EstimatorStep> bad = checkU(t, u)) return bad;
  if (!held_input_.push(t, u)) {  // a duplicate or older u stamp
    EstimatorStep bad;
    bad.status = SampleStatus::kRejected;
    bad.reason = RejectReason::kInputStampNotIncreasing;
    bad.detail = "u stamp " + std::to_string(t) + " s is not after the last u";
    return bad;
  }
  sync_.onU(t, now, released_);  // the y's that waited for this u
  processReleased();
  return std::nullopt;
}

void SamplePipeline::pushY(double t, const Vector& y, double now) {
  sync_.push(t, y, now, released_);
  processReleased();
}

void SamplePipeline::poll(double now) {
  sync_.poll(now, released_);
  processReleased();
}

int SamplePipeline::flush(double now) {
  sync_.flush(now, released_);
  const int flushed = static_cast<int>(released_.size());
  processReleased();
  return flushed;
}

std::optional<double> SamplePipeline::observeClock(double clock, double now, double tolerance) {
  const std::optional<double> before = last_clock_;
  last_clock_ = clock;
  if (!before || !(clock < *before - tolerance)) return std::nullopt;
  flush(now);  // the old time line's y's, with its u's
  estimator_.reinitialize();
  held_input_.clear();
  sync_.restart();
  return before;
}

void SamplePipeline::processReleased() {
  std::vector<ReleasedOutput> ready;
  ready.swap(released_);  // a sink may push again: it cannot touch what is being walked
  for (const ReleasedOutput& r : ready) process(r);
  ready.clear();
  if (released_.empty()) released_.swap(ready);  // keep the capacity
}

void SamplePipeline::process(const ReleasedOutput& released) {
  Sample sample;
  sample.t = released.item.t;
  sample.y = released.item.y;
  if (estimator_.initialized())
    sample.u = held_input_.heldOver(estimator_.lastTime(), sample.t).value_or(Vector());
  const double t_prev = estimator_.lastTime();  // t_{k-1} (before this sample moves it)
  const EstimatorStep step = estimator_.process(sample);
  const ProcessedSample out{sample, step, t_prev, released};
  if (estimated_) estimated_(out);
  // The followers read the estimator only: after the step (rejected: no-ops)
  kalman_.follow(estimator_, sample, step);  // the same accepted samples
  if (diagnosis_) diagnosis_->follow(estimator_, sample, step);
  if (followed_) followed_(out);
}

}  // namespace reset_uio
