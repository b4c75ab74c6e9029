// LogSummary (log_summary.h): the node's repeated log lines under the floods of the hostile
// runs (two interleaved /clock sources: ~50 time jumps back a second; an alarm toggling at
// 250 Hz; ~reinitialize at ~900 calls a second) come out at ≤ 1 / period lines a second, the
// first at once, the count of the held-back ones said in the next line. No ROS master.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reset_uio/ros/log_summary.h"

namespace reset_uio::ros_io {
namespace {

// Lines out of `summary` for events at `rate` per wall second over `seconds`, with the
// node's 10 Hz timer flush; the lines and their times.
std::vector<std::pair<double, std::string>> flood(LogSummary& summary, double rate, double seconds) {
  std::vector<std::pair<double, std::string>> lines;
  double next_flush = 0.1;
  const long events = static_cast<long>(rate * seconds);
  for (long k = 0; k < events; ++k) {
    const double now = k / rate;
    while (next_flush <= now) {
      if (auto line = summary.flush(next_flush)) lines.emplace_back(next_flush, *line);
      next_flush += 0.1;
    }
    if (auto line = summary.add(now, "event " + std::to_string(k))) lines.emplace_back(now, *line);
  }
  for (; next_flush <= seconds + 3.0; next_flush += 0.1)  // the flood stopped: the timer tells the rest
    if (auto line = summary.flush(next_flush)) lines.emplace_back(next_flush, *line);
  return lines;
}

TEST(LogSummary, FloodsComeOutAtMostOneLineAPeriod) {
  for (double rate : {50.0, 250.0, 900.0}) {
    SCOPED_TRACE("rate " + std::to_string(rate));
    LogSummary summary;  // kLogSummaryPeriod = 5 s
    const auto lines = flood(summary, rate, 10.0);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.front().second, "event 0");  // the first at once, as it was
    EXPECT_EQ(lines.front().first, 0.0);
    // ≤ 2 lines a second in every 1 s window (the bound asked for), ≤ 1 per 5 s in fact
    for (double from = 0.0; from < 13.0; from += 0.5) {
      int in_window = 0;
      for (const auto& line : lines) in_window += line.first >= from && line.first < from + 1.0;
      EXPECT_LE(in_window, 1) << "from " << from;
    }
    EXPECT_LE(lines.size(), 4u);  // 10 s of flood + the last flush: 0, 5, 10 s (+ one flush)
    // nothing silently lost: the counts in the summaries add up to every event
    long told = 1;
    for (size_t i = 1; i < lines.size(); ++i) {
      const std::string& text = lines[i].second;
      const size_t at = text.find("[the last of ");
      ASSERT_NE(at, std::string::npos) << text;
      told += std::stol(text.substr(at + 13));
    }
    EXPECT_EQ(told, static_cast<long>(rate * 10.0));
    // the last event's text is in the last line
    EXPECT_EQ(lines.back().second.find("event " + std::to_string(static_cast<long>(rate * 10.0) - 1)), 0u);
  }
}

TEST(LogSummary, RareEventsAreLoggedAsTheyCome) {
  LogSummary summary(2.0);
  EXPECT_EQ(summary.add(0.0, "a").value_or(""), "a");
  EXPECT_EQ(summary.add(3.0, "b").value_or(""), "b");  // > period apart: each its own line
  EXPECT_FALSE(summary.flush(10.0).has_value());       // nothing held back
  EXPECT_FALSE(summary.add(3.5, "c").has_value());     // within the period: held
  EXPECT_EQ(summary.held(), 1);
  EXPECT_FALSE(summary.flush(4.0).has_value());        // not yet a period since "b"
  const std::optional<std::string> told = summary.flush(5.0);
  ASSERT_TRUE(told.has_value());
  EXPECT_EQ(*told, "c [the last of 1 like it in the last 2.0 s]");
  EXPECT_EQ(summary.held(), 0);
}

}  // namespace
}  // namespace reset_uio::ros_io
