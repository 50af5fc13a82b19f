// A progress bar on stderr, only when stderr is a terminal and the work has run a while.
#pragma once

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace phong::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
  ~ProgressBar() { finish(); }

  void update(int done, int total) {
    if (!enabled_ || total <= 0) return;
    auto elapsed = std::chrono::steady_clock::now() - start_;
    if (!shown_ && elapsed < std::chrono::milliseconds(500)) return;  // quick work: no bar
    shown_ = true;
    constexpr int kWidth = 40;
    int filled = int(double(done) / total * kWidth);
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%", filled, "########################################",
                 kWidth - filled, "", int(100.0 * done / total));
    std::fflush(stderr);
  }

  void finish() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", 60, "");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace phong::cli
