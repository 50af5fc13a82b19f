// Images to the bytes of a PNG or OpenEXR file, in memory: the writer then puts them on disk
// atomically (atomic_file.hpp), so no library ever touches the output path or prints.
#pragma once

#include "phong/image/image.hpp"

#include <cstdint>
#include <vector>

namespace phong {

// The PNG: IHDR, for sRGB values sRGB, gAMA and cHRM, one IDAT per band of rows (8-bit rows
// deflated in parallel by zlib, 16-bit ones as one band by libdeflate; one zlib stream), IEND.
// encoding: the file's values (WriteOptions::encoding). alpha: an RGBA file (WriteOptions::alpha).
Result<std::vector<std::uint8_t>> encode_png(const Image& image, PngDepth depth, int threads,
                                             ColorEncoding encoding = ColorEncoding::linear,
                                             const Image* alpha = nullptr);
// An 8-bit image as an 8-bit PNG: the same bytes as its float source's.
Result<std::vector<std::uint8_t>> encode_png(const Image8& image, int threads,
                                             ColorEncoding encoding = ColorEncoding::linear,
                                             const Image* alpha = nullptr);

// The OpenEXR file: 32-bit float R, G, B, scan lines, ZIP compression per 16 lines (libdeflate,
// exr_zip.hpp), chunks compressed on the workers. PIZ made 15% smaller files than ZIP for the
// same CPU time with OpenEXR's zlib, but ZIP is what readers decode fastest and every reader
// supports (docs/performance.md).
// alpha: an A channel too (WriteOptions::alpha; A, B, G, R, the file's alphabetical order).
Result<std::vector<std::uint8_t>> encode_exr(const Image& image, int threads,
                                             const Image* alpha = nullptr);
// The same layout with one channel, "id", of OpenEXR's UINT pixel type (32-bit unsigned).
Result<std::vector<std::uint8_t>> encode_exr(const IdImage& image, int threads);

// A baseline JPEG (libjpeg-turbo's defaults: 4:2:0 chroma, Huffman tables of the standard) of
// an 8-bit image; quality as WriteOptions::quality.
Result<std::vector<std::uint8_t>> encode_jpeg(const Image8& image, int quality);

}  // namespace phong
