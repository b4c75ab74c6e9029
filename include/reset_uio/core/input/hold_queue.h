#pragma once
// Hold until ready, or until a timeout: the one queue behind the u/y wait (input_sync.h: a y
// waits for the u in force at its t_{k-1}) and the y-source assembly (source_assembly.h: a
// trigger sample waits for the other sources' samples at its stamp). Items leave in arrival
// order: the front leaves when the ready rule says so (kReady), when it has waited `timeout`
// on the caller's arrival clock (kTimeout), when one more item would exceed max_held
// (kQueueFull: the oldest leaves), or on flush() (kFlushed: a restart or shutdown). An item
// behind a waiting one waits for it.
// The rule is a type with `bool ready(const Item&) const`; the queue owns it, and its owner
// updates it (the newest u stamp; the sources' samples) and then calls release().
// Clocks: `arrival` and `now` are the caller's monotonic clock (the node's steady clock),
// never the sample stamps: a timeout is a transport allowance in wall seconds. A NaN clock
// releases at once. Never throws; memory is bounded by max_held items.
#include <cmath>
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

namespace reset_uio {

constexpr double kDefaultHoldTimeout = 0.05;  // s of wall time an item waits (both queues)

enum class ReleaseReason {
  kReady,      // the rule holds: nothing is missing
  kTimeout,    // waited `timeout` (late)
  kQueueFull,  // pushed out by the max_held-th item behind it (late)
  kFlushed     // released by flush(): before a restart, at shutdown (late)
};
const char* toString(ReleaseReason reason);  // "ready", "timeout", "queue_full", "flushed"

template <class Item>
struct Released {
  Item item;
  double waited = 0.0;  // clock seconds between its arrival and its release
  ReleaseReason reason = ReleaseReason::kReady;
  bool late() const { return reason != ReleaseReason::kReady; }
};

template <class Item, class Rule>
class HoldQueue {
 public:
  using Out = std::vector<Released<Item>>;

  // timeout: finite >= 0 (anything else is 0: every item leaves at once, late unless ready).
  HoldQueue(Rule rule, double timeout, std::size_t max_held)
      : rule_(std::move(rule)),
        timeout_(std::isfinite(timeout) && timeout > 0.0 ? timeout : 0.0),
        max_held_(max_held < 1 ? 1 : max_held) {}

  // Each call appends what it releases to `out`, oldest first.
  void push(Item item, double arrival, Out& out) {
    if (queue_.size() >= max_held_) releaseFront(arrival, ReleaseReason::kQueueFull, out);
    queue_.push_back(Entry{std::move(item), arrival});
    release(arrival, out);
  }
  // The front items that are ready or have waited `timeout` at `now`.
  void release(double now, Out& out) {
    while (!queue_.empty()) {
      const Entry& front = queue_.front();
      if (rule_.ready(front.item))
        releaseFront(now, ReleaseReason::kReady, out);
      else if (!(now < front.arrival + timeout_))  // = nextDeadline(); a NaN clock: at once
        releaseFront(now, ReleaseReason::kTimeout, out);
      else
        break;
    }
  }
  // Everything held, in order, flagged kFlushed.
  void flush(double now, Out& out) {
    while (!queue_.empty()) releaseFront(now, ReleaseReason::kFlushed, out);
  }
  void clear() { queue_.clear(); }

  // The clock time at which the oldest item times out; nullopt when none is held.
  std::optional<double> nextDeadline() const {
    if (queue_.empty()) return std::nullopt;
    return queue_.front().arrival + timeout_;
  }
  std::size_t size() const { return queue_.size(); }
  bool empty() const { return queue_.empty(); }
  const Item& back() const { return queue_.back().item; }  // the newest (not empty())
  double timeout() const { return timeout_; }
  Rule& rule() { return rule_; }
  const Rule& rule() const { return rule_; }

 private:
  struct Entry {
    Item item;
    double arrival;
  };
  void releaseFront(double now, ReleaseReason reason, Out& out) {
    Entry& e = queue_.front();
    const double waited = now - e.arrival;
    out.push_back(Released<Item>{std::move(e.item), std::isfinite(waited) && waited > 0.0 ? waited : 0.0, reason});
    queue_.pop_front();
  }

  Rule rule_;
  double timeout_;
  std::size_t max_held_;
  std::deque<Entry> queue_;
};

}  // namespace reset_uio
