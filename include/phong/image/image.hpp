// Float RGB images (linear, as the renderer produced them, row 0 at the top) and their output:
// PNG (8- or 16-bit, clamped to [0,1] and rounded) and OpenEXR (32-bit float, unclamped).
// Every write is atomic: a temporary file beside the target, then a rename.
#pragma once

#include "phong/math/vec.hpp"
#include "phong/result.hpp"

#include <filesystem>
#include <vector>

namespace phong {

struct Image {
  int width = 0, height = 0;
  std::vector<Color> pixels;  // row-major, top row first

  Image() = default;
  Image(int w, int h, Color fill = {}) : width(w), height(h), pixels(std::size_t(w) * h, fill) {}
  Color& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

enum class PngDepth { eight, sixteen };

// 8-bit value of a channel: clamped, then rounded to nearest (v * 255 + 0.5), as OpenGL does.
std::uint8_t to_unorm8(float v);

Result<bool> write_png(const std::filesystem::path& path, const Image& image,
                       PngDepth depth = PngDepth::eight);
Result<bool> write_exr(const std::filesystem::path& path, const Image& image);
// PNG or EXR by the path's extension (.png, .exr; case-insensitive).
Result<bool> write_image(const std::filesystem::path& path, const Image& image,
                         PngDepth depth = PngDepth::eight);
bool is_float_format(const std::filesystem::path& path);
bool is_supported_image_path(const std::filesystem::path& path);

// Reads an 8-bit PNG (grey, RGB, with or without alpha; alpha dropped) into floats, exactly:
// value / 255. (16-bit files are read through libpng's simplified API, which converts them.)
Result<Image> read_png(const std::filesystem::path& path);

}  // namespace phong
