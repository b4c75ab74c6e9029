#pragma once
// One vector (the node's y or u) assembled from several sources, each giving a fixed slice
// of its entries at its own stamps (doc/input_sources.md). Two rules:
//  kTrigger   one source is the trigger: a sample at each of its stamps t, every other
//             source's slice its latest sample stamped ≤ t (zero-order hold, as HeldInput;
//             an equal stamp matches exactly). While another source's newest stamp is < t
//             (it may still deliver the sample for t), the sample waits for it, until that
//             source delivers one stamped ≥ t or `timeout` (arrival clock) has passed since
//             the trigger's sample arrived: so the arrival order across topics does not
//             change the result (the hold queue of hold_queue.h, "every waited-for source
//             has a sample stamped ≥ t" its ready rule). A source with wait = false is held without waiting (a
//             slow source). A timed-out sample still goes out, flagged; one with no sample
//             ≤ t from some source goes out as kMissing (the caller rejects it).
//  kUpdate    every sample of any source updates its slice; the whole vector goes out at
//             that sample's stamp once every source has delivered once.
// Stamps are seconds of any clock, arrival times `now` of another (monotone: the node's
// steady clock). A source whose stamp goes back (a looping bag) restarts its history; the
// trigger going back sends out its waiting samples first (flagged timed out).
// Bounded: per source at most max_samples held, and the waiting samples too (the oldest
// is sent out, flagged, when one more arrives). ROS-free; add/poll never throw.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "reset_uio/core/input/hold_queue.h"
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

enum class AssemblyRule { kTrigger, kUpdate };

struct AssemblySource {
  int width = 1;        // entries of the vector this source gives, in source order
  bool wait = true;     // kTrigger: wait for this source's sample at the trigger's stamp
};

enum class AssembledStatus { kComplete, kTimedOut, kMissing };

struct AssembledSample {
  double t = 0.0;
  Vector value;                           // all sources' slices, in source order
  AssembledStatus status = AssembledStatus::kComplete;
  int missing_source = -1;                // kMissing: the first source with no sample ≤ t
};

constexpr double kDefaultSourceTimeout = kDefaultHoldTimeout;  // s of arrival time a sample waits
constexpr std::size_t kDefaultSourceSamples = 1000;  // held per source, and waiting

class SourceAssembler {
 public:
  // trigger: the trigger's index (kTrigger; 0..size-1), ignored by kUpdate. Error(kConfig)
  // naming "sources"/"trigger"/"timeout" when the arguments do not fit.
  SourceAssembler(std::vector<AssemblySource> sources, AssemblyRule rule, int trigger = 0,
                  double timeout = kDefaultSourceTimeout,
                  std::size_t max_samples = kDefaultSourceSamples);
  SourceAssembler(const SourceAssembler&) = delete;  // the ready rule points at this
  SourceAssembler& operator=(const SourceAssembler&) = delete;

  // Source i's slice (width entries; anything else is ignored: the caller checks) at stamp t,
  // arrived at `now`. The samples then ready (or timed out) join the queue poll() returns.
  void add(int source, double t, const Vector& values, double now);
  // The assembled samples ready at `now` (timeouts included), in stamp order; emptied.
  std::vector<AssembledSample> poll(double now);
  // Every waiting sample, ready or not, joins the queue poll() returns (flagged timed out
  // unless ready): at shutdown, so nothing that arrived is lost unseen.
  void flush(double now);
  // The time at which the oldest waiting sample times out; nullopt when none waits.
  std::optional<double> nextDeadline() const { return waiting_.nextDeadline(); }
  int size() const { return static_cast<int>(sources_.size()); }
  int width() const { return width_; }
  void clear();

 private:
  struct Stamped {
    double t;
    Vector values;
  };
  struct Waiting {  // a trigger sample
    double t;
    Vector values;
  };
  struct SourcesCaughtUp {  // the ready rule: every waited-for source has a sample stamped ≥ t
    const SourceAssembler* assembler;
    bool ready(const Waiting& w) const { return assembler->ready(w.t); }
  };
  void addHeld(int source, double t, const Vector& values);
  void addTrigger(double t, const Vector& values, double now);
  void drain(double now);       // releases the waiting samples ready or timed out at now
  bool ready(double t) const;
  void assemble();              // released_ → out_
  void release(const Waiting& w, bool timed_out);
  void prune(double t);         // keeps each source's latest sample ≤ t and the newer ones
  void placeSlice(int source, const Vector& values, Vector& into) const;

  std::vector<AssemblySource> sources_;
  std::vector<int> offset_;
  int width_ = 0;
  AssemblyRule rule_;
  int trigger_;
  double timeout_;
  std::size_t max_samples_;
  std::vector<std::deque<Stamped>> held_;  // per source, increasing t (kUpdate: the newest only)
  HoldQueue<Waiting, SourcesCaughtUp> waiting_;  // the trigger's samples, increasing t
  std::vector<Released<Waiting>> released_;
  std::vector<AssembledSample> out_;
};

}  // namespace reset_uio
