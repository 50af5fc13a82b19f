// Images to the bytes of a PNG or OpenEXR file, in memory: the writer then puts them on disk
// atomically (atomic_file.hpp), so no library ever touches the output path or prints.
#pragma once

#include "phong/image/image.hpp"

#include <cstdint>
#include <vector>

namespace phong {

// The deflate a PNG's bands go through. The writers use `standard`: the run coder for 8-bit
// rows, libdeflate level 2 for 16-bit ones. The others are there to be measured against it
// (bench/png_deflate_bench.cpp): libdeflate or zlib (raw deflate, Z_SYNC_FLUSH per band) at a
// level, zlib with a strategy (Z_RLE is 3) and memLevel; one_band makes the whole image one
// band, deflated in one call on one thread (so libdeflate's stream needs no walking).
struct PngDeflate {
  enum class Kind { standard, runs, libdeflate, zlib };
  Kind kind = Kind::standard;
  int level = 0;
  int strategy = 0;
  int mem_level = 8;
  bool one_band = false;
};

// The PNG: IHDR, one IDAT per band of rows (deflated in parallel, one zlib stream), IEND.
Result<std::vector<std::uint8_t>> encode_png(const Image& image, PngDepth depth, int threads,
                                             const PngDeflate& how = {});
// An 8-bit image as an 8-bit PNG: the same bytes as its float source's.
Result<std::vector<std::uint8_t>> encode_png(const Image8& image, int threads, const PngDeflate& how = {});

// The OpenEXR file: 32-bit float R, G, B, scan lines, ZIP compression per 16 lines (libdeflate,
// exr_zip.hpp), chunks compressed on the workers. PIZ made 15% smaller files than ZIP for the
// same CPU time with OpenEXR's zlib, but ZIP is what readers decode fastest and every reader
// supports (docs/performance.md).
Result<std::vector<std::uint8_t>> encode_exr(const Image& image, int threads);

}  // namespace phong
