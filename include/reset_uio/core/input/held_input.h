#pragma once
// The known input u as a sampled-data system sees it: every u sample holds from its stamp
// on (zero-order hold), so the flow over [t_{k-1}, t_k] uses the u in force at t_{k-1}.
// Samples arrive stamped (seconds, any clock) and possibly out of order with y; this keeps
// a short history so the choice does not depend on which topic arrived first, as long as
// the u in force at t_{k-1} has arrived: InputSynchronizer (input_sync.h) holds y until then.
// The history is bounded twice: by time (history_seconds behind the newest stamp) and by
// count (max_samples), so no stream of stamps can grow it without limit.
#include <cstddef>
#include <deque>
#include <optional>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

// 20 000 samples: 4 s of u at 5 kHz, about 1 MB at q = 1 (the node's RSS grew by 55 bytes
// per held sample when stamps did not advance).
constexpr std::size_t kDefaultHeldInputSamples = 20000;
constexpr double kInputStampTolerance = 1e-9;  // seconds: equal stamps of u and y match

class HeldInput {
 public:
  explicit HeldInput(double history_seconds = 5.0,
                     std::size_t max_samples = kDefaultHeldInputSamples)
      : history_(history_seconds), max_samples_(max_samples < 1 ? 1 : max_samples) {}

  // Records u(t) if t (finite) is after the newest stamp held; a stamp that does not advance
  // (a duplicate, or older) is refused like y's stamp_not_increasing: false, nothing kept.
  // Then entries older than history_seconds before the newest, and the oldest beyond
  // max_samples, are dropped.
  [[nodiscard]] bool push(double t, const Vector& u);
  // The input held over [t_start, t_end]: the latest sample with stamp ≤ t_start, else the
  // earliest with stamp ≤ t_end (u started inside the interval); nullopt if neither.
  std::optional<Vector> heldOver(double t_start, double t_end) const;
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  void clear() { samples_.clear(); }

 private:
  struct Stamped {
    double t;
    Vector u;
  };
  double history_;
  std::size_t max_samples_;
  std::deque<Stamped> samples_;  // strictly increasing t
};

}  // namespace reset_uio
