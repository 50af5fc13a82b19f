#include "phong/texture/texture.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>
// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

namespace phong {
namespace {

const std::filesystem::path kAssimpModels = "/usr/share/assimp/models";
const std::filesystem::path kGlmark2 = "/usr/share/glmark2";

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

void write_bytes(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// A PNG written by libpng itself, of any colour type and depth: `samples` holds the file's rows
// top first, packed as libpng takes them (16-bit samples big-endian).
struct PngSpec {
  int width = 0, height = 0, color_type = PNG_COLOR_TYPE_RGB, bit_depth = 8;
  std::vector<std::uint8_t> samples = {};
  std::vector<png_color> palette = {};
  std::vector<png_byte> trns = {};  // palette alpha
  bool grey_trns = false;
  png_color_16 trns_colour{};
  bool interlaced = false;
  double gamma = 0;  // a gAMA chunk when not 0
};

void append_to(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

std::vector<std::uint8_t> write_png(const PngSpec& spec) {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng could not write the fixture";
    return {};
  }
  png_set_write_fn(png, &out, append_to, nullptr);
  png_set_IHDR(png, info, png_uint_32(spec.width), png_uint_32(spec.height), spec.bit_depth,
               spec.color_type, spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!spec.palette.empty()) png_set_PLTE(png, info, spec.palette.data(), int(spec.palette.size()));
  if (!spec.trns.empty()) png_set_tRNS(png, info, spec.trns.data(), int(spec.trns.size()), nullptr);
  if (spec.grey_trns) png_set_tRNS(png, info, nullptr, 0, &spec.trns_colour);
  if (spec.gamma != 0) png_set_gAMA(png, info, spec.gamma);
  png_write_info(png, info);
  const std::size_t row = spec.samples.size() / std::size_t(spec.height);
  std::vector<png_bytep> rows;
  for (int j = 0; j < spec.height; ++j)
    rows.push_back(const_cast<png_bytep>(spec.samples.data()) + std::size_t(j) * row);
  png_write_image(png, rows.data());  // all seven passes when interlaced
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

// Texel (i, j) of level 0, j counted from the TOP row, as the file holds it.
std::array<int, 4> file_texel(const Texture& texture, int i, int j) {
  const TextureLevel& level = texture.levels[0];
  const std::uint8_t* p = texture_detail::texel_at(level, i, level.height - 1 - j);
  return {p[0], p[1], p[2], p[3]};
}

Texture decoded(const std::vector<std::uint8_t>& bytes) {
  auto r = decode_texture(bytes, "fixture.png");
  EXPECT_TRUE(r) << r.error().message;
  return r ? std::move(r).value() : Texture{};
}

using Rgba = std::array<int, 4>;

TEST(DecodePng, ReadsGrey) {
  Texture t = decoded(
      write_png({.width = 2, .height = 1, .color_type = PNG_COLOR_TYPE_GRAY, .samples = {7, 250}}));
  ASSERT_EQ(t.levels.size(), 2u);
  EXPECT_EQ(t.source_channels, 1);
  EXPECT_FALSE(t.has_alpha());
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{7, 7, 7, 255}));
  EXPECT_EQ(file_texel(t, 1, 0), (Rgba{250, 250, 250, 255}));
}

TEST(DecodePng, ReadsOneBitGreyAsZeroAndFull) {
  Texture t = decoded(write_png({.width = 3,
                                 .height = 1,
                                 .color_type = PNG_COLOR_TYPE_GRAY,
                                 .bit_depth = 1,
                                 .samples = {0b10100000}}));
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(file_texel(t, 1, 0), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(file_texel(t, 2, 0), (Rgba{255, 255, 255, 255}));
}

TEST(DecodePng, ReadsGreyAndAlpha) {
  Texture t = decoded(write_png({.width = 1,
                                 .height = 2,
                                 .color_type = PNG_COLOR_TYPE_GRAY_ALPHA,
                                 .samples = {10, 20, 30, 40}}));
  EXPECT_EQ(t.source_channels, 2);
  EXPECT_TRUE(t.has_alpha());
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{10, 10, 10, 20}));
  EXPECT_EQ(file_texel(t, 0, 1), (Rgba{30, 30, 30, 40}));
}

TEST(DecodePng, ReadsAPaletteWithTransparency) {
  PngSpec spec{.width = 3, .height = 1, .color_type = PNG_COLOR_TYPE_PALETTE, .samples = {2, 0, 1}};
  spec.palette = {{255, 0, 0}, {0, 128, 0}, {1, 2, 3}};
  spec.trns = {0, 77};  // entry 2 has none: opaque
  Texture t = decoded(write_png(spec));
  EXPECT_EQ(t.source_channels, 4);
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{1, 2, 3, 255}));
  EXPECT_EQ(file_texel(t, 1, 0), (Rgba{255, 0, 0, 0}));
  EXPECT_EQ(file_texel(t, 2, 0), (Rgba{0, 128, 0, 77}));
}

TEST(DecodePng, ReadsAPaletteWithoutTransparencyAsRgb) {
  PngSpec spec{.width = 1, .height = 1, .color_type = PNG_COLOR_TYPE_PALETTE, .samples = {0}};
  spec.palette = {{9, 8, 7}};
  Texture t = decoded(write_png(spec));
  EXPECT_EQ(t.source_channels, 3);
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{9, 8, 7, 255}));
}

TEST(DecodePng, ReadsGreyTransparencyAsAlpha) {
  PngSpec spec{.width = 2, .height = 1, .color_type = PNG_COLOR_TYPE_GRAY, .samples = {5, 6}};
  spec.grey_trns = true;
  spec.trns_colour.gray = 6;
  Texture t = decoded(write_png(spec));
  EXPECT_EQ(t.source_channels, 2);
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{5, 5, 5, 255}));
  EXPECT_EQ(file_texel(t, 1, 0), (Rgba{6, 6, 6, 0}));
}

TEST(DecodePng, RoundsSixteenBitsAsAnRgba8TextureStoresThem) {
  // 16-bit samples, big-endian: round(v * 255 / 65535).
  auto be = [](int v) {
    return std::array<std::uint8_t, 2>{std::uint8_t(v >> 8), std::uint8_t(v)};
  };
  const int values[] = {0, 128, 129, 32767, 32768, 65535, 257 * 100 + 128, 257 * 100 + 129};
  std::vector<std::uint8_t> samples;
  for (int v : values)
    for (int c = 0; c < 3; ++c) {
      auto b = be(c == 0 ? v : 1000);
      samples.insert(samples.end(), b.begin(), b.end());
    }
  Texture t = decoded(write_png({.width = 8,
                                 .height = 1,
                                 .color_type = PNG_COLOR_TYPE_RGB,
                                 .bit_depth = 16,
                                 .samples = samples}));
  EXPECT_EQ(t.source_channels, 3);
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(file_texel(t, i, 0)[0], int(std::lround(values[i] * 255.0 / 65535.0))) << values[i];
  EXPECT_EQ(file_texel(t, 0, 0)[3], 255);
}

TEST(DecodePng, ReadsRgbaSixteenBitsUnpremultiplied) {
  std::vector<std::uint8_t> samples = {0xff, 0xff, 0x80, 0x00, 0x00, 0x00, 0x00, 0x00};
  Texture t = decoded(write_png({.width = 1,
                                 .height = 1,
                                 .color_type = PNG_COLOR_TYPE_RGBA,
                                 .bit_depth = 16,
                                 .samples = samples}));
  EXPECT_EQ(t.source_channels, 4);
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{255, 128, 0, 0}));  // alpha 0 keeps its colour
}

TEST(DecodePng, IgnoresGammaAsOpenGlDoes) {
  Texture t = decoded(write_png({.width = 2,
                                 .height = 1,
                                 .color_type = PNG_COLOR_TYPE_GRAY,
                                 .samples = {60, 200},
                                 .gamma = 1.0}));
  EXPECT_EQ(file_texel(t, 0, 0), (Rgba{60, 60, 60, 255}));
  EXPECT_EQ(file_texel(t, 1, 0), (Rgba{200, 200, 200, 255}));
}

TEST(DecodePng, ReadsAnInterlacedFile) {
  std::vector<std::uint8_t> samples;
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 11; ++i)
      samples.insert(samples.end(), {std::uint8_t(i * 20), std::uint8_t(j * 25), 7});
  Texture t =
      decoded(write_png({.width = 11, .height = 9, .samples = samples, .interlaced = true}));
  ASSERT_EQ(t.levels.size(), 4u);
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 11; ++i) EXPECT_EQ(file_texel(t, i, j), (Rgba{i * 20, j * 25, 7, 255}));
}

TEST(DecodePng, RefusesATruncatedFile) {
  std::vector<std::uint8_t> bytes =
      write_png({.width = 16, .height = 16, .samples = std::vector<std::uint8_t>(16 * 16 * 3, 90)});
  for (std::size_t keep : {bytes.size() - 13, bytes.size() / 2, std::size_t(40), std::size_t(9)}) {
    auto r = decode_texture(std::span(bytes).first(keep), "cut.png");
    ASSERT_FALSE(r) << keep;
    EXPECT_TRUE(r.error().message.starts_with("cut.png: ")) << r.error().message;
  }
}

// A PNG whose IHDR claims a size, with nothing after it: the CRC is right, so only the size can
// stop it.
std::vector<std::uint8_t> png_header_claiming(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> bytes = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  auto u32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(std::uint8_t(v >> shift));
  };
  u32(13);
  const std::size_t type_at = bytes.size();
  bytes.insert(bytes.end(), {'I', 'H', 'D', 'R'});
  u32(width);
  u32(height);
  bytes.insert(bytes.end(), {8, 2, 0, 0, 0});
  u32(png_uint_32(crc32(0, bytes.data() + type_at, 17)));
  u32(0);
  const std::size_t end_at = bytes.size();
  bytes.insert(bytes.end(), {'I', 'E', 'N', 'D'});
  u32(png_uint_32(crc32(0, bytes.data() + end_at, 4)));
  return bytes;
}

TEST(DecodePng, RefusesASizeOverTheLimitsFromItsHeader) {
  auto big = decode_texture(png_header_claiming(100000, 100000), "big.png");
  ASSERT_FALSE(big);
  EXPECT_EQ(big.error().message,
            "big.png: 100000x100000 is over the texture limit of 16384 a side");
  auto many = decode_texture(png_header_claiming(16384, 16384), "many.png");
  ASSERT_FALSE(many);
  EXPECT_EQ(many.error().message,
            "many.png: 16384x16384 is over the texture limit of 67108864 texels");
}

TEST(DecodePng, RefusesAChunkLongerThanTheFile) {
  std::vector<std::uint8_t> bytes = png_header_claiming(4, 4);
  bytes[33 + 0] = 0x7f;  // IEND's length: 2 GB
  auto r = decode_texture(bytes, "long.png");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("runs past the end of the file"), std::string::npos)
      << r.error().message;
}

TEST(DecodeTexture, RefusesWhatIsNeitherPngNorJpeg) {
  const std::vector<std::uint8_t> garbage = {'G', 'I', 'F', '8', '9', 'a', 1, 2, 3};
  auto r = decode_texture(garbage, "SpiderTex.jpg");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "SpiderTex.jpg: not a PNG or JPEG file");
  EXPECT_FALSE(decode_texture({}, "empty.png"));
  // Signatures with garbage behind them.
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 1, 2, 3, 4, 5};
  auto p = decode_texture(png, "junk.png");
  ASSERT_FALSE(p);
  EXPECT_TRUE(p.error().message.starts_with("junk.png: cannot read as PNG: ")) << p.error().message;
  std::vector<std::uint8_t> jpeg = {0xff, 0xd8, 0xff, 0xe0, 0, 3, 9, 9, 9, 9};
  auto j = decode_texture(jpeg, "junk.jpg");
  ASSERT_FALSE(j);
  EXPECT_TRUE(j.error().message.starts_with("junk.jpg: cannot read as JPEG: "))
      << j.error().message;
}

// A JPEG written by libjpeg itself, at quality 100, from rows top first.
std::vector<std::uint8_t> write_jpeg(int width, int height, int components, J_COLOR_SPACE space,
                                     std::vector<std::uint8_t> samples) {
  jpeg_compress_struct c;
  jpeg_error_mgr errors;
  c.err = jpeg_std_error(&errors);
  jpeg_create_compress(&c);
  unsigned char* out = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &out, &size);
  c.image_width = JDIMENSION(width);
  c.image_height = JDIMENSION(height);
  c.input_components = components;
  c.in_color_space = space;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 100, TRUE);
  jpeg_start_compress(&c, TRUE);
  for (int j = 0; j < height; ++j) {
    JSAMPROW row = samples.data() + std::size_t(j) * std::size_t(width * components);
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  std::vector<std::uint8_t> bytes(out, out + size);
  std::free(out);
  jpeg_destroy_compress(&c);
  return bytes;
}

TEST(DecodeJpeg, ReadsGreyAsGrey) {
  std::vector<std::uint8_t> samples;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) samples.push_back(std::uint8_t(i * 8 + j * 4));
  auto r = decode_texture(write_jpeg(16, 16, 1, JCS_GRAYSCALE, samples), "grey.jpg");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().source_channels, 1);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const Rgba t = file_texel(r.value(), i, j);
      EXPECT_NEAR(t[0], i * 8 + j * 4, 2) << i << ", " << j;  // quality 100 is nearly lossless
      EXPECT_EQ(t[1], t[0]);
      EXPECT_EQ(t[2], t[0]);
      EXPECT_EQ(t[3], 255);
    }
}

TEST(DecodeJpeg, ReadsColourAsRgb) {
  std::vector<std::uint8_t> samples;
  for (int k = 0; k < 16 * 16; ++k) samples.insert(samples.end(), {200, 40, 90});
  auto r = decode_texture(write_jpeg(16, 16, 3, JCS_RGB, samples), "colour.jpg");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().source_channels, 3);
  const Rgba t = file_texel(r.value(), 5, 9);
  EXPECT_NEAR(t[0], 200, 2);
  EXPECT_NEAR(t[1], 40, 2);
  EXPECT_NEAR(t[2], 90, 2);
  EXPECT_EQ(t[3], 255);
}

TEST(DecodeJpeg, RefusesCmyk) {
  auto r = decode_texture(write_jpeg(8, 8, 4, JCS_CMYK, std::vector<std::uint8_t>(8 * 8 * 4, 9)),
                          "print.jpg");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "print.jpg: a CMYK JPEG, which phong does not read as a texture");
}

std::filesystem::path spider_texture() { return kAssimpModels / "OBJ/SpiderTex.jpg"; }

TEST(DecodeJpeg, ReadsTheSpiderTexture) {
  if (!std::filesystem::exists(spider_texture())) GTEST_SKIP() << "assimp-testmodels not installed";
  auto r = load_texture(spider_texture());
  ASSERT_TRUE(r) << r.error().message;
  const Texture& t = r.value();
  EXPECT_EQ(t.levels[0].width, 249);
  EXPECT_EQ(t.levels[0].height, 250);
  EXPECT_EQ(t.source_channels, 3);
  EXPECT_EQ(t.levels.size(), 8u);
  // Opaque, and not one colour.
  bool varies = false;
  for (std::size_t i = 0; i < t.levels[0].rgba.size(); i += 4) {
    EXPECT_EQ(t.levels[0].rgba[i + 3], 255);
    varies = varies || t.levels[0].rgba[i] != t.levels[0].rgba[0];
  }
  EXPECT_TRUE(varies);
}

TEST(DecodeJpeg, RefusesATruncatedFile) {
  if (!std::filesystem::exists(spider_texture())) GTEST_SKIP() << "assimp-testmodels not installed";
  std::vector<std::uint8_t> bytes = read_bytes(spider_texture());
  for (std::size_t keep :
       {bytes.size() - 100, bytes.size() / 2, std::size_t(300), std::size_t(4)}) {
    auto r = decode_texture(std::span(bytes).first(keep), "cut.jpg");
    ASSERT_FALSE(r) << keep;
    EXPECT_TRUE(r.error().message.starts_with("cut.jpg: cannot read as JPEG: "))
        << r.error().message;
  }
}

TEST(DecodeJpeg, RefusesASizeOverTheLimitsFromItsHeader) {
  if (!std::filesystem::exists(spider_texture())) GTEST_SKIP() << "assimp-testmodels not installed";
  std::vector<std::uint8_t> bytes = read_bytes(spider_texture());
  // The baseline frame header (FF C0): length(2) precision(1) height(2) width(2).
  std::size_t at = 2;
  while (at + 9 < bytes.size() && !(bytes[at] == 0xff && bytes[at + 1] == 0xc0)) ++at;
  ASSERT_LT(at + 9, bytes.size());
  bytes[at + 5] = 0xea, bytes[at + 6] = 0x60;  // 60000 high
  bytes[at + 7] = 0xea, bytes[at + 8] = 0x60;  // 60000 wide
  auto r = decode_texture(bytes, "big.jpg");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "big.jpg: 60000x60000 is over the texture limit of 16384 a side");
}

// The size in a file's own header, read here without any decoder.
std::pair<int, int> header_size(const std::vector<std::uint8_t>& b) {
  if (b.size() > 24 && b[0] == 0x89) {
    auto u32 = [&](std::size_t at) {
      return int(b[at]) << 24 | int(b[at + 1]) << 16 | int(b[at + 2]) << 8 | int(b[at + 3]);
    };
    return {u32(16), u32(20)};
  }
  for (std::size_t at = 2; at + 9 < b.size();) {
    if (b[at] != 0xff) return {0, 0};
    const int marker = b[at + 1];
    const std::size_t length = std::size_t(b[at + 2]) << 8 | b[at + 3];
    if (marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc)
      return {int(b[at + 7]) << 8 | b[at + 8], int(b[at + 5]) << 8 | b[at + 6]};
    at += 2 + length;
  }
  return {0, 0};
}

TEST(DecodeTexture, ReadsEveryRealPngAndJpegOnThisMachineAtItsHeadersSize) {
  int files = 0;
  for (const auto& root : {kAssimpModels, kGlmark2}) {
    if (!std::filesystem::exists(root)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      std::string ext = entry.path().extension().string();
      for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
      if (!entry.is_regular_file() || (ext != ".png" && ext != ".jpg" && ext != ".jpeg")) continue;
      ++files;
      const std::vector<std::uint8_t> bytes = read_bytes(entry.path());
      auto r = load_texture(entry.path());
      ASSERT_TRUE(r) << r.error().message;
      EXPECT_EQ(std::pair(r.value().levels[0].width, r.value().levels[0].height),
                header_size(bytes))
          << entry.path();
      EXPECT_EQ(r.value().levels.size(), std::size_t(mip_level_count(r.value().levels[0].width,
                                                                     r.value().levels[0].height)));
    }
  }
  if (files == 0) GTEST_SKIP() << "no assimp-testmodels or glmark2-data";
}

TEST(DecodeTexture, EscapesControlCharactersSoAMessageStaysOneLine) {
  auto r = decode_texture(std::vector<std::uint8_t>{1, 2, 3}, "evil\n\x1b[31m.png");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "evil\\n\\x1b[31m.png: not a PNG or JPEG file");
}

TEST(LoadTexture, NamesAMissingFile) {
  auto r = load_texture("no/such/texture.png");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "no/such/texture.png: cannot open: No such file or directory");
}

TEST(TextureCache, GivesEveryThreadTheOneDecode) {
  const std::filesystem::path path = temp_path("shared.png");
  write_bytes(
      path,
      write_png({.width = 3, .height = 2, .samples = std::vector<std::uint8_t>(3 * 2 * 3, 40)}));
  TextureCache cache;
  std::vector<const Texture*> seen(8);
  {
    std::vector<std::jthread> threads;
    for (std::size_t i = 0; i < seen.size(); ++i)
      threads.emplace_back([&, i] {
        auto r = cache.load(path);
        seen[i] = r ? r.value().get() : nullptr;
      });
  }
  ASSERT_NE(seen[0], nullptr);
  for (const Texture* t : seen) EXPECT_EQ(t, seen[0]);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(TextureCache, DecodesAFileOnceHoweverItIsNamed) {
  const std::filesystem::path dir = temp_path("cache");
  std::filesystem::create_directories(dir / "sub");
  write_bytes(
      dir / "grey.png",
      write_png({.width = 1, .height = 1, .color_type = PNG_COLOR_TYPE_GRAY, .samples = {3}}));
  TextureCache cache;
  auto a = cache.load(dir / "grey.png");
  auto b = cache.load(dir / "sub" / ".." / "grey.png");
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(a.value().get(), b.value().get());
  EXPECT_EQ(cache.size(), 1u);
  auto missing = cache.load(dir / "missing.png");
  EXPECT_FALSE(missing);
  EXPECT_FALSE(cache.load(dir / "missing.png"));
  EXPECT_EQ(cache.size(), 2u);
}

TEST(TextureCache, ReadsAFileAsSrgbFromItsOneDecode) {
  const std::filesystem::path dir = temp_path("cache_srgb");
  std::filesystem::create_directories(dir);
  // A 2x1 black and white picture: its 1x1 level is 128 read linear, 188 (half the light) sRGB.
  write_bytes(
      dir / "bw.png",
      write_png({.width = 2, .height = 1, .color_type = PNG_COLOR_TYPE_GRAY, .samples = {0, 255}}));
  TextureCache cache;
  auto linear = cache.load(dir / "bw.png");
  auto srgb = cache.load(dir / "bw.png", ColorEncoding::srgb);
  ASSERT_TRUE(linear && srgb);
  EXPECT_EQ(linear.value()->encoding, ColorEncoding::linear);
  EXPECT_EQ(srgb.value()->encoding, ColorEncoding::srgb);
  EXPECT_EQ(srgb.value()->levels[0].rgba, linear.value()->levels[0].rgba);
  EXPECT_EQ(linear.value()->levels[1].rgba[0], 128);
  EXPECT_EQ(srgb.value()->levels[1].rgba[0], 188);
  EXPECT_EQ(cache.load(dir / "bw.png", ColorEncoding::srgb).value().get(), srgb.value().get());
  EXPECT_EQ(cache.size(), 2u);
  // A file that fails fails both ways, with one entry.
  EXPECT_FALSE(cache.load(dir / "missing.png", ColorEncoding::srgb));
  EXPECT_EQ(cache.size(), 3u);
}

}  // namespace
}  // namespace phong
