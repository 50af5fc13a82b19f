// One zlib stream (RFC 1950) made of pieces that are deflated independently, so that workers
// can compress the bands of one PNG at the same time: zlib's raw deflate, reset for each piece so
// that no piece refers back into another (which deflate allows). A piece that is not the last
// ends with Z_SYNC_FLUSH: zlib's empty stored block (3 header bits, padding to a byte, LEN 0000
// NLEN FFFF), so the next piece starts on a byte boundary and the stream is not final; the last
// piece ends with Z_FINISH. The stream's Adler-32 is combined from the pieces' (zlib's
// adler32_combine). libdeflate makes only whole streams, final, with no way to continue them
// short of decoding their blocks; it deflates an image in one piece (docs/png-deflate.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

struct libdeflate_compressor;
struct z_stream_s;

namespace phong::deflate {

enum class PieceRole { middle, last };

// Deflates raw into out, replacing its contents after keep_prefix bytes, as a piece of a larger
// stream: for PieceRole::last the last block is marked final, for PieceRole::middle a sync flush
// ends it. The stream is zlib's raw deflate (deflateInit2 with windowBits -15). False on a zlib
// error.
bool deflate_with_zlib(z_stream_s* stream, std::span<const std::uint8_t> raw, PieceRole role,
                       std::vector<std::uint8_t>& out, std::size_t keep_prefix);
// raw as one whole raw deflate stream, its last block final, after keep_prefix bytes of out.
// False only when libdeflate fails (it cannot, given its bound).
bool deflate_whole_with_libdeflate(libdeflate_compressor* compressor,
                                   std::span<const std::uint8_t> raw,
                                   std::vector<std::uint8_t>& out, std::size_t keep_prefix);

// The two-byte zlib header phong writes: deflate, 32 KiB window, "fast" level.
inline constexpr std::uint8_t kZlibHeader[2] = {0x78, 0x5e};

std::uint32_t adler32(std::uint32_t adler, std::span<const std::uint8_t> data);
// Adler-32 of A followed by B, from A's and B's and B's length.
std::uint32_t adler32_combine(std::uint32_t adler_a, std::uint32_t adler_b, std::size_t size_b);
std::uint32_t crc32(std::uint32_t crc, std::span<const std::uint8_t> data);

}  // namespace phong::deflate
