#include "reset_uio/core/baselines/kalman_options.h"

#include "reset_uio/core/baselines/augmented_kalman.h"
#include "reset_uio/core/common/errors.h"

namespace reset_uio {

KalmanMode kalmanModeFromString(const std::string& text) {
  for (KalmanMode mode : {KalmanMode::kNone, KalmanMode::kAugmented, KalmanMode::kGdm, KalmanMode::kBoth})
    if (text == toString(mode)) return mode;
  throw Error(ErrorKind::kConfig, "kalman", "'" + text + "': expected none, augmented, gdm or both");
}

const char* toString(KalmanMode mode) {
  switch (mode) {
    case KalmanMode::kNone: return "none";
    case KalmanMode::kAugmented: return "augmented";
    case KalmanMode::kGdm: return "gdm";
    case KalmanMode::kBoth: return "both";
  }
  return "none";
}

void KalmanOptions::validate() const { AugmentedKalmanOptions{q_v, v_variance0, 0.0}.validate(); }

}  // namespace reset_uio
