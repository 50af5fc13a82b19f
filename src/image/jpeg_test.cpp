// The JPEG writer, its files decoded by libjpeg-turbo directly (not through phong's texture
// reader).
#include "encoders.hpp"
#include "phong/image/image.hpp"

#include <gtest/gtest.h>

#include <cstdio>  // jpeglib.h needs FILE

#include <jpeglib.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace phong {
namespace {

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

// The fixtures are phong's own files: libjpeg's default error handler (exit) is enough here.
Decoded decode(const std::vector<std::uint8_t>& bytes) {
  jpeg_decompress_struct info;
  jpeg_error_mgr errors;
  info.err = jpeg_std_error(&errors);
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_RGB;
  jpeg_start_decompress(&info);
  Decoded d{int(info.output_width), int(info.output_height), {}};
  d.rgb.resize(std::size_t(d.width) * d.height * 3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = d.rgb.data() + std::size_t(info.output_scanline) * d.width * 3;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return d;
}

// Smooth colour ramps, which JPEG keeps well: odd sizes, not whole 8x8 or 16x16 blocks.
Image ramps(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.at(x, y) = {float(x) / float(w - 1), float(y) / float(h - 1),
                        0.5f + 0.4f * std::sin(float(x + y) / 9)};
  return image;
}

TEST(JpegEncoder, DecodesCloseToTheImage) {
  const Image image = ramps(67, 45);
  const Image8 expected = to_unorm8(image);
  auto bytes = encode_jpeg(expected, 95);
  ASSERT_TRUE(bytes) << bytes.error().message;
  const Decoded d = decode(bytes.value());
  ASSERT_EQ(d.width, 67);
  ASSERT_EQ(d.height, 45);
  double total = 0;
  int largest = 0;
  for (std::size_t i = 0; i < d.rgb.size(); ++i) {
    const int difference = std::abs(int(d.rgb[i]) - int(expected.bytes[i]));
    total += difference;
    largest = std::max(largest, difference);
  }
  // Quality 95 on smooth ramps: about 1 step in 255 on average (measured 0.6 on this image).
  EXPECT_LT(total / double(d.rgb.size()), 1.5);
  EXPECT_LT(largest, 16);
}

TEST(JpegEncoder, ALowerQualityWritesASmallerFile) {
  std::mt19937 rng(3);
  Image image = ramps(128, 96);
  for (Color& c : image.pixels) c = c + splat<Color>(float(rng() % 32) / 255);
  const Image8 eight = to_unorm8(image);
  auto fine = encode_jpeg(eight, 95), coarse = encode_jpeg(eight, 30);
  ASSERT_TRUE(fine && coarse);
  EXPECT_LT(coarse.value().size() * 2, fine.value().size());
}

TEST(JpegEncoder, WritesByExtensionTheSameFileFromTheFloatImageAndItsEightBits) {
  const Image image = ramps(40, 30);
  for (const char* name : {"out.jpg", "out.JPEG"}) {
    auto from_float = encode_image(name, image, {.quality = 80});
    auto from_eight = encode_image(name, to_unorm8(image), {.quality = 80});
    ASSERT_TRUE(from_float && from_eight) << name;
    EXPECT_EQ(from_float.value(), from_eight.value()) << name;
    EXPECT_EQ(from_float.value(), encode_jpeg(to_unorm8(image), 80).value()) << name;
  }
  auto sixteen = encode_image("out.jpg", image, {.depth = PngDepth::sixteen});
  ASSERT_FALSE(sixteen);
  EXPECT_EQ(sixteen.error().message, "out.jpg: a JPEG is 8-bit (use .png for 16 bits)");
}

TEST(JpegEncoder, RefusesAnEmptyImageWithTheLibrarysReason) {
  auto r = encode_jpeg(Image8{}, 90);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("cannot encode as JPEG: ", 0), 0u) << r.error().message;
}

}  // namespace
}  // namespace phong
