// OpenEXR's ZIP compression of one chunk (compression type 3, ZIP_COMPRESSION: 16 scan lines a
// chunk), as the file format defines it and every reader undoes it: the chunk's bytes
// reordered, the even-indexed first and then the odd-indexed (for floats, mostly the high
// bytes of one half-word apart from the low ones), then each byte after the first replaced by
// its difference from the byte before it plus 128 (mod 256), then one zlib stream (RFC 1950).
// When that is not smaller than the chunk, the chunk is stored as it was, unreordered and
// unpredicted: a reader inflates only data shorter than the chunk's uncompressed size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

struct libdeflate_compressor;

namespace phong {

// A worker's buffer for the reordered, predicted bytes, reused chunk after chunk (a fresh page
// costs a fault; see png_encode.cpp).
struct ZipScratch {
  std::vector<std::uint8_t> predicted;
};

// Writes the bytes to store for the chunk `raw` (whole 4-byte floats, so an even count) to `out`,
// which has room for raw.size() bytes, and returns how many there are: raw.size() when the
// chunk is stored as it was.
std::size_t zip_chunk(libdeflate_compressor* compressor, std::span<const std::uint8_t> raw,
                      ZipScratch& scratch, std::span<std::uint8_t> out);

}  // namespace phong
