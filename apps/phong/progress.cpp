#include "progress.hpp"

#include <unistd.h>
#include <cstdio>
#include <cstring>

namespace phong::cli {

void add_progress_option(CLI::App& sub, ProgressMode& mode) {
  sub.add_option_function<std::string>(
         "--progress",
         [&mode](const std::string& name) {
           mode = name == "json"   ? ProgressMode::json
                  : name == "none" ? ProgressMode::none
                                   : ProgressMode::bar;
         },
         "bar (on a terminal, after half a second; the default), json (one JSON object a line "
         "on stderr: progress, done, total, seconds, frame) or none")
      ->check(CLI::IsMember({"bar", "json", "none"}));
}

Progress::Progress(ProgressMode mode, bool quiet, const char* unit) : mode_(mode), unit_(unit) {
  if (mode_ == ProgressMode::bar && (quiet || !isatty(STDERR_FILENO))) mode_ = ProgressMode::none;
}

void Progress::start(int total) {
  if (mode_ == ProgressMode::json) json_line(0, total, std::nullopt);
}

void Progress::update(int done, int total, std::optional<int> frame) {
  if (mode_ == ProgressMode::json) json_line(done, total, frame);
  if (mode_ == ProgressMode::bar) draw_bar(done, total);
}

void Progress::finish() {
  if (shown_) std::fprintf(stderr, "\r%*s\r", 72, "");
  shown_ = false;
}

void Progress::json_line(int done, int total, std::optional<int> frame) const {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // One write per line, so lines from shards sharing a stderr do not interleave mid-line.
  char line[200];
  int n = std::snprintf(line, sizeof line,
                        "{\"progress\":\"%s\",\"done\":%d,\"total\":%d,\"seconds\":%.3f", unit_,
                        done, total, seconds);
  if (frame) n += std::snprintf(line + n, sizeof line - std::size_t(n), ",\"frame\":%d", *frame);
  n += std::snprintf(line + n, sizeof line - std::size_t(n), "}\n");
  std::fwrite(line, 1, std::size_t(n), stderr);
  std::fflush(stderr);
}

void Progress::draw_bar(int done, int total) {
  if (total <= 0) return;
  auto elapsed = std::chrono::steady_clock::now() - start_;
  if (!shown_ && elapsed < std::chrono::milliseconds(500)) return;  // quick work: no bar
  shown_ = true;
  constexpr int kWidth = 40;
  int filled = int(double(done) / total * kWidth);
  std::fprintf(stderr, "\r[%.*s%*s] ", filled, "########################################",
               kWidth - filled, "");
  // An image's tiles as a percentage; frames counted, "3/24 frames".
  if (std::strcmp(unit_, "tiles") == 0)
    std::fprintf(stderr, "%3d%%", int(100.0 * done / total));
  else
    std::fprintf(stderr, "%d/%d %s", done, total, unit_);
  std::fflush(stderr);
}

}  // namespace phong::cli
