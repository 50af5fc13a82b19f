#include "frame_batch.hpp"

#include <charconv>
#include <cstdio>
#include <optional>

namespace phong::cli {

Result<Shard> parse_shard(const std::string& text) {
  auto slash = text.find('/');
  auto number = [](std::string_view digits) -> std::optional<int> {
    int v = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
      return std::nullopt;
    return v;
  };
  std::optional<int> i, n;
  if (slash != std::string::npos) {
    i = number(std::string_view(text).substr(0, slash));
    n = number(std::string_view(text).substr(slash + 1));
  }
  if (!i || !n || *n < 1 || *i < 0)
    return Error{"--shard: \"" + text + "\" is not I/N with N >= 1 (shards are numbered 0 to N-1)"};
  if (*i >= *n)
    return Error{"--shard " + text + ": I must be less than N (shards are numbered 0 to " +
                 std::to_string(*n - 1) + ")"};
  return Shard{*i, *n};
}

std::string frame_file_name(int index, int total) {
  int digits = 4;
  for (int t = total - 1; t >= 10000; t /= 10) ++digits;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%0*d.png", digits, index);
  return name;
}

Result<bool> make_frames_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    return Error{"--frames " + dir.string() + ": cannot create the folder" +
                 (ec ? " (" + ec.message() + ")" : "")};
  return true;
}

}  // namespace phong::cli
