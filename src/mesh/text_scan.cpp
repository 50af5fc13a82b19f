#include "text_scan.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace phong::mesh_detail {

namespace {

// The file's size, if it is a file phong may read whole.
Result<std::uint64_t> checked_size(const std::filesystem::path& path, const std::string& name,
                                   std::uint64_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Error{name + ": is a directory"};
  std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return Error{name + ": cannot open: " + ec.message()};
  if (size > max_bytes)
    return Error{name + ": " + std::to_string(size) + " bytes is over the limit of " +
                 std::to_string(max_bytes) + " (raise it with --max-file-bytes)"};
  return size;
}

Result<std::string> read_first(const std::filesystem::path& path, const std::string& name,
                               std::uint64_t count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{name + ": cannot open"};
  std::string data(count, '\0');
  in.read(data.data(), std::streamsize(count));
  if (std::uint64_t(in.gcount()) != count) return Error{name + ": cannot read the whole file"};
  return data;
}

}  // namespace

Result<std::string> read_model_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  const std::string name = printable(path.string());  // messages only
  auto size = checked_size(path, name, max_bytes);
  if (!size) return size.error();
  return read_first(path, name, size.value());
}

Result<ModelFileStart> read_model_file_start(const std::filesystem::path& path,
                                             std::uint64_t max_bytes, std::size_t count) {
  const std::string name = printable(path.string());
  auto size = checked_size(path, name, max_bytes);
  if (!size) return size.error();
  auto bytes = read_first(path, name, std::min<std::uint64_t>(count, size.value()));
  if (!bytes) return bytes.error();
  return ModelFileStart{size.value(), std::move(bytes).value()};
}

std::optional<std::string> find_text_encoding_problem(std::string_view text) {
  if (text.size() >= 2 &&
      ((text[0] == '\xff' && text[1] == '\xfe') || (text[0] == '\xfe' && text[1] == '\xff')))
    return "the file is UTF-16; save it as UTF-8 or ASCII";
  std::size_t probe = std::min<std::size_t>(text.size(), kEncodingProbeBytes);
  for (std::size_t i = 0; i < probe; ++i)
    if (text[i] == '\0') return "the file contains NUL bytes: it is binary or UTF-16, not text";
  return std::nullopt;
}

}  // namespace phong::mesh_detail
