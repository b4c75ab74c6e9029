#include "reset_uio/core/input/held_input.h"

#include <algorithm>
#include <cmath>

namespace reset_uio {

bool HeldInput::push(double t, const Vector& u) {
  if (!std::isfinite(t) || (!samples_.empty() && !(t > samples_.back().t))) return false;
  samples_.push_back(Stamped{t, u});
  while (samples_.size() > max_samples_ ||
         (samples_.size() > 1 && samples_.front().t < t - history_))
    samples_.pop_front();
  return true;
}

std::optional<Vector> HeldInput::heldOver(double t_start, double t_end) const {
  // The last u stamped at or before t_start (binary search: the history may hold thousands).
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t_start + kInputStampTolerance,
                                      [](double s, const Stamped& x) { return s < x.t; });
  if (after != samples_.begin()) return std::prev(after)->u;
  if (!samples_.empty() && samples_.front().t <= t_end + kInputStampTolerance)
    return samples_.front().u;
  return std::nullopt;
}

}  // namespace reset_uio
