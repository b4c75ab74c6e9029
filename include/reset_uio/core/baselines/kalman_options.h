#pragma once
// Which Kalman baselines run beside the R-UIO (kalman_baselines.h) and their tuning: what a
// caller that only asks for them (the sampled simulation's options, the Monte Carlo, the
// design) needs, without the filters themselves.
#include <string>

namespace reset_uio {

// q_v of the augmented filter, (units of v)²/s: a random walk whose std grows by 1 unit of
// v per √s, the order of the demo's |v'| ≤ 1. Measured on the paper example (100 Hz,
// σ = 0.05, v = 0.5 sin 2t + 0.2, 60 s; doc/kalman.md): the steady RMS is within 8 % of
// its best (q_v ≈ 0.3) over [0.1, 1], +65 % at 100 but +87 % at 0.01 and 5× at 0.001:
// too small a q_v costs more than too large, so the default sits at the top of the flat part.
constexpr double kDefaultKalmanQv = 1.0;
// Var v(0) of the augmented filter, (units of v)²: v(0) is not known; 1 is the scale of the
// demo's signals. It barely matters: on the run above the transient ‖e‖₂ is 0.645-0.678
// for any Var v(0) in [0, 100] and the steady RMS does not change.
constexpr double kDefaultKalmanVVariance0 = 1.0;

enum class KalmanMode { kNone, kAugmented, kGdm, kBoth };
// "none" | "augmented" | "gdm" | "both"; Error(kConfig, "kalman") otherwise.
KalmanMode kalmanModeFromString(const std::string& text);
const char* toString(KalmanMode mode);

struct KalmanOptions {
  KalmanMode mode = KalmanMode::kNone;
  double q_v = kDefaultKalmanQv;
  double v_variance0 = kDefaultKalmanVVariance0;
  bool augmented() const { return mode == KalmanMode::kAugmented || mode == KalmanMode::kBoth; }
  bool gdm() const { return mode == KalmanMode::kGdm || mode == KalmanMode::kBoth; }
  void validate() const;  // Error(kConfig, "q_v" / "v_variance0")
};

}  // namespace reset_uio
