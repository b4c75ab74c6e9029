#include "reset_uio/ros/log_summary.h"

#include <cstdio>

namespace reset_uio::ros_io {

std::optional<std::string> LogSummary::add(double now, const std::string& text) {
  last_text_ = text;
  if (logged_ && now - last_line_ < period_) {
    ++held_;
    return std::nullopt;
  }
  std::string line = held_ > 0 ? summary(now, held_ + 1) : text;  // the held ones and this one
  logged_ = true;
  last_line_ = now;
  held_ = 0;
  return line;
}

std::optional<std::string> LogSummary::flush(double now) {
  if (held_ == 0 || now - last_line_ < period_) return std::nullopt;
  std::string line = summary(now, held_);
  last_line_ = now;
  held_ = 0;
  return line;
}

std::string LogSummary::summary(double now, long count) const {
  char tail[96];
  std::snprintf(tail, sizeof tail, " [the last of %ld like it in the last %.1f s]", count,
                now - last_line_);
  return last_text_ + tail;
}

}  // namespace reset_uio::ros_io
