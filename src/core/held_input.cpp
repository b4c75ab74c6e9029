#include "reset_uio/core/held_input.h"

#include <algorithm>

namespace reset_uio {

namespace {
constexpr double kStampTolerance = 1e-9;  // seconds: equal stamps of u and y match
}

void HeldInput::push(double t, const Vector& u) {
  const auto later = std::upper_bound(samples_.begin(), samples_.end(), t,
                                      [](double s, const Stamped& x) { return s < x.t; });
  samples_.insert(later, Stamped{t, u});
  while (samples_.size() > 1 && samples_.front().t < samples_.back().t - history_)
    samples_.pop_front();
}

std::optional<Vector> HeldInput::heldOver(double t_start, double t_end) const {
  std::optional<Vector> held;
  for (const auto& s : samples_) {
    if (s.t > t_start + kStampTolerance) break;
    held = s.u;
  }
  if (held) return held;
  if (!samples_.empty() && samples_.front().t <= t_end + kStampTolerance)
    return samples_.front().u;
  return std::nullopt;
}

}  // namespace reset_uio
