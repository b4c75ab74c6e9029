#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace reset_uio::tools {

ProgressBar::ProgressBar(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::update(size_t done, size_t total) {
  total_ = total;
  if (quiet_ || !tty_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_draw_ < std::chrono::milliseconds(50)) return;
  last_draw_ = now;
  const int width = 30, filled = static_cast<int>(width * done / total);
  std::fprintf(stderr, "\r%s [%s%s] %zu/%zu", label_.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), done, total);
  std::fflush(stderr);
}

void ProgressBar::finish(const std::string& summary) {
  if (quiet_ || finished_) return;
  finished_ = true;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s: %zu done in %.2f s%s%s\n", tty_ ? "\r\033[K" : "", label_.c_str(),
               total_, seconds, summary.empty() ? "" : ", ", summary.c_str());
}

}  // namespace reset_uio::tools
