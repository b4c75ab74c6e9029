#pragma once
// One repeated log line of reset_uio_node, summarised: the first occurrence is logged at once,
// the repeats within `period` seconds are only counted, and at most one line per period says
// how many there were and gives the last one's text ("... [the last of 41 like it in the last 5.0 s]").
// A flood of any rate then costs at most 1 / period lines per second per kind (time jumps back
// from two interleaved /clock sources, an alarm toggling at the sample rate, a ~reinitialize
// flood), and nothing is silently lost: the count says how many. ROS-free (wall seconds in,
// text out), so the rate is unit-tested; the node logs what it returns.
#include <optional>
#include <string>

namespace reset_uio::ros_io {

constexpr double kLogSummaryPeriod = 5.0;  // s between two lines of one kind

class LogSummary {
 public:
  explicit LogSummary(double period = kLogSummaryPeriod) : period_(period) {}

  // An occurrence at wall time `now` (s) with its full text: the line to log now, or nothing
  // (counted, its text kept for the summary).
  std::optional<std::string> add(double now, const std::string& text);
  // The summary of the repeats held back, once `period` has passed since the last line
  // (call it from a timer, so the last of a flood is told even if no occurrence follows).
  std::optional<std::string> flush(double now);
  long held() const { return held_; }  // repeats counted since the last line

 private:
  std::string summary(double now, long count) const;  // the last text + how many since the last line

  double period_;
  double last_line_ = 0.0;  // wall s of the last line logged
  bool logged_ = false;     // a line logged yet
  long held_ = 0;
  std::string last_text_;
};

}  // namespace reset_uio::ros_io
