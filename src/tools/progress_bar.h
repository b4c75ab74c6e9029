#pragma once
// Progress on stderr for the long steps of ruio_design (grid, Monte Carlo): a redrawn bar
// when stderr is a terminal, otherwise one line per step when it finishes; nothing when
// quiet. Stdout is never touched (it carries the tables and the JSON).
#include <chrono>
#include <string>

namespace reset_uio::tools {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool quiet);
  void update(size_t done, size_t total);  // cheap: redraws at most every 50 ms
  void finish(const std::string& summary = "");  // final line: label, count, seconds

 private:
  std::string label_;
  bool quiet_, tty_, finished_ = false;
  size_t total_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace reset_uio::tools
