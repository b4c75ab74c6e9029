#include "reset_uio/core/input/input_sync.h"

#include <cmath>
#include <utility>

#include "reset_uio/core/input/held_input.h"

namespace reset_uio {

bool InputArrived::ready(const HeldOutput& y) const {
  return !y.t_prev || newest_u >= *y.t_prev - kInputStampTolerance;
}

InputSynchronizer::InputSynchronizer(bool needs_input, double sync_timeout, std::size_t max_held)
    : waits_(needs_input && std::isfinite(sync_timeout) && sync_timeout > 0.0),
      queue_(InputArrived{}, waits_ ? sync_timeout : 0.0, max_held) {}

void InputSynchronizer::push(double t, const Vector& y, double arrival,
                             std::vector<ReleasedOutput>& released) {
  HeldOutput item{t, y, std::nullopt};
  // t_{k-1} only for a y that advances; the first, or one the estimator rejects, needs no u
  const bool advances = std::isfinite(t) && (!last_y_ || t > *last_y_);
  if (advances) {
    item.t_prev = last_y_;
    last_y_ = t;
  }
  if (!waits_) {
    released.push_back(ReleasedOutput{std::move(item), 0.0, ReleaseReason::kReady});
    return;
  }
  queue_.push(std::move(item), arrival, released);
}

void InputSynchronizer::onU(double t_u, double now, std::vector<ReleasedOutput>& released) {
  double& newest = queue_.rule().newest_u;
  if (std::isfinite(t_u) && t_u > newest) newest = t_u;
  queue_.release(now, released);
}

void InputSynchronizer::restart() {
  last_y_.reset();
  queue_.rule().newest_u = -std::numeric_limits<double>::infinity();
}

}  // namespace reset_uio
