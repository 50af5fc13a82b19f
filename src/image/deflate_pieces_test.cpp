#include "deflate_pieces.hpp"

#include <gtest/gtest.h>
#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>

namespace phong::deflate {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Kinds of data that make a deflate choose each block type: stored (noise), fixed and dynamic
// Huffman codes (text, runs, image-like gradients), in sizes across block limits.
Bytes sample(const std::string& kind, std::size_t size, unsigned seed) {
  std::mt19937 rng(seed);
  Bytes data(size);
  for (std::size_t i = 0; i < size; ++i) {
    if (kind == "noise")
      data[i] = std::uint8_t(rng());
    else if (kind == "zeros")
      data[i] = 0;
    else if (kind == "text")
      data[i] = std::uint8_t("the quick brown fox jumps "[rng() % 26]);
    else
      data[i] = std::uint8_t((i / 3) % 7 == 0 ? rng() % 4 : (i * 7 / 1000) % 256);  // "image"
  }
  return data;
}

Bytes inflate_zlib(const Bytes& stream, std::size_t expected_size, int& status) {
  Bytes out(expected_size + 16);
  z_stream z{};
  inflateInit(&z);
  z.next_in = const_cast<Bytef*>(stream.data());
  z.avail_in = uInt(stream.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  status = inflate(&z, Z_FINISH);  // Z_STREAM_END only after the Adler-32 matched
  out.resize(z.total_out);
  inflateEnd(&z);
  return out;
}

// Deflates data in pieces of piece_size into one zlib stream with deflate_with_zlib, as the PNG
// encoder does for 8-bit rows (there with Z_RLE).
Bytes deflate_in_pieces(const Bytes& data, std::size_t piece_size, int level, int strategy) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, level, Z_DEFLATED, -15, 8, strategy), Z_OK);
  Bytes stream(kZlibHeader, kZlibHeader + 2);
  std::uint32_t adler = 1;
  std::size_t at = 0;
  do {
    std::size_t n = std::min(piece_size, data.size() - at);
    std::span<const std::uint8_t> piece(data.data() + at, n);
    Bytes out = {0xAB};  // the prefix kept in front
    auto role = at + n == data.size() ? PieceRole::last : PieceRole::middle;
    EXPECT_TRUE(deflate_with_zlib(&z, piece, role, out, 1));
    EXPECT_EQ(out[0], 0xAB);
    if (role == PieceRole::middle) {  // the sync flush's empty stored block, on a byte boundary
      EXPECT_TRUE(out.size() >= 5 &&
                  std::equal(out.end() - 4, out.end(), Bytes{0x00, 0x00, 0xff, 0xff}.begin()));
    }
    stream.insert(stream.end(), out.begin() + 1, out.end());
    adler = at == 0 ? adler32(1, piece) : adler32_combine(adler, adler32(1, piece), n);
    at += n;
  } while (at < data.size());
  deflateEnd(&z);
  for (int shift : {24, 16, 8, 0}) stream.push_back(std::uint8_t(adler >> shift));
  return stream;
}

TEST(DeflatePieces, ZlibPiecesCompressedAloneMakeOneValidZlibStream) {
  // The same z_stream for every piece, as a worker keeps it: each piece is reset, so none refers
  // back into another; zlib inflates the whole and checks every code and the Adler-32.
  for (const char* kind : {"noise", "zeros", "text", "image"})
    for (std::size_t piece_size : {1u, 1000u, 65535u, 65536u, 300000u})
      for (int strategy : {Z_RLE, Z_DEFAULT_STRATEGY}) {
        Bytes data = sample(kind, piece_size * 3 + 17, 11);
        Bytes stream = deflate_in_pieces(data, piece_size, 1, strategy);
        int status = 0;
        Bytes back = inflate_zlib(stream, data.size(), status);
        EXPECT_EQ(status, Z_STREAM_END)
            << kind << " pieces of " << piece_size << " strategy " << strategy;
        EXPECT_TRUE(back == data) << kind << " pieces of " << piece_size << " strategy "
                                  << strategy;
      }
  for (const Bytes& data : {Bytes{}, Bytes{42}}) {
    int status = 0;
    Bytes back = inflate_zlib(deflate_in_pieces(data, 100, 1, Z_RLE), data.size(), status);
    EXPECT_EQ(status, Z_STREAM_END) << data.size() << " bytes";
    EXPECT_TRUE(back == data);
  }
}

TEST(DeflatePieces, ThePiecesDoNotDependOnWhatTheStreamDidBefore) {
  // What makes the PNG's bytes the same for any thread count: a piece's bytes are the same
  // whether the z_stream is fresh or has deflated other pieces.
  Bytes a = sample("image", 200000, 1), b = sample("text", 100000, 2);
  auto piece = [](z_stream& z, const Bytes& data) {
    Bytes out;
    EXPECT_TRUE(deflate_with_zlib(&z, data, PieceRole::middle, out, 0));
    return out;
  };
  z_stream fresh{}, used{};
  ASSERT_EQ(deflateInit2(&fresh, 1, Z_DEFLATED, -15, 8, Z_RLE), Z_OK);
  ASSERT_EQ(deflateInit2(&used, 1, Z_DEFLATED, -15, 8, Z_RLE), Z_OK);
  (void)piece(used, a);
  EXPECT_TRUE(piece(fresh, b) == piece(used, b));
  deflateEnd(&fresh);
  deflateEnd(&used);
}

TEST(DeflatePieces, LibdeflateMakesOneWholeStream) {
  Bytes data = sample("image", 400000, 4);
  using Compressor = std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)>;
  Compressor c(libdeflate_alloc_compressor(1), &libdeflate_free_compressor);
  Bytes stream(kZlibHeader, kZlibHeader + 2);
  ASSERT_TRUE(deflate_whole_with_libdeflate(c.get(), data, stream, 2));
  std::uint32_t adler = adler32(1, data);
  for (int shift : {24, 16, 8, 0}) stream.push_back(std::uint8_t(adler >> shift));
  int status = 0;
  Bytes back = inflate_zlib(stream, data.size(), status);
  EXPECT_EQ(status, Z_STREAM_END);
  EXPECT_TRUE(back == data);
}

TEST(DeflatePieces, AdlerCombineEqualsTheChecksumOfTheWhole) {
  Bytes data = sample("text", 100000, 5);
  std::span<const std::uint8_t> all(data);
  std::uint32_t whole = adler32(1, all);
  std::uint32_t combined =
      adler32_combine(adler32(1, all.first(33333)), adler32(1, all.subspan(33333)), 100000 - 33333);
  EXPECT_EQ(combined, whole);
  EXPECT_EQ(whole, std::uint32_t(::adler32(1, data.data(), uInt(data.size()))));
}

}  // namespace
}  // namespace phong::deflate
