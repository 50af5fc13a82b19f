// One zlib stream (RFC 1950) made of pieces that are deflated independently, so that workers
// can compress the pieces of one PNG at the same time with libdeflate.
//
// libdeflate only makes whole raw deflate streams (RFC 1951), whose last block has BFINAL set:
// a decoder stops there, so such streams cannot simply be concatenated. A piece that is not the
// last is therefore walked block by block to find its final block, that block's BFINAL bit is
// cleared, and an empty stored block (3 header bits, padding to a byte, LEN 0000 NLEN FFFF) is
// appended so the next piece starts on a byte boundary, as zlib's Z_SYNC_FLUSH does. The next
// piece does not refer back into this one (it was compressed alone), which deflate allows. The
// stream's Adler-32 is combined from the pieces' (zlib's adler32_combine).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

struct libdeflate_compressor;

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

// Deflates raw into out (replacing its contents after keep_prefix bytes), as a piece of a
// larger stream: for PieceRole::middle the final block is made non-final and an empty stored
// block follows. False only on an internal error (libdeflate's output not walkable).
bool deflate_piece(libdeflate_compressor* compressor, std::span<const std::uint8_t> raw,
                   PieceRole role, std::vector<std::uint8_t>& out, std::size_t keep_prefix);

// The two-byte zlib header phong writes: deflate, 32 KiB window, "fast" level.
inline constexpr std::uint8_t kZlibHeader[2] = {0x78, 0x5e};

std::uint32_t adler32(std::uint32_t adler, std::span<const std::uint8_t> data);
// Adler-32 of A followed by B, from A's and B's and B's length.
std::uint32_t adler32_combine(std::uint32_t adler_a, std::uint32_t adler_b, std::size_t size_b);
std::uint32_t crc32(std::uint32_t crc, std::span<const std::uint8_t> data);

}  // namespace phong::deflate
