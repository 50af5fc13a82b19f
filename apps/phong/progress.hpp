// A progress bar on stderr, only when stderr is a terminal and the work has run a while.
#pragma once

#include <unistd.h>
#include <chrono>
#include <cstdio>

namespace phong::cli {

class ProgressBar {
 public:
  // unit: null shows a percentage; "frames" shows "3/24 frames".
  explicit ProgressBar(bool enabled, const char* unit = nullptr)
      : enabled_(enabled && isatty(STDERR_FILENO)), unit_(unit) {}
  ~ProgressBar() { finish(); }

  void update(int done, int total) {
    if (!enabled_ || total <= 0) return;
    auto elapsed = std::chrono::steady_clock::now() - start_;
    if (!shown_ && elapsed < std::chrono::milliseconds(500)) return;  // quick work: no bar
    shown_ = true;
    constexpr int kWidth = 40;
    int filled = int(double(done) / total * kWidth);
    std::fprintf(stderr, "\r[%.*s%*s] ", filled, "########################################",
                 kWidth - filled, "");
    if (unit_)
      std::fprintf(stderr, "%d/%d %s", done, total, unit_);
    else
      std::fprintf(stderr, "%3d%%", int(100.0 * done / total));
    std::fflush(stderr);
  }

  void finish() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", 72, "");
    shown_ = false;
  }

 private:
  bool enabled_;
  const char* unit_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace phong::cli
