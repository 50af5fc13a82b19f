#include "phong/image/png_chunks.hpp"
#include "phong/printable.hpp"

#include <png.h>

#include <string_view>

namespace phong {

std::optional<std::string> find_png_chunk_past_the_end(std::span<const std::uint8_t> bytes) {
  constexpr std::size_t kSignatureBytes = 8, kLengthAndType = 8, kCrc = 4;
  if (bytes.size() < kSignatureBytes || png_sig_cmp(bytes.data(), 0, kSignatureBytes) != 0)
    return std::nullopt;
  std::size_t at = kSignatureBytes;
  while (bytes.size() - at >= kLengthAndType) {
    const std::uint8_t* chunk = bytes.data() + at;
    const std::uint64_t length = png_get_uint_32(chunk);
    // A damaged file's type can be any four bytes: escaped, so the message stays one line.
    const std::string type =
        printable(std::string_view(reinterpret_cast<const char*>(chunk + 4), 4));
    const std::size_t after = bytes.size() - at - kLengthAndType;
    if (length + kCrc > after)
      return "chunk " + type + " at byte " + std::to_string(at) +
             " runs past the end of the file: it claims " + std::to_string(length) +
             " bytes of data and 4 of CRC, and " + std::to_string(after) +
             " bytes follow its header";
    if (type == "IEND") return std::nullopt;
    at += kLengthAndType + std::size_t(length) + kCrc;
  }
  return std::nullopt;
}

std::optional<std::vector<std::uint8_t>> without_color_chunks(std::span<const std::uint8_t> bytes) {
  constexpr std::size_t kSignatureBytes = 8, kLengthAndType = 8, kCrc = 4;
  if (bytes.size() < kSignatureBytes || png_sig_cmp(bytes.data(), 0, kSignatureBytes) != 0)
    return std::nullopt;
  auto is_color = [](std::string_view type) {
    return type == "gAMA" || type == "cHRM" || type == "sRGB" || type == "iCCP";
  };
  std::optional<std::vector<std::uint8_t>> out;
  std::size_t at = kSignatureBytes, kept_to = 0;
  while (bytes.size() - at >= kLengthAndType) {
    const std::uint8_t* chunk = bytes.data() + at;
    const std::size_t size = kLengthAndType + std::size_t(png_get_uint_32(chunk)) + kCrc;
    if (size > bytes.size() - at) break;  // left to libpng, as find_png_chunk_past_the_end does
    const std::string_view type(reinterpret_cast<const char*>(chunk + 4), 4);
    if (is_color(type)) {
      if (!out) out.emplace();
      out->insert(out->end(), bytes.begin() + std::ptrdiff_t(kept_to),
                  bytes.begin() + std::ptrdiff_t(at));
      kept_to = at + size;
    }
    if (type == "IEND") break;
    at += size;
  }
  if (out) out->insert(out->end(), bytes.begin() + std::ptrdiff_t(kept_to), bytes.end());
  return out;
}

}  // namespace phong
