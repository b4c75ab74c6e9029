#pragma once
// The common face of the Kalman baselines (augmented_kalman.h, gillijns_de_moor.h): a
// discrete filter run on the very samples the R-UIO gets (Sample of sample_check.h:
// y(t_k) and the u held over [t_{k-1}, t_k]). reset(x̂0, P0) sets the prior; the next
// accepted sample is the filter's k = 0 (a measurement update of the prior, nothing
// predicted), every later one predicts over h = t_k - t_{k-1} (any h > 0: the step is
// re-discretised when h changes) and updates with y_k.
// The plant's y carries white noise of std σ per output (sampled_plant.h), so R = σ² I;
// for σ = 0 R = kMinMeasurementVariance I keeps the innovation covariance invertible.
// Bad samples are rejected with a reason (checkSample, as the SampledEstimator) and leave
// the filter untouched: never a throw, never a non-finite estimate.
#include <string>

#include "reset_uio/core/model/linear_system.h"
#include "reset_uio/core/input/sample_check.h"

namespace reset_uio {

// R for σ = 0, (units of y)²: a noise-free y of a sensor resolving 1e-6 units. The filters
// invert C P Cᵀ + R; with R = 0 and a P that has converged to 0 in some direction they
// could not. Small enough to leave a noise-free run exact to ~1e-9 (test_kalman_baselines).
constexpr double kMinMeasurementVariance = 1e-12;

struct FilterStep {
  SampleStatus status = SampleStatus::kRejected;  // kInitialized, kFlowed or kRejected
  RejectReason reason = RejectReason::kNone;
  std::string detail;                             // why it was rejected
  double dt = 0.0;                                // seconds predicted (0 at k = 0)
};

class SampleFilter {
 public:
  // Error(kSize/kNonFinite) naming the matrix if the plant is not valid; Error(kConfig,
  // "noise_sigma") unless σ is finite and ≥ 0.
  SampleFilter(const LinearSystem& plant, double noise_sigma);
  virtual ~SampleFilter() = default;

  // The prior of x at the next accepted sample: x̂0 (n) and P0 (n×n symmetric ≥ 0).
  // Error(kSize/kNonFinite, "x_hat0"/"P0"), Error(kConfig, "P0") if not symmetric ≥ 0.
  void reset(const Vector& x_hat0, const Matrix& P0);
  FilterStep step(const Sample& sample);
  // σ of the next sample on; Error(kConfig, "noise_sigma") as in the constructor.
  void setNoiseSigma(double noise_sigma);

  // False before reset() and after a step whose result was not finite (then rejected as
  // kNumerical): reset() again to restart.
  bool initialized() const { return initialized_; }
  double lastTime() const { return t_last_; }
  const Vector& estimate() const { return x_hat_; }  // x̂_{k|k}
  const Matrix& covariance() const { return P_; }    // P_{k|k} of x̂_{k|k} - x_k
  double measurementVariance() const;                 // σ², or kMinMeasurementVariance
  const LinearSystem& plant() const { return plant_; }

 protected:
  // The prior was set (n entries checked): the derived filter extends it (e.g. with v).
  virtual void prime(const Vector& x_hat0, const Matrix& P0) = 0;
  // k = 0: the measurement update of the prior with y_0. Returns false, the state
  // untouched, if the result is not finite.
  virtual bool start(const Vector& y) = 0;
  // k ≥ 1: predict over h with u held, update with y. Same contract as start().
  virtual bool advance(double h, const Vector& u, const Vector& y) = 0;
  // The derived filter's x̂_{k|k} and P_{k|k} after an accepted sample.
  void publish(const Vector& x_hat, const Matrix& P) { x_hat_ = x_hat; P_ = P; }
  Matrix R() const { return measurementVariance() * Matrix::Identity(plant_.p(), plant_.p()); }

 private:
  LinearSystem plant_;
  double sigma_ = 0.0;
  bool primed_ = false, initialized_ = false, started_ = false;
  double t_last_ = 0.0;
  Vector x_hat_;
  Matrix P_;
};

// Joseph form of the update x̂ = x̂⁻ + K (y - H x̂⁻) for any gain K:
//   P = (I - K H) P⁻ (I - K H)ᵀ + K R Kᵀ   (symmetric ≥ 0 to rounding, unlike (I - K H) P⁻).
Matrix josephUpdate(const Matrix& P_prior, const Matrix& K, const Matrix& H, const Matrix& R);
// P is usable as a covariance: finite, no diagonal entry below -1e-9·max(1, max diagonal)
// (rounding). A step that breaks it (e.g. an interval of 1e300 s) is a numerical failure.
bool isCovariance(const Matrix& P);

}  // namespace reset_uio
