#include "reset_uio/core/input_sync.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "reset_uio/core/held_input.h"

namespace reset_uio {

const char* toString(ReleaseReason reason) {
  switch (reason) {
    case ReleaseReason::kReady: return "ready";
    case ReleaseReason::kTimeout: return "timeout";
    case ReleaseReason::kQueueFull: return "queue_full";
    case ReleaseReason::kFlushed: return "flushed";
  }
  return "unknown";
}

InputSynchronizer::InputSynchronizer(bool needs_input, double sync_timeout, std::size_t max_held)
    : waits_(needs_input && std::isfinite(sync_timeout) && sync_timeout > 0.0),
      timeout_(waits_ ? sync_timeout : 0.0),
      max_held_(max_held < 1 ? 1 : max_held) {}

void InputSynchronizer::push(double t, const Vector& y, double arrival,
                             std::vector<ReleasedOutput>& released) {
  Entry e{ReleasedOutput{t, y, 0.0, ReleaseReason::kReady}, arrival, std::nullopt};
  // t_{k-1} only for a y that advances; the first, or one the estimator rejects, needs no u
  const bool advances = std::isfinite(t) && (!last_y_ || t > *last_y_);
  if (advances) {
    e.t_prev = last_y_;
    last_y_ = t;
  }
  if (!waits_) {
    released.push_back(std::move(e.out));
    return;
  }
  if (queue_.size() >= max_held_) releaseFront(arrival, ReleaseReason::kQueueFull, released);
  queue_.push_back(std::move(e));
  releaseDue(arrival, released);
}

void InputSynchronizer::onU(double t_u, double now, std::vector<ReleasedOutput>& released) {
  if (std::isfinite(t_u) && t_u > newest_u_) newest_u_ = t_u;
  releaseDue(now, released);
}

void InputSynchronizer::poll(double now, std::vector<ReleasedOutput>& released) {
  releaseDue(now, released);
}

void InputSynchronizer::flush(double now, std::vector<ReleasedOutput>& released) {
  while (!queue_.empty()) releaseFront(now, ReleaseReason::kFlushed, released);
}

void InputSynchronizer::restart() {
  last_y_.reset();
  newest_u_ = -std::numeric_limits<double>::infinity();
}

std::optional<double> InputSynchronizer::nextDeadline() const {
  if (queue_.empty()) return std::nullopt;
  return queue_.front().arrival + timeout_;
}

bool InputSynchronizer::ready(const Entry& e) const {
  return !e.t_prev || newest_u_ >= *e.t_prev - kInputStampTolerance;
}

void InputSynchronizer::releaseFront(double now, ReleaseReason reason,
                                     std::vector<ReleasedOutput>& released) {
  Entry& e = queue_.front();
  e.out.reason = reason;
  e.out.waited = std::isfinite(now - e.arrival) ? std::max(0.0, now - e.arrival) : 0.0;
  released.push_back(std::move(e.out));
  queue_.pop_front();
}

void InputSynchronizer::releaseDue(double now, std::vector<ReleasedOutput>& released) {
  // In order: a y behind a held one waits for it (t_{k-1} only grows along the queue, so
  // readiness is a prefix; a timeout releases the front and the loop goes on behind it).
  while (!queue_.empty()) {
    const Entry& front = queue_.front();
    if (ready(front))
      releaseFront(now, ReleaseReason::kReady, released);
    else if (!(now < front.arrival + timeout_))  // = nextDeadline(); a NaN clock: at once
      releaseFront(now, ReleaseReason::kTimeout, released);
    else
      break;
  }
}

}  // namespace reset_uio
