// Progress on stderr: a bar for a person at a terminal, or one JSON object a line for a program
// that runs phong (--progress json; docs/cli.md fixes the line's keys).
#pragma once

#include <CLI/CLI.hpp>

#include <chrono>
#include <optional>
#include <string>

namespace phong::cli {

enum class ProgressMode { bar, json, none };

// --progress bar|json|none into mode (default bar: drawn only on a terminal, silenced by -q).
void add_progress_option(CLI::App& sub, ProgressMode& mode);

class Progress {
 public:
  // unit: what done and total count, "tiles" of one image or "frames" of a sweep or turntable.
  // quiet (-q) silences the bar; json lines are asked for by name and are written regardless.
  Progress(ProgressMode mode, bool quiet, const char* unit);
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // The work of total has started: a json line with done 0.
  void start(int total);
  // done of total finished; frame: the index of the frame just finished, for frames.
  void update(int done, int total, std::optional<int> frame = std::nullopt);
  // Clears the bar (json needs no end: its last line has done == total).
  void finish();

 private:
  void json_line(int done, int total, std::optional<int> frame) const;
  void draw_bar(int done, int total);

  ProgressMode mode_;
  const char* unit_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace phong::cli
