#include "atomic_file.hpp"
#include "phong/image/image.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cctype>

namespace phong {

namespace {

Result<bool> write_exr_now(const std::filesystem::path& path, const Image& image) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(path.c_str(), header);
    Imf::FrameBuffer frame;
    char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data()));
    std::size_t x_stride = sizeof(Color), y_stride = sizeof(Color) * std::size_t(image.width);
    frame.insert("R", Imf::Slice(Imf::FLOAT, base + offsetof(Color, r), x_stride, y_stride));
    frame.insert("G", Imf::Slice(Imf::FLOAT, base + offsetof(Color, g), x_stride, y_stride));
    frame.insert("B", Imf::Slice(Imf::FLOAT, base + offsetof(Color, b), x_stride, y_stride));
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    return Error{std::string("writing the EXR failed: ") + e.what()};
  }
  return true;
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

Result<bool> write_exr(const std::filesystem::path& path, const Image& image) {
  return write_atomically(path, [&](const std::filesystem::path& temp) {
    auto r = write_exr_now(temp, image);
    if (!r) return Result<bool>(Error{path.string() + ": " + r.error().message});
    return r;
  });
}

bool is_float_format(const std::filesystem::path& path) { return lower_extension(path) == ".exr"; }

bool is_supported_image_path(const std::filesystem::path& path) {
  std::string ext = lower_extension(path);
  return ext == ".png" || ext == ".exr";
}

Result<bool> write_image(const std::filesystem::path& path, const Image& image, PngDepth depth) {
  if (is_float_format(path)) return write_exr(path, image);
  if (lower_extension(path) == ".png") return write_png(path, image, depth);
  return Error{path.string() + ": unknown image format (use .png or .exr)"};
}

}  // namespace phong
