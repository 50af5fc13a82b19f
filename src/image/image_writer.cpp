#include "image_writer.hpp"

#include "encoders.hpp"

#include <algorithm>
#include <cctype>

namespace phong {

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

bool is_float_format(const std::filesystem::path& path) { return lower_extension(path) == ".exr"; }

bool is_jpeg_format(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".jpg" || ext == ".jpeg";
}

bool is_supported_image_path(const std::filesystem::path& path) {
  std::string ext = lower_extension(path);
  return ext == ".png" || ext == ".exr" || is_jpeg_format(path);
}

Result<std::vector<std::uint8_t>> encode_image(const std::filesystem::path& path,
                                               const Image& image, const WriteOptions& options) {
  if (!is_supported_image_path(path))
    return Error{path.string() + ": unknown image format (use .png, .exr or .jpg)"};
  if (is_jpeg_format(path)) {
    if (options.depth != PngDepth::eight)
      return Error{path.string() + ": a JPEG is 8-bit (use .png for 16 bits)"};
    if (options.alpha)
      return Error{path.string() + ": a JPEG has no alpha channel (use .png or .exr)"};
    return encode_image(path, to_unorm8(image, options.encoding), options);
  }
  auto bytes = is_float_format(path) ? encode_exr(image, options.threads, options.alpha)
                                     : encode_png(image, options.depth, options.threads,
                                                  options.encoding, options.alpha);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  return bytes;
}

Result<std::vector<std::uint8_t>> encode_image(const std::filesystem::path& path,
                                               const Image8& image, const WriteOptions& options) {
  if (!is_supported_image_path(path) || is_float_format(path))
    return Error{path.string() + ": an 8-bit image is written as PNG or JPEG (use .png or .jpg)"};
  if (is_jpeg_format(path) && options.alpha)
    return Error{path.string() + ": a JPEG has no alpha channel (use .png or .exr)"};
  auto bytes = is_jpeg_format(path)
                   ? encode_jpeg(image, options.quality)
                   : encode_png(image, options.threads, options.encoding, options.alpha);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  return bytes;
}

Result<std::vector<std::uint8_t>> encode_image(const std::filesystem::path& path,
                                               const IdImage& image, const WriteOptions& options) {
  if (!is_float_format(path))
    return Error{path.string() +
                 ": an id image is written as EXR (use .exr), the format that "
                 "keeps 32-bit whole numbers"};
  auto bytes = encode_exr(image, options.threads);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  return bytes;
}

Result<bool> write_image_with(const std::filesystem::path& path, const Image& image,
                              const WriteOptions& options, const FileCalls& calls) {
  // Encoded in memory first: the file exists only for the write, fsync and rename.
  auto bytes = encode_image(path, image, options);
  if (!bytes) return bytes.error();
  return write_atomically(path, bytes.value(), calls);
}

Result<bool> write_image(const std::filesystem::path& path, const Image& image,
                         const WriteOptions& options) {
  return write_image_with(path, image, options, posix_file_calls());
}

Result<bool> write_image(const std::filesystem::path& path, const Image8& image,
                         const WriteOptions& options) {
  auto bytes = encode_image(path, image, options);
  if (!bytes) return bytes.error();
  return write_atomically(path, bytes.value());
}

Result<bool> write_image(const std::filesystem::path& path, const Image& image, PngDepth depth) {
  return write_image(path, image, WriteOptions{.depth = depth});
}

Result<bool> write_png(const std::filesystem::path& path, const Image& image, PngDepth depth) {
  auto bytes = encode_png(image, depth, 0);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  return write_atomically(path, bytes.value());
}

Result<bool> write_exr(const std::filesystem::path& path, const Image& image) {
  auto bytes = encode_exr(image, 0);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  return write_atomically(path, bytes.value());
}

}  // namespace phong
