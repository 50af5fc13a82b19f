// Float RGB images (linear, as the renderer produced them, row 0 at the top) and their output:
// PNG (8- or 16-bit, clamped to [0,1] and rounded) and OpenEXR (32-bit float, unclamped; id
// images as 32-bit unsigned whole numbers).
// Every write is atomic (docs/reliability.md): the old file or the complete new one, never part.
#pragma once

#include "phong/math/srgb.hpp"
#include "phong/math/vec.hpp"
#include "phong/result.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace phong {

// Large buffers (1 MiB and more) in transparent huge pages where the system offers them: first
// touches of small pages are what a one-frame render spent most of its time on (pixel_memory.cpp).
bool is_large_pixel_buffer(std::size_t bytes);
void* allocate_large_pixel_buffer(std::size_t bytes);
void free_large_pixel_buffer(void* p) noexcept;
// Asks for huge pages on the whole 2 MiB pages inside [p, p + bytes), before they are first
// touched (a buffer not made by allocate_large_pixel_buffer: the EXR file, the command line's
// heap). Only advice: where the system has none to give (or is not Linux), nothing changes.
void advise_huge_pages(void* p, std::size_t bytes) noexcept;

// An allocator whose resize() leaves new elements unwritten, for pixels that are about to be
// overwritten: the renderer's tiles write every pixel, on the worker threads, so the memory is
// neither zeroed first nor first touched by the calling thread alone. Large buffers as above.
template <class T>
struct UnfilledAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UnfilledAllocator<U>;
  };
  UnfilledAllocator() = default;
  template <class U>
  UnfilledAllocator(const UnfilledAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (is_large_pixel_buffer(n * sizeof(T)))
      return static_cast<T*>(allocate_large_pixel_buffer(n * sizeof(T)));
    return std::allocator<T>::allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (is_large_pixel_buffer(n * sizeof(T))) return free_large_pixel_buffer(p);
    std::allocator<T>::deallocate(p, n);
  }
  template <class U>
  void construct(U*) noexcept {}  // default construction: leave the bytes as they are
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

struct Image {
  int width = 0, height = 0;
  std::vector<Color, UnfilledAllocator<Color>> pixels;  // row-major, top row first

  Image() = default;
  Image(int w, int h, Color fill = {}) : width(w), height(h), pixels(std::size_t(w) * h, fill) {}
  // An image whose pixels are not written yet: every one must be set before it is read.
  static Image unfilled(int w, int h) {
    Image image;
    image.width = w, image.height = h;
    image.pixels.resize(std::size_t(w) * h);
    return image;
  }
  Color& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

// Whole numbers a pixel (the renderer's object, instance and material ids), kept as uint32 so
// that every id is exact (a float holds whole numbers exactly only up to 2^24).
struct IdImage {
  int width = 0, height = 0;
  std::vector<std::uint32_t, UnfilledAllocator<std::uint32_t>> ids;  // row-major, top row first

  static IdImage unfilled(int w, int h) {
    IdImage image;
    image.width = w, image.height = h;
    image.ids.resize(std::size_t(w) * std::size_t(h));
    return image;
  }
  std::uint32_t& at(int x, int y) { return ids[std::size_t(y) * std::size_t(width) + x]; }
  std::uint32_t at(int x, int y) const { return ids[std::size_t(y) * std::size_t(width) + x]; }
};

enum class PngDepth { eight, sixteen };

// 8-bit value of a channel: clamped, then rounded to nearest (v * 255 + 0.5), as OpenGL does.
std::uint8_t to_unorm8(float v);
// The same for n values (SSE2 where the build has it, the same results).
void to_unorm8(const float* in, std::uint8_t* out, std::size_t n);

// An image of 8-bit RGB values, each to_unorm8 of a float channel, as an 8-bit PNG stores
// them: what the renderer writes when asked for ColorFormat::unorm8 (a quarter of the float
// image's memory traffic).
struct Image8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t, UnfilledAllocator<std::uint8_t>>
      bytes;  // 3 per pixel, row-major, top row first

  static Image8 unfilled(int w, int h) {
    Image8 image;
    image.width = w, image.height = h;
    image.bytes.resize(std::size_t(w) * std::size_t(h) * 3);
    return image;
  }
  std::uint8_t* row(int y) { return bytes.data() + std::size_t(y) * std::size_t(width) * 3; }
  const std::uint8_t* row(int y) const {
    return bytes.data() + std::size_t(y) * std::size_t(width) * 3;
  }
};
// encoding srgb: each byte srgb8_of_linear of its channel (phong/math/srgb.hpp) instead.
Image8 to_unorm8(const Image& image, ColorEncoding encoding = ColorEncoding::linear);

inline constexpr int kMinJpegQuality = 1, kMaxJpegQuality = 100;
struct WriteOptions {
  PngDepth depth = PngDepth::eight;
  int threads = 0;   // encoding workers, 0 for one per core; the bytes written do not depend on it
  int quality = 90;  // JPEG's, kMinJpegQuality to kMaxJpegQuality (libjpeg's scale)
  // How a PNG's or JPEG's colour values are encoded: a float Image (linear light) is encoded so
  // as it is written; an Image8 already holds values so encoded (ColorFormat::srgb8). An sRGB
  // PNG carries the sRGB chunk; a linear one no colour chunk (docs/cli.md says why). EXR files
  // are linear whatever this says.
  ColorEncoding encoding = ColorEncoding::linear;
  // Not null: the colour is straight (not multiplied by alpha) and this image (its red channel,
  // the colour's size) is its alpha: an RGBA PNG, an EXR with an A channel. JPEG has no alpha.
  const Image* alpha = nullptr;
};

// Errors are one line naming the path and the reason, e.g. "out.png: cannot write: No space
// left on device"; then the path is as it was before and no temporary file is left.
Result<bool> write_png(const std::filesystem::path& path, const Image& image,
                       PngDepth depth = PngDepth::eight);
Result<bool> write_exr(const std::filesystem::path& path, const Image& image);
// PNG, EXR or JPEG by the path's extension (.png, .exr, .jpg or .jpeg; case-insensitive). JPEG
// is 8-bit (options.depth must be eight) and lossy: a preview, not a frame to measure.
Result<bool> write_image(const std::filesystem::path& path, const Image& image,
                         PngDepth depth = PngDepth::eight);
Result<bool> write_image(const std::filesystem::path& path, const Image& image,
                         const WriteOptions& options);
// An 8-bit image: PNG (8-bit; options.depth is ignored) or JPEG, the same file as its float
// source's.
Result<bool> write_image(const std::filesystem::path& path, const Image8& image,
                         const WriteOptions& options);
// The bytes write_image puts at path, for files written together (AtomicFileSet,
// phong/image/atomic_file.hpp): an image and its AOVs appear all at once or not at all.
Result<std::vector<std::uint8_t>> encode_image(const std::filesystem::path& path,
                                               const Image& image, const WriteOptions& options);
Result<std::vector<std::uint8_t>> encode_image(const std::filesystem::path& path,
                                               const Image8& image, const WriteOptions& options);
// An id image as an OpenEXR file of one UINT channel, "id" (the only format that keeps
// uint32 whole); the path must name an .exr.
Result<std::vector<std::uint8_t>> encode_image(const std::filesystem::path& path,
                                               const IdImage& image, const WriteOptions& options);
bool is_float_format(const std::filesystem::path& path);
bool is_jpeg_format(const std::filesystem::path& path);
bool is_supported_image_path(const std::filesystem::path& path);

// What the PNG reader accepts from untrusted input; larger files fail before allocating.
struct PngReadLimits {
  std::uint64_t max_pixels = 8192ull * 8192;  // the renderer's own largest image
  std::uint64_t max_file_bytes = 1ull << 30;
};

// Reads a PNG (grey, RGB, with or without alpha; alpha dropped) into floats, exactly: value / 255
// for 8-bit files, value / 65535 for 16-bit ones, whatever colour space its chunks name (an
// sRGB file gives its encoded values). Errors are values naming the file.
Result<Image> read_png(const std::filesystem::path& path, const PngReadLimits& limits = {});
// The same from bytes in memory (a fuzz target's entry point); name is what messages call it.
Result<Image> read_png_bytes(std::span<const std::uint8_t> bytes, const std::string& name,
                             const PngReadLimits& limits = {});

}  // namespace phong
