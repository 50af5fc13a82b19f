// Reading PNGs handed to `phong compare`: untrusted input. libpng's simplified API keeps its
// setjmp inside libpng and puts errors and warnings in png_image::message, never on stderr; the
// size is checked against the limits before anything is allocated, and every chunk against the
// bytes the file has.
#include "phong/image/image.hpp"
#include "phong/image/png_chunks.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <string>

namespace phong {

namespace {

struct PngImage {
  png_image image{};
  PngImage() { image.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

}  // namespace

Result<Image> read_png_bytes(std::span<const std::uint8_t> bytes, const std::string& name,
                             const PngReadLimits& limits) {
  if (auto problem = find_png_chunk_past_the_end(bytes))
    return Error{name + ": cannot read as PNG: " + *problem};
  const std::optional<std::vector<std::uint8_t>> stored_values = without_color_chunks(bytes);
  if (stored_values) bytes = *stored_values;
  PngImage png;
  if (!png_image_begin_read_from_memory(&png.image, bytes.data(), bytes.size()))
    return Error{name + ": cannot read as PNG: " + png.image.message};
  std::uint64_t pixels = std::uint64_t(png.image.width) * png.image.height;
  if (pixels > limits.max_pixels)
    return Error{name + ": " + std::to_string(png.image.width) + "x" +
                 std::to_string(png.image.height) + " is more than the " +
                 std::to_string(limits.max_pixels) + " pixels phong reads"};
  // 16-bit files are read as 16-bit: libpng's 8-bit conversion of them is not a plain rescale
  // (it treats 16-bit data as linear and encodes it as sRGB).
  bool sixteen = (png.image.format & PNG_FORMAT_FLAG_LINEAR) != 0;
  png.image.format = sixteen ? PNG_FORMAT_LINEAR_RGB : PNG_FORMAT_RGB;
  std::size_t samples = std::size_t(pixels) * 3;
  Image image;
  if (sixteen) {
    std::vector<std::uint16_t> buffer(samples);
    if (!png_image_finish_read(&png.image, nullptr, buffer.data(), 0, nullptr))
      return Error{name + ": cannot read as PNG: " + png.image.message};
    image = Image(int(png.image.width), int(png.image.height));
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = {buffer[3 * i] / 65535.0f, buffer[3 * i + 1] / 65535.0f,
                         buffer[3 * i + 2] / 65535.0f};
  } else {
    std::vector<std::uint8_t> buffer(samples);
    if (!png_image_finish_read(&png.image, nullptr, buffer.data(), 0, nullptr))
      return Error{name + ": cannot read as PNG: " + png.image.message};
    image = Image(int(png.image.width), int(png.image.height));
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = {buffer[3 * i] / 255.0f, buffer[3 * i + 1] / 255.0f,
                         buffer[3 * i + 2] / 255.0f};
  }
  return image;
}

Result<Image> read_png(const std::filesystem::path& path, const PngReadLimits& limits) {
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file)
    return Error{path.string() + ": cannot open: " + std::generic_category().message(errno)};
  // Read up to one byte past the limit, so a pipe or device of unknown size is bounded too.
  std::vector<std::uint8_t> bytes;
  std::size_t chunk = 1 << 20;
  while (bytes.size() <= limits.max_file_bytes) {
    std::size_t at = bytes.size();
    bytes.resize(at + chunk);
    std::size_t n = std::fread(bytes.data() + at, 1, chunk, file.get());
    bytes.resize(at + n);
    if (n < chunk) break;
  }
  if (std::ferror(file.get()))
    return Error{path.string() + ": cannot read: " + std::generic_category().message(errno)};
  if (bytes.size() > limits.max_file_bytes)
    return Error{path.string() + ": larger than the " + std::to_string(limits.max_file_bytes) +
                 " bytes phong reads as a PNG"};
  return read_png_bytes(bytes, path.string(), limits);
}

}  // namespace phong
