#include "text_scan.hpp"

#include <filesystem>
#include <fstream>

namespace phong::mesh_detail {

std::optional<std::string> read_file(const std::string& path, std::uint64_t max_bytes,
                                     std::string& error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error = "is a directory";
    return std::nullopt;
  }
  std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    error = "cannot open: " + ec.message();
    return std::nullopt;
  }
  if (size > max_bytes) {
    error = std::to_string(size) + " bytes is over the limit of " + std::to_string(max_bytes) +
            " (raise it with --max-file-bytes)";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open";
    return std::nullopt;
  }
  std::string data(size, '\0');
  in.read(data.data(), std::streamsize(size));
  if (std::uint64_t(in.gcount()) != size) {
    error = "cannot read the whole file";
    return std::nullopt;
  }
  return data;
}

std::optional<std::string> find_text_encoding_problem(std::string_view text) {
  if (text.size() >= 2 && ((text[0] == '\xff' && text[1] == '\xfe') ||
                           (text[0] == '\xfe' && text[1] == '\xff')))
    return "the file is UTF-16; save it as UTF-8 or ASCII";
  std::size_t probe = std::min<std::size_t>(text.size(), 4096);
  for (std::size_t i = 0; i < probe; ++i)
    if (text[i] == '\0') return "the file contains NUL bytes: it is binary or UTF-16, not text";
  return std::nullopt;
}

}  // namespace phong::mesh_detail
