#include "atomic_file.hpp"
#include "phong/image/image.hpp"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>

namespace phong {

std::uint8_t to_unorm8(float v) {
  float c = v < 0 ? 0 : v > 1 ? 1 : v;
  if (!(c == c)) c = 0;  // NaN is a bug upstream; never UB in the cast
  return std::uint8_t(c * 255 + 0.5f);
}

namespace {

std::uint16_t to_unorm16(float v) {
  float c = v < 0 ? 0 : v > 1 ? 1 : v;
  if (!(c == c)) c = 0;
  return std::uint16_t(c * 65535 + 0.5f);
}

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

// libpng reports errors by longjmp: the function that calls setjmp keeps no locals that change
// after it, and the row loop lives here.
void write_rows(png_structp png, const Image& image, PngDepth depth) {
  int bytes_per_channel = depth == PngDepth::eight ? 1 : 2;
  std::vector<std::uint8_t> row(std::size_t(image.width) * 3 * bytes_per_channel);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Color& c = image.at(x, y);
      for (int k = 0; k < 3; ++k) {
        std::size_t i = (std::size_t(x) * 3 + k) * bytes_per_channel;
        if (depth == PngDepth::eight) {
          row[i] = to_unorm8(c[k]);
        } else {
          std::uint16_t v = to_unorm16(c[k]);
          row[i] = std::uint8_t(v >> 8);  // PNG stores 16-bit samples big-endian
          row[i + 1] = std::uint8_t(v & 0xff);
        }
      }
    }
    png_write_row(png, row.data());
  }
}

bool encode_png(FILE* file, const Image& image, PngDepth depth) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height),
               depth == PngDepth::eight ? 8 : 16, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  write_rows(png, image, depth);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

Result<bool> write_png_now(const std::filesystem::path& path, const Image& image, PngDepth depth) {
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) return Error{"cannot open for writing"};
  if (!encode_png(file.get(), image, depth) || std::fflush(file.get()) != 0 ||
      std::ferror(file.get()))
    return Error{"writing the PNG failed (disk full?)"};
  return true;
}

}  // namespace

Result<bool> write_png(const std::filesystem::path& path, const Image& image, PngDepth depth) {
  return write_atomically(path, [&](const std::filesystem::path& temp) {
    auto r = write_png_now(temp, image, depth);
    if (!r) return Result<bool>(Error{path.string() + ": " + r.error().message});
    return r;
  });
}

Result<Image> read_png(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    return Error{path.string() + ": cannot read as PNG: " + png.message};
  // Refuse absurd sizes before allocating: a header can claim 2^31 x 2^31.
  if (std::uint64_t(png.width) * png.height > (1ull << 28)) {
    png_image_free(&png);
    return Error{path.string() + ": " + std::to_string(png.width) + "x" +
                 std::to_string(png.height) + " is too large to compare"};
  }
  png.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, buffer.data(), 0, nullptr)) {
    std::string message = png.message;
    png_image_free(&png);
    return Error{path.string() + ": cannot read as PNG: " + message};
  }
  Image image(int(png.width), int(png.height));
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = {buffer[3 * i] / 255.0f, buffer[3 * i + 1] / 255.0f,
                       buffer[3 * i + 2] / 255.0f};
  return image;
}

}  // namespace phong
