// EXR files read with OpenEXR's own reader, independently of phong's writer (which does not use
// OpenEXR): for the codec tests and the command-line tests.
#pragma once

#include "phong/image/image.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <optional>

namespace phong::test {

// An Image's pixels as OpenEXR's R, G and B float slices, for reading into or writing from.
inline Imf::FrameBuffer rgb_slices(Image& image) {
  char* base = reinterpret_cast<char*>(image.pixels.data());
  const std::size_t xs = sizeof(Color), ys = sizeof(Color) * std::size_t(image.width);
  Imf::FrameBuffer frame;
  frame.insert("R", Imf::Slice(Imf::FLOAT, base + offsetof(Color, r), xs, ys));
  frame.insert("G", Imf::Slice(Imf::FLOAT, base + offsetof(Color, g), xs, ys));
  frame.insert("B", Imf::Slice(Imf::FLOAT, base + offsetof(Color, b), xs, ys));
  return frame;
}

// The file as OpenEXR sees it: the header it parsed and every float (a value it did not write
// stays -7); its A channel in each pixel's r of `alpha`, when it has one.
struct ExrReadBack {
  Imf::Header header;
  Image image;
  std::optional<Image> alpha;
};
inline ExrReadBack read_back_with_openexr(const std::filesystem::path& path) {
  Imf::InputFile in(path.c_str());
  const Imath::Box2i window = in.header().dataWindow();
  const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
  ExrReadBack back{in.header(), Image(width, height, {-7, -7, -7}), std::nullopt};
  Imf::FrameBuffer frame = rgb_slices(back.image);
  if (in.header().channels().findChannel("A")) {
    back.alpha.emplace(width, height, Color{-7, -7, -7});
    frame.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.alpha->pixels.data()),
                                 sizeof(Color), sizeof(Color) * std::size_t(width)));
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  return back;
}

// An id image's file (one channel "id", OpenEXR's UINT) as OpenEXR reads it: the header and the
// channel's values as 32-bit unsigned (a value it did not write stays 0xdeadbeef).
struct ExrIdReadBack {
  Imf::Header header;
  IdImage image;
};
inline ExrIdReadBack read_ids_with_openexr(const std::filesystem::path& path) {
  Imf::InputFile in(path.c_str());
  const Imath::Box2i window = in.header().dataWindow();
  ExrIdReadBack back{in.header(), IdImage::unfilled(window.max.x - window.min.x + 1,
                                                    window.max.y - window.min.y + 1)};
  std::fill(back.image.ids.begin(), back.image.ids.end(), 0xdeadbeefu);
  Imf::FrameBuffer frame;
  frame.insert("id", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(back.image.ids.data()),
                                sizeof(std::uint32_t),
                                sizeof(std::uint32_t) * std::size_t(back.image.width)));
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  return back;
}

}  // namespace phong::test
