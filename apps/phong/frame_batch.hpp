// Many frames from one command (sweep, turntable): numbered file names, and shards, so that N
// processes with --shard 0/N ... N-1/N render every frame exactly once between them.
#pragma once

#include "phong/result.hpp"

#include <filesystem>
#include <string>

namespace phong::cli {

// Above this, a sweep or turntable is refused unless --max-frames raises it.
inline constexpr int kDefaultMaxFrames = 1000;

struct Shard {
  int index = 0, count = 1;  // 0 <= index < count
  // Round robin, so that expensive neighbouring frames (high sample counts, say) spread out.
  bool owns(int frame) const { return frame % count == index; }
  int frames_of(int total) const { return total / count + (index < total % count ? 1 : 0); }
};

// "I/N" as a Shard; the message names the argument.
Result<Shard> parse_shard(const std::string& text);

// frame_0007.png: zero-padded to at least four digits, so files sort in frame order.
std::string frame_file_name(int index, int total);

// Creates the folder (and its parents) for --frames.
Result<bool> make_frames_dir(const std::filesystem::path& dir);

}  // namespace phong::cli
