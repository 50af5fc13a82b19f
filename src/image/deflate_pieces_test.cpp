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
using Compressor = std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)>;

Compressor make_compressor(int level) { return {libdeflate_alloc_compressor(level), &libdeflate_free_compressor}; }

// Kinds of data that make libdeflate choose each block type: stored (noise), fixed and
// dynamic Huffman codes (text, runs, image-like gradients), in sizes across block limits; for
// the run coder: no runs with flat counts, one long run, skewed counts, short runs.
Bytes sample(const std::string& kind, std::size_t size, unsigned seed) {
  std::mt19937 rng(seed);
  Bytes data(size);
  for (std::size_t i = 0; i < size; ++i) {
    if (kind == "noise") data[i] = std::uint8_t(rng());
    else if (kind == "zeros") data[i] = 0;
    else if (kind == "text") data[i] = std::uint8_t("the quick brown fox jumps "[rng() % 26]);
    else data[i] = std::uint8_t((i / 3) % 7 == 0 ? rng() % 4 : (i * 7 / 1000) % 256);  // "image"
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

TEST(FindStreamEnd, FindsTheEndOfEveryLibdeflateStream) {
  for (const char* kind : {"noise", "zeros", "text", "image"}) {
    for (std::size_t size : {0u, 1u, 100u, 70000u, 400000u}) {
      for (int level : {0, 1, 2, 6, 12}) {
        Bytes data = sample(kind, size, 7);
        auto c = make_compressor(level);
        Bytes out(libdeflate_deflate_compress_bound(c.get(), size));
        out.resize(libdeflate_deflate_compress(c.get(), data.data(), size, out.data(), out.size()));
        auto end = find_stream_end(out);
        ASSERT_TRUE(end) << kind << " " << size << " level " << level;
        EXPECT_EQ((end->end_bit + 7) / 8, out.size()) << kind << " " << size << " level " << level;
        EXPECT_EQ(out[end->final_block_bit / 8] >> (end->final_block_bit % 8) & 1, 1);
      }
    }
  }
}

TEST(FindStreamEnd, RejectsWhatIsNotDeflate) {
  EXPECT_FALSE(find_stream_end(Bytes{}));
  EXPECT_FALSE(find_stream_end(Bytes{0x07}));                    // BTYPE 11 is reserved
  EXPECT_FALSE(find_stream_end(Bytes{0x01, 0x05, 0x00, 0x00}));  // stored LEN 5 but NLEN not its complement
  EXPECT_FALSE(find_stream_end(Bytes{0x00, 0x00, 0x00, 0xff, 0xff}));  // an empty stored block, never final
  Bytes data = sample("text", 5000, 1);
  auto c = make_compressor(6);
  Bytes out(libdeflate_deflate_compress_bound(c.get(), data.size()));
  out.resize(libdeflate_deflate_compress(c.get(), data.data(), data.size(), out.data(), out.size()));
  out.resize(out.size() / 2);
  EXPECT_FALSE(find_stream_end(out)) << "a truncated stream";
}

TEST(FindStreamEnd, NeverReadsOutOfBoundsOnRandomBytes) {
  // The walker only ever sees libdeflate's output, but must not crash on anything (ASan checks).
  std::mt19937 rng(3);
  for (int i = 0; i < 2000; ++i) {
    Bytes junk(rng() % 64);
    for (auto& b : junk) b = std::uint8_t(rng());
    (void)find_stream_end(junk);
  }
}

TEST(LibdeflatePieces, PiecesCompressedAloneMakeOneValidZlibStream) {
  for (const char* kind : {"noise", "zeros", "text", "image"}) {
    for (std::size_t piece_size : {1u, 1000u, 65535u, 65536u, 300000u}) {
      for (int level : {1, 2, 9}) {
        Bytes data = sample(kind, piece_size * 3 + 17, 11);
        auto c = make_compressor(level);
        Bytes stream(kZlibHeader, kZlibHeader + 2);
        std::uint32_t adler = 1;
        for (std::size_t at = 0; at < data.size(); at += piece_size) {
          std::size_t n = std::min(piece_size, data.size() - at);
          std::span<const std::uint8_t> piece(data.data() + at, n);
          Bytes out = {0xAB};  // the prefix kept in front
          auto role = at + n == data.size() ? PieceRole::last : PieceRole::middle;
          ASSERT_TRUE(deflate_with_libdeflate(c.get(), piece, role, out, 1));
          EXPECT_EQ(out[0], 0xAB);
          stream.insert(stream.end(), out.begin() + 1, out.end());
          adler = at == 0 ? adler32(1, piece) : adler32_combine(adler, adler32(1, piece), n);
        }
        for (int shift : {24, 16, 8, 0}) stream.push_back(std::uint8_t(adler >> shift));
        int status = 0;
        Bytes back = inflate_zlib(stream, data.size(), status);
        EXPECT_EQ(status, Z_STREAM_END) << kind << " pieces of " << piece_size << " level " << level;
        EXPECT_TRUE(back == data) << kind << " pieces of " << piece_size << " level " << level;
      }
    }
  }
}

// Deflates data in pieces of piece_size into one zlib stream with deflate_runs, as the PNG
// encoder does for 8-bit rows.
Bytes deflate_in_pieces(const Bytes& data, std::size_t piece_size) {
  Bytes stream(kZlibHeader, kZlibHeader + 2);
  std::uint32_t adler = 1;
  std::size_t at = 0;
  do {
    std::size_t n = std::min(piece_size, data.size() - at);
    std::span<const std::uint8_t> piece(data.data() + at, n);
    Bytes out = {0xAB};  // the prefix kept in front
    auto role = at + n == data.size() ? PieceRole::last : PieceRole::middle;
    deflate_runs(piece, role, out, 1);
    EXPECT_EQ(out[0], 0xAB);
    stream.insert(stream.end(), out.begin() + 1, out.end());
    adler = at == 0 ? adler32(1, piece) : adler32_combine(adler, adler32(1, piece), n);
    at += n;
  } while (at < data.size());
  for (int shift : {24, 16, 8, 0}) stream.push_back(std::uint8_t(adler >> shift));
  return stream;
}

void expect_round_trip(const Bytes& data, std::size_t piece_size, const std::string& what) {
  Bytes stream = deflate_in_pieces(data, piece_size);
  int status = 0;
  Bytes back = inflate_zlib(stream, data.size(), status);
  EXPECT_EQ(status, Z_STREAM_END) << what;  // zlib checks every code and the Adler-32
  EXPECT_TRUE(back == data) << what;
}

TEST(RunDeflate, PiecesCompressedAloneMakeOneValidZlibStream) {
  for (const char* kind : {"noise", "zeros", "text", "image"})
    for (std::size_t piece_size : {1u, 1000u, 65535u, 65536u, 300000u})
      expect_round_trip(sample(kind, piece_size * 3 + 17, 11), piece_size,
                        std::string(kind) + " in pieces of " + std::to_string(piece_size));
  expect_round_trip(Bytes{}, 100, "nothing at all");
  expect_round_trip(Bytes{42}, 100, "one byte");
}

TEST(RunDeflate, RunsOfEveryLengthDecodeExactly) {
  // Runs become matches of at most 258; around the multiples of 258 the last matches must still
  // be at least 3 long. Each run is followed by a different byte.
  Bytes data;
  for (std::size_t length = 1; length <= 1100; ++length) data.insert(data.end(), length, std::uint8_t(length % 2 ? 7 : 9));
  expect_round_trip(data, data.size(), "one piece");
  expect_round_trip(data, 4099, "pieces cutting through runs");
}

TEST(RunDeflate, SkewedCountsStillGiveCodesOfAtMostFifteenBits) {
  // Counts growing like the Fibonacci numbers make an optimal Huffman code about 26 deep; the
  // encoder must limit it to 15 (zlib rejects longer codes). No two neighbours are equal, so
  // every byte is a literal.
  Bytes data;
  std::uint32_t a = 1, b = 1;
  for (int symbol = 0; symbol < 27; ++symbol) {
    data.insert(data.end(), a, std::uint8_t(symbol));
    std::uint32_t next = a + b;
    a = b, b = next;
  }
  std::mt19937 rng(5);
  std::shuffle(data.begin(), data.end(), rng);
  for (std::size_t i = 1; i < data.size(); ++i)
    if (data[i] == data[i - 1]) data[i] = std::uint8_t(200 + data[i] % 50);
  expect_round_trip(data, data.size(), "skewed");
}

TEST(RunDeflate, RunsCostAlmostNothing) {
  // A flat background filters to zeros: a mebibyte of them is about four thousand matches.
  Bytes zeros(1 << 20, 0);
  EXPECT_LT(deflate_in_pieces(zeros, zeros.size()).size(), 2000u);
  Bytes noise = sample("noise", 1 << 16, 3);
  EXPECT_LT(deflate_in_pieces(noise, noise.size()).size(), noise.size() * 101 / 100 + 200)
      << "noise costs at most its own size and the codes";
}

TEST(RunDeflate, TheShortestRunIsAMatchWhereverItStarts) {
  // Runs of a byte and kMinMatch (3) copies, after 1 to 8 bytes with no run, so that they start
  // at every place of the encoder's 8-byte words; beside the same data with the copies made
  // different bytes, all from the same 200 values. As a match a run's copies cost a few bits,
  // as literals about as much as the different bytes.
  Bytes runs, no_runs;
  for (std::size_t group = 0; group < 4000; ++group) {
    for (std::size_t k = 0; k <= group % 8; ++k) {
      const std::uint8_t b = std::uint8_t((group * 7 + k * 13) % 200);
      runs.push_back(b);
      no_runs.push_back(b);
    }
    const std::size_t value = (group * 11 + 5) % 200;
    for (std::size_t k = 0; k < 4; ++k) {
      runs.push_back(std::uint8_t(value));
      no_runs.push_back(std::uint8_t((value + k * 37) % 200));
    }
  }
  expect_round_trip(runs, runs.size(), "short runs");
  EXPECT_LT(deflate_in_pieces(runs, runs.size()).size() * 10,
            deflate_in_pieces(no_runs, no_runs.size()).size() * 8);
}

TEST(DeflatePieces, AdlerCombineEqualsTheChecksumOfTheWhole) {
  Bytes data = sample("text", 100000, 5);
  std::span<const std::uint8_t> all(data);
  std::uint32_t whole = adler32(1, all);
  std::uint32_t combined = adler32_combine(adler32(1, all.first(33333)), adler32(1, all.subspan(33333)), 100000 - 33333);
  EXPECT_EQ(combined, whole);
  EXPECT_EQ(whole, std::uint32_t(::adler32(1, data.data(), uInt(data.size()))));
}

}  // namespace
}  // namespace phong::deflate
