// The PNG and EXR encoders against independent decoders (libpng, OpenEXR), and the PNG reader
// on untrusted bytes.
#include "deflate_pieces.hpp"
#include "encoders.hpp"
#include "phong/image/image.hpp"
#include "support/openexr_read_back.hpp"

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <utility>

namespace phong {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

// Smooth shading, a flat background, hard edges and values out of [0,1], as a render has.
Image rendered_like(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  Image image(w, h, {0.04f, 0.045f, 0.06f});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float dx = float(x - w / 2) / float(w), dy = float(y - h / 2) / float(h);
      if (dx * dx + dy * dy < 0.1f)
        image.at(x, y) = {0.8f - dx, 0.3f + dy, float(rng() % 1000) / 999.0f * 1.5f - 0.2f};
    }
  return image;
}

std::uint16_t unorm16(float v) {
  float c = std::isnan(v) ? 0 : std::clamp(v, 0.0f, 1.0f);
  return std::uint16_t(c * 65535 + 0.5f);
}

std::vector<std::uint8_t> encode(const Image& image, PngDepth depth, int threads) {
  auto r = encode_png(image, depth, threads);
  EXPECT_TRUE(r) << r.error().message;
  return r ? r.value() : std::vector<std::uint8_t>{};
}

// Decodes with libpng's row API, independent of the simplified API read_png uses.
struct Decoded {
  int width = 0, height = 0, depth = 0;
  std::vector<std::uint8_t> rows;
};
Decoded decode_with_libpng_rows(const std::vector<std::uint8_t>& file) {
  Decoded d;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  struct Source {
    const std::vector<std::uint8_t>* bytes;
    std::size_t at = 0;
  } source{&file};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return Decoded{};
  }
  png_set_read_fn(png, &source, [](png_structp p, png_bytep out, png_size_t n) {
    auto* s = static_cast<Source*>(png_get_io_ptr(p));
    if (s->at + n > s->bytes->size()) png_error(p, "read past the end");
    std::memcpy(out, s->bytes->data() + s->at, n);
    s->at += n;
  });
  png_read_info(png, info);
  d.width = int(png_get_image_width(png, info));
  d.height = int(png_get_image_height(png, info));
  d.depth = png_get_bit_depth(png, info);
  std::size_t stride = png_get_rowbytes(png, info);
  d.rows.resize(stride * std::size_t(d.height));
  for (int y = 0; y < d.height; ++y)
    png_read_row(png, d.rows.data() + stride * std::size_t(y), nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return d;
}

TEST(PngEncoder, EightBitFilesDecodeToTheRoundedValuesAtManySizes) {
  for (auto [w, h] : std::vector<std::pair<int, int>>{
           {1, 1}, {3, 2}, {1, 500}, {700, 1}, {641, 479}, {1920, 1080}}) {
    Image image = rendered_like(w, h, 1);
    image.pixels[0] = {std::numeric_limits<float>::quiet_NaN(), -1, 7};
    Decoded d = decode_with_libpng_rows(encode(image, PngDepth::eight, 2));
    ASSERT_EQ(d.width, w);
    ASSERT_EQ(d.height, h);
    ASSERT_EQ(d.depth, 8);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k)
        mismatches += d.rows[3 * i + k] != to_unorm8(image.pixels[i][k]);
    EXPECT_EQ(mismatches, 0u) << w << "x" << h;
    EXPECT_EQ(d.rows[0], 0);  // NaN
    EXPECT_EQ(d.rows[1], 0);
    EXPECT_EQ(d.rows[2], 255);
  }
}

TEST(PngEncoder, SixteenBitFilesDecodeToTheRoundedValues) {
  Image image = rendered_like(333, 222, 2);
  Decoded d = decode_with_libpng_rows(encode(image, PngDepth::sixteen, 2));
  ASSERT_EQ(d.depth, 16);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      unsigned v = unsigned(d.rows[6 * i + 2 * k]) << 8 | d.rows[6 * i + 2 * k + 1];
      mismatches += v != unorm16(image.pixels[i][k]);
    }
  EXPECT_EQ(mismatches, 0u);
}

TEST(PngEncoder, WritesTheSameBytesForEveryThreadCount) {
  Image image = rendered_like(1000, 900, 3);
  for (PngDepth depth : {PngDepth::eight, PngDepth::sixteen}) {
    auto one = encode(image, depth, 1);
    for (int threads : {2, 3, 8}) EXPECT_TRUE(encode(image, depth, threads) == one) << threads;
  }
}

TEST(PngEncoder, AnEightBitImageGivesTheSameFileAsItsFloatSource) {
  // What the renderer's ColorFormat::unorm8 hands the writer: to_unorm8 of every channel,
  // including the clamped values (below 0, above 1) and NaN.
  Image image = rendered_like(333, 211, 9);
  image.at(0, 0) = {-0.5f, 1.5f, std::numeric_limits<float>::quiet_NaN()};
  const Image8 bytes = to_unorm8(image);
  for (int threads : {1, 3}) {
    auto from_floats = encode_png(image, PngDepth::eight, threads);
    auto from_bytes = encode_png(bytes, threads);
    ASSERT_TRUE(from_floats && from_bytes);
    EXPECT_TRUE(from_floats.value() == from_bytes.value()) << threads << " threads";
  }
}

TEST(PngEncoder, RefusesAnEmptyImage) { EXPECT_FALSE(encode_png(Image(0, 0), PngDepth::eight, 1)); }

TEST(PngReader, ReadsBackWhatWasWrittenAtBothDepths) {
  Image image = rendered_like(97, 61, 4);
  auto path8 = temp_path("codec8.png"), path16 = temp_path("codec16.png");
  ASSERT_TRUE(write_png(path8, image, PngDepth::eight));
  ASSERT_TRUE(write_png(path16, image, PngDepth::sixteen));
  auto back8 = read_png(path8);
  auto back16 = read_png(path16);
  ASSERT_TRUE(back8) << back8.error().message;
  ASSERT_TRUE(back16) << back16.error().message;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(to_unorm8(back8.value().pixels[i][k]), to_unorm8(image.pixels[i][k]));
      EXPECT_EQ(unorm16(back16.value().pixels[i][k]), unorm16(image.pixels[i][k]));
    }
}

// A PNG whose header claims the given size, followed by an empty IDAT: no image data at all.
std::vector<std::uint8_t> header_only_png(std::uint32_t w, std::uint32_t h) {
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                   0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  auto put32 = [&](std::uint32_t v) {
    for (int s : {24, 16, 8, 0}) out.push_back(std::uint8_t(v >> s));
  };
  put32(w);
  put32(h);
  for (int b : {8, 2, 0, 0, 0}) out.push_back(std::uint8_t(b));  // 8-bit RGB, no interlace
  put32(deflate::crc32(0, std::span(out).subspan(12)));
  std::size_t idat = out.size();
  put32(0);
  for (char c : {'I', 'D', 'A', 'T'}) out.push_back(std::uint8_t(c));
  put32(deflate::crc32(0, std::span(out).subspan(idat + 4)));
  return out;
}

TEST(PngReader, RefusesAbsurdSizesBeforeAllocating) {
  // 900000 x 900000 is within PNG's and libpng's width limits but 2.4 TB of RGB: allocating it
  // would throw (or abort under ASan), so passing shows the check comes first.
  auto r = read_png_bytes(header_only_png(900000, 900000), "huge.png");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("huge.png: 900000x900000 is more than"), std::string::npos)
      << r.error().message;
  auto small =
      read_png_bytes(header_only_png(64, 64), "small.png", PngReadLimits{.max_pixels = 1000});
  ASSERT_FALSE(small);
  EXPECT_NE(small.error().message.find("more than the 1000 pixels"), std::string::npos);
}

TEST(PngReader, RefusesAChunkLongerThanTheFileBeforeLibpngAllocatesIt) {
  // Found by the png fuzz target: libpng allocated the 2 GB a 45-byte file's zTXt chunk claimed.
  std::vector<std::uint8_t> bytes = header_only_png(3, 3);
  const std::size_t at = bytes.size();
  const std::uint8_t claim[] = {0x7f, 0xff, 0xff, 0xf0, 't', 'E', 'X', 't', 1, 2, 3, 4, 5, 6};
  bytes.insert(bytes.end(), std::begin(claim), std::end(claim));
  auto r = read_png_bytes(bytes, "long_chunk.png");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            "long_chunk.png: cannot read as PNG: chunk tEXt at byte " + std::to_string(at) +
                " runs past the end of the file: it claims 2147483632 bytes of data and 4 of "
                "CRC, and 6 bytes follow its header");
  bytes[at + 4] = 0x01;  // a control byte in the type is escaped: the message stays one line
  auto r2 = read_png_bytes(bytes, "long_chunk.png");
  ASSERT_FALSE(r2);
  EXPECT_NE(r2.error().message.find("chunk \\x01EXt at byte"), std::string::npos)
      << r2.error().message;
}

TEST(PngReader, ReportsDamageAsAValueAndPrintsNothing) {
  auto good = encode(rendered_like(200, 100, 5), PngDepth::eight, 1);
  std::vector<std::vector<std::uint8_t>> damaged = {
      {},
      header_only_png(10, 10),
      std::vector<std::uint8_t>(good.begin(), good.begin() + good.size() / 2)};
  auto flipped = good;
  flipped[good.size() / 2] ^= 0x55;  // inside the image data: a CRC or inflate error
  damaged.push_back(flipped);
  for (std::size_t i = 0; i < damaged.size(); ++i) {
    ::testing::internal::CaptureStderr();
    auto r = read_png_bytes(damaged[i], "damaged.png");
    std::string printed = ::testing::internal::GetCapturedStderr();
    ASSERT_FALSE(r) << i;
    EXPECT_EQ(r.error().message.rfind("damaged.png: ", 0), 0u) << r.error().message;
    EXPECT_EQ(printed, "") << i;
  }
}

TEST(PngReader, RefusesAFileLargerThanTheLimit) {
  auto path = temp_path("large_file.png");
  std::ofstream(path, std::ios::binary) << std::string(5000, 'x');
  auto r = read_png(path, PngReadLimits{.max_file_bytes = 4096});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("larger than the 4096 bytes"), std::string::npos)
      << r.error().message;
}

TEST(ExrEncoder, ReadsBackExactlyWithOpenExr) {
  Image image = rendered_like(301, 157, 6);
  image.pixels[5] = {-3.5f, 1e30f, std::numeric_limits<float>::denorm_min()};
  auto path = temp_path("exact.exr");
  for (int threads : {1, 2}) {
    ASSERT_TRUE(write_image(path, image, WriteOptions{.threads = threads}));
    const Image back = test::read_back_with_openexr(path).image;
    ASSERT_EQ(back.width, 301);
    ASSERT_EQ(back.height, 157);
    EXPECT_EQ(
        std::memcmp(back.pixels.data(), image.pixels.data(), image.pixels.size() * sizeof(Color)),
        0);
  }
}

// The encoded file, saved under `name`, as OpenEXR's own reader sees it.
test::ExrReadBack read_with_openexr(const std::vector<std::uint8_t>& file,
                                    const std::string& name) {
  auto path = temp_path(name);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(file.data()), std::streamsize(file.size()));
  return test::read_back_with_openexr(path);
}

std::vector<std::uint8_t> encode_exr_or_fail(const Image& image, int threads) {
  auto r = encode_exr(image, threads);
  EXPECT_TRUE(r) << r.error().message;
  return r ? r.value() : std::vector<std::uint8_t>{};
}

// Bit for bit, so that NaNs (and -0) compare too.
bool same_bits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Color)) == 0;
}

float from_bits(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Every kind of float a render can hold and some it should not, in every channel.
Image with_special_values(Image image) {
  const float specials[] = {0.0f,
                            -0.0f,
                            -3.5f,
                            1e30f,
                            -1e30f,
                            std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::denorm_min(),
                            -std::numeric_limits<float>::denorm_min(),
                            std::numeric_limits<float>::min() / 3,
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            from_bits(0x7fc00001u),
                            from_bits(0xffbfffffu)};
  std::size_t k = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 1 + image.pixels.size() / 40) {
    Color& c = image.pixels[i];
    c = {specials[k % std::size(specials)], specials[(k + 1) % std::size(specials)],
         specials[(k + 2) % std::size(specials)]};
    ++k;
  }
  return image;
}

TEST(ExrEncoder, OpenExrReadsBackEveryBitAtSizesThatAreNotWholeChunks) {
  for (auto [w, h] : {std::pair{1, 1}, {17, 3}, {33, 16}, {7, 33}, {1920, 1080}}) {
    Image image = with_special_values(rendered_like(w, h, unsigned(w * 31 + h)));
    test::ExrReadBack back = read_with_openexr(encode_exr_or_fail(image, 2), "sizes.exr");
    EXPECT_TRUE(same_bits(back.image, image)) << w << "x" << h;
  }
}

// Ids past 2^24, where a float channel would round them (2^24 + 1 to 2^24), and the largest.
TEST(ExrEncoder, WritesIdsAsAUintChannelOpenExrReadsBackExactly) {
  for (auto [w, h] : {std::pair{1, 1}, {37, 17}, {300, 40}}) {
    IdImage ids = IdImage::unfilled(w, h);
    std::mt19937 rng{unsigned(w)};
    for (std::uint32_t& id : ids.ids) id = std::uint32_t(rng());
    ids.ids[0] = (1u << 24) + 1;
    if (ids.ids.size() > 2) ids.ids[1] = 0xffffffffu, ids.ids[2] = 0;
    auto path = temp_path("ids.exr");
    auto file = encode_image(path, ids, WriteOptions{.threads = 2});
    ASSERT_TRUE(file) << file.error().message;
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(file.value().data()),
               std::streamsize(file.value().size()));
    const test::ExrIdReadBack back = test::read_ids_with_openexr(path);
    const Imf::ChannelList& channels = back.header.channels();
    ASSERT_NE(channels.findChannel("id"), nullptr);
    EXPECT_EQ(channels.findChannel("id")->type, Imf::UINT);
    int count = 0;
    for (auto c = channels.begin(); c != channels.end(); ++c) ++count;
    EXPECT_EQ(count, 1);
    EXPECT_EQ(back.header.compression(), Imf::ZIP_COMPRESSION);
    ASSERT_EQ(back.image.width, w);
    ASSERT_EQ(back.image.height, h);
    EXPECT_TRUE(back.image.ids == ids.ids) << w << "x" << h;
    EXPECT_EQ(back.image.ids[0], (1u << 24) + 1);
  }
}

TEST(ExrEncoder, RefusesToWriteIdsToAnythingButExr) {
  auto r = encode_image("ids.png", IdImage::unfilled(2, 2), WriteOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("ids.png: an id image is written as EXR"), std::string::npos)
      << r.error().message;
}

TEST(ExrEncoder, OpenExrReadsTheHeaderAttributesAsWritten) {
  test::ExrReadBack back =
      read_with_openexr(encode_exr_or_fail(rendered_like(40, 20, 3), 1), "header.exr");
  const Imf::Header& h = back.header;
  EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
  EXPECT_EQ(h.lineOrder(), Imf::INCREASING_Y);
  EXPECT_EQ(h.displayWindow(), h.dataWindow());
  EXPECT_EQ(h.dataWindow().min, Imath::V2i(0, 0));
  EXPECT_EQ(h.dataWindow().max, Imath::V2i(39, 19));
  EXPECT_EQ(h.pixelAspectRatio(), 1.0f);
  EXPECT_EQ(h.screenWindowCenter(), Imath::V2f(0, 0));
  EXPECT_EQ(h.screenWindowWidth(), 1.0f);
  std::vector<std::string> names;
  for (auto c = h.channels().begin(); c != h.channels().end(); ++c) {
    names.push_back(c.name());
    EXPECT_EQ(c.channel().type, Imf::FLOAT) << c.name();
    EXPECT_EQ(c.channel().xSampling, 1);
    EXPECT_EQ(c.channel().ySampling, 1);
    EXPECT_FALSE(c.channel().pLinear);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"B", "G", "R"}));
}

// Where the header's closing NUL is: after the magic number and version, attributes of name,
// type, size and value.
std::size_t header_end(const std::vector<std::uint8_t>& file) {
  std::size_t at = 8;
  while (file.at(at) != 0) {
    at += std::strlen(reinterpret_cast<const char*>(&file[at])) + 1;
    at += std::strlen(reinterpret_cast<const char*>(&file[at])) + 1;
    std::int32_t size;
    std::memcpy(&size, &file.at(at), 4);
    at += 4 + std::size_t(size);
  }
  return at;
}

std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The reference: OpenEXR's writer with the attributes a default header has, the same compression
// and channels. Its header, and the first chunk's offset after it, are byte for byte phong's.
TEST(ExrEncoder, WritesTheSameHeaderBytesAsOpenExrsOwnWriter) {
  Image image = rendered_like(33, 20, 4);
  auto path = temp_path("reference.exr");
  {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* name : {"R", "G", "B"})
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(test::rgb_slices(image));
    out.writePixels(image.height);
  }
  auto reference = read_file_bytes(path);
  auto ours = encode_exr_or_fail(image, 1);
  const std::size_t through_first_offset = header_end(reference) + 1 + 8;
  ASSERT_GE(ours.size(), through_first_offset);
  EXPECT_EQ(
      std::vector<std::uint8_t>(ours.begin(), ours.begin() + std::ptrdiff_t(through_first_offset)),
      std::vector<std::uint8_t>(reference.begin(),
                                reference.begin() + std::ptrdiff_t(through_first_offset)));
}

// The chunks' data sizes, read from the file by the layout (offset table, then per chunk its
// first line and data size).
std::vector<std::int32_t> chunk_data_sizes(const std::vector<std::uint8_t>& file, int height) {
  const std::size_t table_at = header_end(file) + 1;
  std::vector<std::int32_t> sizes;
  for (int i = 0; i < (height + 15) / 16; ++i) {
    std::uint64_t offset;
    std::memcpy(&offset, &file.at(table_at + 8 * std::size_t(i)), 8);
    std::int32_t line_and_size[2];
    std::memcpy(line_and_size, &file.at(offset), 8);
    EXPECT_EQ(line_and_size[0], 16 * i);
    sizes.push_back(line_and_size[1]);
  }
  return sizes;
}

TEST(ExrEncoder, StoresChunksThatDoNotCompressAsTheyAre) {
  const int w = 50, h = 37;  // three chunks, the last of 5 lines
  std::mt19937 rng(12);      // 32-bit draws, any bit pattern a float can have
  Image noise(w, h);
  for (Color& c : noise.pixels)
    c = {from_bits(std::uint32_t(rng())), from_bits(std::uint32_t(rng())),
         from_bits(std::uint32_t(rng()))};
  auto file = encode_exr_or_fail(noise, 2);
  EXPECT_EQ(chunk_data_sizes(file, h),
            (std::vector<std::int32_t>{16 * w * 12, 16 * w * 12, 5 * w * 12}));
  EXPECT_TRUE(same_bits(read_with_openexr(file, "noise.exr").image, noise));

  Image flat(w, h, {0.25f, 0.5f, 1.0f});  // the other way, for contrast: every chunk compressed
  for (std::int32_t size : chunk_data_sizes(encode_exr_or_fail(flat, 2), h))
    EXPECT_LT(size, 5 * w * 12);
}

TEST(ExrEncoder, WritesTheSameBytesForEveryThreadCount) {
  Image image = with_special_values(rendered_like(301, 157, 8));
  auto one = encode_exr_or_fail(image, 1);
  for (int threads : {2, 3, 8}) EXPECT_EQ(encode_exr_or_fail(image, threads), one) << threads;
}

TEST(ExrEncoder, RefusesAnEmptyImage) {
  auto r = encode_exr(Image(0, 0), 1);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("empty"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace phong
