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
  // The last u stamped at or before t_start (binary search: the history may hold thousands).
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t_start + kStampTolerance,
                                      [](double s, const Stamped& x) { return s < x.t; });
  if (after != samples_.begin()) return std::prev(after)->u;
  if (!samples_.empty() && samples_.front().t <= t_end + kStampTolerance)
    return samples_.front().u;
  return std::nullopt;
}

}  // namespace reset_uio
