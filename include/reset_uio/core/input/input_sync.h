#pragma once
// Which y samples may be processed now, so that the estimate does not depend on whether u
// or y arrived first (the u/y wait, doc/input_sync.md). The flow over [t_{k-1}, t_k] uses the u
// in force at t_{k-1} (HeldInput::heldOver: ZOH from each u's stamp). u stamps only advance
// (HeldInput refuses the others) and one topic keeps its order (TCP), so once a u stamped at
// or after t_{k-1} has arrived no later u can change that choice: y_k is ready then. Until
// then it is held, and so is every y behind it (they are processed in arrival order).
// A y is released anyway, flagged late, once it has waited sync_timeout since its arrival
// (the caller then flows with the u it holds), or when more than max_held are waiting: the
// hold queue's rules (hold_queue.h), with "a u at or after t_{k-1} arrived" as its ready rule.
// No wait at all when no u is needed (B = 0: needs_input false) or sync_timeout = 0, for
// the first y after a (re)start (it only initialises; nothing flows), and for a y whose
// stamp does not advance (the estimator rejects it; it still leaves in order).
// t_{k-1} is taken as the newest y stamp pushed before y_k: ≥ the estimator's last accepted
// stamp, so the wait is never shorter than needed (a rejected y only makes the wait longer).
// A u within HeldInput's 1 ns match of t_{k-1} counts as at t_{k-1}: exact unless u
// samples come less than 2 ns apart.
// Clocks: y and u stamps are the samples' own (seconds, ROS time); `arrival` and `now` are
// the caller's monotonic wall clock (the node's ros::SteadyTime), because sync_timeout is a
// transport allowance: it must mean the same wall seconds under /use_sim_time, before the
// first /clock, and under `rosbag play -r`, and a steady clock never jumps with NTP.
// Never throws on the per-sample calls; memory is bounded by max_held entries.
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "reset_uio/core/input/hold_queue.h"
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

constexpr double kDefaultSyncTimeout = kDefaultHoldTimeout;  // s of wall time a y waits for its u
// 10 000 y: 2 s at 5 kHz, far above sync_timeout's usual share; about 0.6 MB at p = 2.
constexpr std::size_t kDefaultMaxHeldOutputs = 10000;

struct HeldOutput {
  double t = 0.0;                // the y's stamp (seconds)
  Vector y;
  std::optional<double> t_prev;  // t_{k-1} it needs a u at or after; empty: none
};
using ReleasedOutput = Released<HeldOutput>;  // item.t, item.y, waited, reason, late()

// The u/y wait's ready rule: a u stamped at or after t_{k-1} (within 1 ns) has arrived.
struct InputArrived {
  double newest_u = -std::numeric_limits<double>::infinity();
  bool ready(const HeldOutput& y) const;
};

class InputSynchronizer {
 public:
  // sync_timeout: wall seconds (finite ≥ 0; anything else is treated as 0: no wait).
  InputSynchronizer(bool needs_input, double sync_timeout,
                    std::size_t max_held = kDefaultMaxHeldOutputs);

  // Each call appends the y samples it releases to `released`, oldest first.
  // A y stamped t arriving at wall time `arrival`; released at once when ready.
  void push(double t, const Vector& y, double arrival, std::vector<ReleasedOutput>& released);
  // A u stamped t_u was accepted (HeldInput::push returned true) at wall time `now`: the
  // y's it makes ready (and any that timed out meanwhile).
  void onU(double t_u, double now, std::vector<ReleasedOutput>& released);
  // At wall time `now`: the y's that are ready or have waited sync_timeout.
  void poll(double now, std::vector<ReleasedOutput>& released) { queue_.release(now, released); }
  // Everything held, in order, flagged kFlushed (before the caller restarts, at shutdown).
  void flush(double now, std::vector<ReleasedOutput>& released) { queue_.flush(now, released); }
  // Forgets t_{k-1} and the newest u: after the caller cleared its HeldInput and restarted
  // the estimator (ROS time jumped back). flush() first: held y's would otherwise stay.
  void restart();

  bool waits() const { return waits_; }  // needs_input and sync_timeout > 0
  std::size_t held() const { return queue_.size(); }
  // Wall time at which the oldest held y times out; nullopt when none is held.
  std::optional<double> nextDeadline() const { return queue_.nextDeadline(); }
  double syncTimeout() const { return queue_.timeout(); }

 private:
  bool waits_;
  HoldQueue<HeldOutput, InputArrived> queue_;
  std::optional<double> last_y_;  // the newest finite y stamp pushed since the (re)start
};

}  // namespace reset_uio
