#include "exr_zip.hpp"

#include <libdeflate.h>

#include <cassert>
#include <cstddef>
#include <cstring>

namespace phong {

std::size_t zip_chunk(libdeflate_compressor* compressor, std::span<const std::uint8_t> raw,
                      ZipScratch& scratch, std::span<std::uint8_t> out) {
  const std::size_t n = raw.size();
  assert(n % 2 == 0 && out.size() >= n);
  auto store_as_it_was = [&] {
    std::memcpy(out.data(), raw.data(), n);
    return n;
  };
  if (n == 0) return 0;
  // Reordered and predicted in one pass over each half: in the reordered bytes, the one before
  // an even-indexed byte is the even-indexed byte two places back in the chunk, and the one
  // before the first odd-indexed byte is the last even-indexed.
  scratch.predicted.resize(n);
  std::uint8_t* const even = scratch.predicted.data();
  std::uint8_t* const odd = even + n / 2;
  auto difference = [](std::uint8_t byte, std::uint8_t before) {
    return std::uint8_t(byte - before + 128);
  };
  even[0] = raw[0];
  for (std::size_t i = 2; i < n; i += 2) even[i / 2] = difference(raw[i], raw[i - 2]);
  odd[0] = difference(raw[1], raw[n - 2]);
  for (std::size_t i = 3; i < n; i += 2) odd[i / 2] = difference(raw[i], raw[i - 2]);
  // Room for one byte less than the chunk: libdeflate returns 0 when the stream does not fit,
  // which is exactly when the chunk is stored as it was.
  std::size_t size = libdeflate_zlib_compress(compressor, even, n, out.data(), n - 1);
  return size == 0 ? store_as_it_was() : size;
}

}  // namespace phong
