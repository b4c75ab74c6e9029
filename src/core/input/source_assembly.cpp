#include "reset_uio/core/input/source_assembly.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/input/held_input.h"

namespace reset_uio {

namespace {
constexpr double kStampTolerance = kInputStampTolerance;  // seconds: equal stamps match
}

SourceAssembler::SourceAssembler(std::vector<AssemblySource> sources, AssemblyRule rule,
                                 int trigger, double timeout, std::size_t max_samples)
    : sources_(std::move(sources)), rule_(rule), trigger_(trigger), timeout_(timeout),
      max_samples_(std::max<std::size_t>(max_samples, 1)), held_(sources_.size()),
      waiting_(SourcesCaughtUp{this}, timeout, max_samples_) {
  if (sources_.empty()) throw Error(ErrorKind::kConfig, "sources", "at least one source");
  for (const AssemblySource& s : sources_) {
    if (s.width < 1) throw Error(ErrorKind::kConfig, "sources", "every source gives >= 1 entry");
    offset_.push_back(width_);
    width_ += s.width;
  }
  if (rule_ == AssemblyRule::kTrigger && (trigger_ < 0 || trigger_ >= size()))
    throw Error(ErrorKind::kConfig, "trigger", "must be a source index 0.." + std::to_string(size() - 1));
  if (!std::isfinite(timeout_) || timeout_ < 0.0)
    throw Error(ErrorKind::kConfig, "timeout", "must be finite and >= 0");
}

void SourceAssembler::add(int source, double t, const Vector& values, double now) {
  if (source < 0 || source >= size() || values.size() != sources_[source].width || !std::isfinite(t))
    return;
  if (rule_ == AssemblyRule::kUpdate) {
    held_[source].assign(1, Stamped{t, values});
    if (std::any_of(held_.begin(), held_.end(), [](const auto& h) { return h.empty(); })) return;
    AssembledSample s;
    s.t = t;
    s.value.resize(width_);
    for (int i = 0; i < size(); ++i) placeSlice(i, held_[i].back().values, s.value);
    out_.push_back(std::move(s));
    return;
  }
  if (source == trigger_)
    addTrigger(t, values, now);
  else
    addHeld(source, t, values);
  drain(now);
}

void SourceAssembler::addHeld(int source, double t, const Vector& values) {
  std::deque<Stamped>& h = held_[source];
  if (!h.empty() && t < h.back().t - kStampTolerance) h.clear();  // went back: a new pass
  if (!h.empty() && std::abs(t - h.back().t) <= kStampTolerance)
    h.back().values = values;  // the same stamp again: the newer values
  else
    h.push_back(Stamped{t, values});
  while (h.size() > max_samples_) h.pop_front();
}

void SourceAssembler::addTrigger(double t, const Vector& values, double now) {
  if (!waiting_.empty() && t < waiting_.back().t - kStampTolerance)
    waiting_.flush(now, released_);  // the trigger went back: what waits belongs to the old pass
  waiting_.push(Waiting{t, values}, now, released_);  // the oldest out when full
  assemble();
}

std::vector<AssembledSample> SourceAssembler::poll(double now) {
  drain(now);
  std::vector<AssembledSample> out;
  out.swap(out_);
  return out;
}

void SourceAssembler::drain(double now) {
  waiting_.release(now, released_);
  assemble();
}

void SourceAssembler::flush(double now) {
  drain(now);
  waiting_.flush(now, released_);
  assemble();
}

void SourceAssembler::assemble() {
  for (const Released<Waiting>& r : released_) release(r.item, r.late());
  released_.clear();
}

void SourceAssembler::clear() {
  for (auto& h : held_) h.clear();
  waiting_.clear();
  released_.clear();
  out_.clear();
}

bool SourceAssembler::ready(double t) const {
  for (int i = 0; i < size(); ++i)
    if (i != trigger_ && sources_[i].wait && (held_[i].empty() || held_[i].back().t < t - kStampTolerance))
      return false;
  return true;
}

void SourceAssembler::release(const Waiting& w, bool timed_out) {
  AssembledSample s;
  s.t = w.t;
  s.value = Vector::Constant(width_, std::numeric_limits<double>::quiet_NaN());
  placeSlice(trigger_, w.values, s.value);
  for (int i = 0; i < size(); ++i) {
    if (i == trigger_) continue;
    // the latest sample stamped ≤ t (zero-order hold)
    const auto after = std::upper_bound(held_[i].begin(), held_[i].end(), w.t + kStampTolerance,
                                        [](double t, const Stamped& x) { return t < x.t; });
    if (after == held_[i].begin()) {
      if (s.missing_source < 0) s.missing_source = i;
      continue;
    }
    placeSlice(i, std::prev(after)->values, s.value);
  }
  s.status = s.missing_source >= 0 ? AssembledStatus::kMissing
             : timed_out           ? AssembledStatus::kTimedOut
                                   : AssembledStatus::kComplete;
  out_.push_back(std::move(s));
  prune(w.t);
}

void SourceAssembler::prune(double t) {
  for (auto& h : held_)
    while (h.size() >= 2 && h[1].t <= t + kStampTolerance) h.pop_front();
}

void SourceAssembler::placeSlice(int source, const Vector& values, Vector& into) const {
  into.segment(offset_[source], sources_[source].width) = values;
}

}  // namespace reset_uio
