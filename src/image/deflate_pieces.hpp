// One zlib stream (RFC 1950) made of pieces that are deflated independently, so that workers
// can compress the pieces of one PNG at the same time. Two ways to deflate a piece:
//
// - deflate_runs: one dynamic-Huffman block of literals and matches at distance 1, i.e. runs of
//   one repeated byte, which is what the filtered rows of a rendered 8-bit frame are mostly
//   made of (flat background and flat shading filter to runs of zeros). With no search for
//   longer matches it takes a third of libdeflate's CPU time on rendered frames, for files
//   about a fifth larger (docs/performance.md, "The encoders alone"). It writes its own
//   blocks, so a piece that is not the last simply ends without BFINAL.
// - deflate_with_libdeflate: libdeflate's search, for 16-bit rows, whose noisy low bytes make
//   runs rare (the run coder's files were 1.9 times larger there). libdeflate only makes whole
//   raw deflate streams, whose last block has BFINAL set: a decoder stops there, so such streams
//   cannot simply be concatenated. A piece that is not the last is therefore walked block by
//   block to find its final block, that block's BFINAL bit is cleared.
//
// Either way a piece that is not the last ends with an empty stored block (3 header bits,
// padding to a byte, LEN 0000 NLEN FFFF), as zlib's Z_SYNC_FLUSH makes, so the next piece
// starts on a byte boundary. No piece refers back into another (each was compressed alone),
// which deflate allows. The stream's Adler-32 is combined from the pieces' (zlib's
// adler32_combine).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

struct libdeflate_compressor;
struct z_stream_s;

namespace phong::deflate {

// Bit positions (LSB-first, as deflate counts them) in a raw deflate stream.
struct StreamEnd {
  std::size_t final_block_bit = 0;  // the BFINAL bit of the block marked final
  std::size_t end_bit = 0;          // one past the last bit of that block
};

// Walks a raw deflate stream's blocks without producing output. Nothing when the stream is not
// valid deflate or ends before its final block.
std::optional<StreamEnd> find_stream_end(std::span<const std::uint8_t> stream);

enum class PieceRole { middle, last };

// Both deflate raw into out, replacing its contents after keep_prefix bytes, as a piece of a
// larger stream: for PieceRole::last the last block is marked final, for PieceRole::middle an
// empty stored block follows. deflate_with_libdeflate is false only on an internal error
// (libdeflate's output not walkable).
void deflate_runs(std::span<const std::uint8_t> raw, PieceRole role, std::vector<std::uint8_t>& out,
                  std::size_t keep_prefix);
bool deflate_with_libdeflate(libdeflate_compressor* compressor, std::span<const std::uint8_t> raw,
                             PieceRole role, std::vector<std::uint8_t>& out, std::size_t keep_prefix);
// zlib's deflate of a piece, for comparison (bench/png_deflate_bench.cpp): the stream is raw
// deflate (deflateInit2 with windowBits -15), reset for each piece so that no piece refers into
// another; a middle piece ends with Z_SYNC_FLUSH (zlib's own empty stored block), the last with
// Z_FINISH. False on a zlib error.
bool deflate_with_zlib(z_stream_s* stream, std::span<const std::uint8_t> raw, PieceRole role,
                       std::vector<std::uint8_t>& out, std::size_t keep_prefix);

// The two-byte zlib header phong writes: deflate, 32 KiB window, "fast" level.
inline constexpr std::uint8_t kZlibHeader[2] = {0x78, 0x5e};

std::uint32_t adler32(std::uint32_t adler, std::span<const std::uint8_t> data);
// Adler-32 of A followed by B, from A's and B's and B's length.
std::uint32_t adler32_combine(std::uint32_t adler_a, std::uint32_t adler_b, std::size_t size_b);
std::uint32_t crc32(std::uint32_t crc, std::span<const std::uint8_t> data);

}  // namespace phong::deflate
