// Line and token scanning for the text model formats, with 1-based line and column numbers
// for messages. Numbers are parsed strictly: nan, inf, trailing junk and overflow are errors.
#pragma once

#include "phong/printable.hpp"
#include "phong/result.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace phong::mesh_detail {

struct Token {
  std::string_view text;
  std::size_t column = 0;  // 1-based
  bool empty() const { return text.empty(); }
};

class LineScanner {
 public:
  explicit LineScanner(std::string_view line) : line_(line) {}

  Token next() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    std::size_t start = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_])) ++pos_;
    return {line_.substr(start, pos_ - start), start + 1};
  }
  // The rest of the line, trimmed (names with spaces: "usemtl my material").
  Token rest() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    std::size_t start = pos_, end = line_.size();
    while (end > start && is_space(line_[end - 1])) --end;
    pos_ = line_.size();
    return {line_.substr(start, end - start), start + 1};
  }
  bool at_end() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    return pos_ >= line_.size();
  }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }
  std::string_view line_;
  std::size_t pos_ = 0;
};

// Iterates over the lines of a text, tracking the line number; handles \n, \r\n and no final
// newline.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t line_number() const { return number_; }
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, number_ = 0;
};

inline std::optional<float> parse_float(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  if (!std::isfinite(value) || std::abs(value) > 3.4e38) return std::nullopt;
  return float(value);
}

inline std::optional<std::int64_t> parse_integer(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

// Thrown inside a loader only; the loader returns it as an Error.
struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Messages quote the file (statements, material names), so where a loader returns, their
// control characters are escaped (phong::printable): one line, nothing that drives a terminal.
template <class T>
Result<T> with_printable_messages(Result<T> result) {
  if (!result) return Error{printable(result.error().message)};
  for (std::string& warning : result.value().warnings) warning = printable(warning);
  return result;
}

// Reads a whole model file, refusing ones over max_bytes; the error names the path.
Result<std::string> read_model_file(const std::filesystem::path& path, std::uint64_t max_bytes);

// A model file's size and its first bytes (at most count), with read_model_file's checks: what
// a loader refuses a file from before reading it whole (an STL's declared triangle count, a
// PLY's header, a text file's encoding).
struct ModelFileStart {
  std::uint64_t size = 0;
  std::string bytes;
};
Result<ModelFileStart> read_model_file_start(const std::filesystem::path& path,
                                             std::uint64_t max_bytes, std::size_t count);

// UTF-16 or other binary text is refused up front rather than misparsed; only the first
// kEncodingProbeBytes are looked at, so a file's start is enough to decide.
constexpr std::size_t kEncodingProbeBytes = 4096;
std::optional<std::string> find_text_encoding_problem(std::string_view text);

}  // namespace phong::mesh_detail
