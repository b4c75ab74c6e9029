#pragma once
// The known input u as a sampled-data system sees it: every u sample holds from its stamp
// on (zero-order hold), so the flow over [t_{k-1}, t_k] uses the u in force at t_{k-1}.
// Samples arrive stamped (seconds, any clock) and possibly out of order with y; this keeps
// a short history so the choice does not depend on which topic arrived first.
#include <deque>
#include <optional>

#include "reset_uio/core/linear_system.h"

namespace reset_uio {

class HeldInput {
 public:
  explicit HeldInput(double history_seconds = 5.0) : history_(history_seconds) {}

  // Records u(t); older entries than history_seconds before the newest are dropped.
  void push(double t, const Vector& u);
  // The input held over [t_start, t_end]: the latest sample with stamp ≤ t_start, else the
  // earliest with stamp ≤ t_end (u started inside the interval); nullopt if neither.
  std::optional<Vector> heldOver(double t_start, double t_end) const;
  bool empty() const { return samples_.empty(); }
  void clear() { samples_.clear(); }

 private:
  struct Stamped {
    double t;
    Vector u;
  };
  double history_;
  std::deque<Stamped> samples_;  // sorted by t
};

}  // namespace reset_uio
