// libFuzzer target: bytes → estimator options + a stream of (dt, u, y) samples, NaN/Inf/
// huge/denormal values and wrong sizes included → SampledEstimator::process (the one
// per-sample path of the node and `ruio_design replay`: ResetObserver + VertexSupervisor).
// Checked: process() never throws; an accepted sample (not kRejected) leaves finite
// estimate(), baselineEstimate(), vertex errors and V_i, and (bound on) no y entry beyond
// kMaxAutoValue; a rejected one leaves them untouched. With the clock option (the node's
// path, the hardening of stamps) each sample also carries a ROS time that only moves forward
// (0 until the first step, as before /clock) and goes through checkStamp first: an accepted
// stamp fits ros::Time, and the estimator is never ahead of that clock by more than
// max_future (one far-future stamp would wedge it). Shape 0x?e changes noise_sigma,
// reset_floor, κ with fuzzed numbers: a refusal must change nothing, the floor stays finite.
// Seeds: test/fuzz/seeds/fuzz_sample_input/hostile_*, options_floor_inf, burst_auto.
// At exit it prints "[fuzz_sample_input] messages M (accepted A, rejected R)": the count of
// samples (one u, y message pair each) that went through process() in the whole run.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>

#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/input/stamp_check.h"
#include "reset_uio/core/input/value_bound.h"

using reset_uio::Matrix;
using reset_uio::Vector;

namespace {

struct Bytes {
  const uint8_t* p;
  size_t n;
  bool empty() const { return n == 0; }
  uint8_t byte() {
    if (!n) return 0;
    --n;
    return *p++;
  }
  // A number: special values are likely, raw 8-byte doubles possible.
  double number() {
    const uint8_t sel = byte();
    switch (sel % 20) {
      case 0: return std::nan("");
      case 1: return INFINITY;
      case 2: return -INFINITY;
      case 3: return 1e300;
      case 4: return -1e300;
      case 5: return 5e-324;
      case 6: return 0.0;
      case 7: return 1e-12;
      case 8: {
        double d = 0.0;
        uint8_t raw[8] = {0};
        for (auto& b : raw) b = byte();
        std::memcpy(&d, raw, sizeof d);
        return d;
      }
      default: return (int(byte()) - 128) * 0.05 * (sel % 20 - 8);
    }
  }
  Vector vector(long size) {
    Vector v(size);
    for (long i = 0; i < size; ++i) v(i) = number();
    return v;
  }
};

const reset_uio::ObserverConfig& paperConfig() {
  static const reset_uio::ObserverConfig cfg =
      reset_uio::loadObserverConfig(RUIO_SOURCE_DIR "/config/paper_example_observer.yaml");
  return cfg;
}

// Samples per input. A chattering law-3 stream with 8 vertices and dt ~ 1 s makes every
// sample locate up to 100 resets (BM_LocatedResets at -O3: 3.9 ms per sample by bisection,
// 1.7 ms by TOMS 748; many times that under ASan): at 2000 samples one input took > 60 s on
// a loaded machine under bisection (a libFuzzer timeout, not a hang). 256 keeps inputs
// short so the fuzzer executes more of them; long streams are the soak's job.
constexpr int kMaxSamples = 256;

struct MessageCounts {
  unsigned long long accepted = 0, rejected = 0;
  ~MessageCounts() {  // runs at exit(), after libFuzzer's -max_total_time / -runs
    std::fprintf(stderr, "[fuzz_sample_input] messages %llu (accepted %llu, rejected %llu)\n",
                 accepted + rejected, accepted, rejected);
  }
};
MessageCounts counts;

[[noreturn]] void fail(const char* what, int k) {
  std::fprintf(stderr, "BUG at sample %d: %s\n", k, what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const reset_uio::ObserverConfig& cfg = paperConfig();
  const int n = cfg.plant.n(), p = cfg.plant.p(), q = cfg.plant.q();
  Bytes in{data, size};

  reset_uio::EstimatorOptions opt;
  bool clocked = false;
  constexpr double kMaxFuture = 0.5;  // the node's default
  double now = 0.0;
  const uint8_t mode = in.byte();
  opt.supervisor.law = static_cast<reset_uio::ResetLaw>(1 + mode % 4);
  opt.supervisor.rearm = (mode & 4) ? reset_uio::TauRearm::kFreshEntry : reset_uio::TauRearm::kImmediate;
  opt.supervisor.enable_reset = !(mode & 8);
  opt.supervisor.epsilon = (mode & 16) ? 0.5 : 0.005;
  opt.max_gap = (mode & 32) ? 1e6 : 1.0;
  const double half = (mode & 64) ? 1e6 : 2.0;
  opt.box_lower = Vector::Constant(n, -half);
  opt.box_upper = Vector::Constant(n, half);
  opt.x_hat0 = Vector::Zero(n);
  if (mode & 128) {  // one more option byte: the start and the noise (0 when the input ends)
    const uint8_t start = in.byte();
    // x̂(0) and the vertices from each start's fuzzed y (the box cut by the slab; noise 0.05)
    if (!(start & 2)) {
      opt.x_hat0_mode = reset_uio::InitialEstimate::kFromOutput;
      opt.noise_sigma = 0.05;
    }
    opt.noise_sigma_auto = (start & 1) != 0;  // the online σ̂ (noise_estimate.h), its floor and slab
    clocked = (start & 4) != 0;                // a ROS time per sample, checkStamp before process()
    if (start & 8) opt.max_abs_value = INFINITY;  // the bound off: the finiteness checks alone
  }

  reset_uio::SampledEstimator est(cfg, opt);  // valid options: must not throw
  double t = 0.0;
  for (int k = 0; !in.empty() && k < kMaxSamples; ++k) {
    const uint8_t shape = in.byte();
    reset_uio::Sample s;
    if ((shape & 0x0f) == 0x0e) {
      // An options change with fuzzed numbers (noise_sigma, reset_floor, κ: 1e300 and friends,
      // so κ trace(P Σ) overflows): refused whole (Error) or taken; a refusal changes nothing.
      const double floor_before = est.resetFloor(), sigma_before = est.options().noise_sigma;
      const double sigma = in.number(), kappa = in.number();
      const std::optional<double> floor = (shape & 0x10) ? std::optional<double>(in.number()) : std::nullopt;
      try {
        est.setNoiseOptions(sigma, floor, kappa);
      } catch (const reset_uio::Error&) {
        if (!(est.resetFloor() == floor_before && est.options().noise_sigma == sigma_before))
          fail("a refused options change changed the estimator", k);
      }
      if (!(std::isfinite(est.resetFloor()) && est.resetFloor() >= 0.0)) fail("non-finite reset floor after setNoiseOptions", k);
      continue;
    }
    if ((shape & 0x0f) == 0x0f) {
      // Occasionally reinitialise with fuzzed values: Error(kConfig...) is its documented failure.
      try {
        est.reinitialize(in.vector(n));
      } catch (const reset_uio::Error&) {
      }
      continue;
    }
    const double dt = in.number();
    s.t = t + dt;
    if (clocked) now += 0.5 * in.byte();  // ROS time: 0 until the first step, then forward
    const long ys = (shape & 0x10) ? (shape >> 5) % 4 : p;
    const long us = (shape & 0x20) ? (shape >> 6) % 3 : q;
    s.u = in.vector(us);
    s.y = in.vector(ys);
    const Vector before = est.estimate();
    reset_uio::EstimatorStep step;
    if (clocked) {
      if (auto bad = reset_uio::checkStamp(s.t, now, kMaxFuture)) {
        ++counts.rejected;
        continue;
      }
    }
    try {
      step = est.process(s);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "process() threw: %s\n", e.what());
      fail("exception from process()", k);
    }
    if (step.status == reset_uio::SampleStatus::kRejected) {
      ++counts.rejected;
      if (!(est.estimate().array() == before.array()).all() &&
          !(before.array().isNaN().any()))
        fail("a rejected sample changed the estimate", k);
      continue;
    }
    ++counts.accepted;
    if (std::isfinite(s.t)) t = s.t;
    if (!est.estimate().allFinite()) fail("non-finite R-UIO estimate after an accepted sample", k);
    if (!est.baselineEstimate().allFinite()) fail("non-finite C-UIO estimate after an accepted sample", k);
    if (!est.supervisor().vertices().allFinite()) fail("non-finite vertex errors after an accepted sample", k);
    if (!est.supervisor().lyapunov().allFinite()) fail("non-finite V_i after an accepted sample", k);
    if (!opt.max_abs_value && reset_uio::firstBeyond(s.y, reset_uio::kMaxAutoValue) >= 0)
      fail("an accepted y beyond max_abs_value's ceiling", k);
    if (clocked) {
      if (!(s.t <= reset_uio::kMaxStampSeconds)) fail("an accepted stamp ros::Time cannot hold", k);
      if (est.lastTime() > now + kMaxFuture) fail("the estimator is ahead of the clock (wedged)", k);
      for (const auto& r : step.resets)
        if (!(est.startTime() + r.t <= reset_uio::kMaxStampSeconds)) fail("a reset stamp ros::Time cannot hold", k);
    }
    if (!(std::isfinite(est.noiseSigmaEstimate()) && est.noiseSigmaEstimate() >= 0.0))
      fail("non-finite or negative noise sigma estimate", k);
    if (!(std::isfinite(est.resetFloor()) && est.resetFloor() >= 0.0)) fail("non-finite reset floor", k);
  }
  return 0;
}
