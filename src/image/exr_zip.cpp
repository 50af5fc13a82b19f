#include "exr_zip.hpp"

#include <libdeflate.h>

#include <cassert>
#include <cstddef>
#include <cstring>

namespace phong {

std::size_t zip_chunk(libdeflate_compressor* compressor, std::span<const std::uint8_t> raw, ZipScratch& scratch,
                      std::span<std::uint8_t> out) {
  const std::size_t n = raw.size();
  assert(n % 2 == 0 && out.size() >= n);
  auto store_as_it_was = [&] {
    std::memcpy(out.data(), raw.data(), n);
    return n;
  };
  if (n == 0) return 0;
  scratch.reordered.resize(n);
  scratch.predicted.resize(n);
  std::uint8_t* even = scratch.reordered.data();
  std::uint8_t* odd = even + n / 2;
  for (std::size_t i = 0; i < n; i += 2) {
    even[i / 2] = raw[i];
    odd[i / 2] = raw[i + 1];
  }
  // From the reordered bytes, not the predicted ones: a reader adds each difference back to the
  // byte it has just restored.
  const std::uint8_t* t = scratch.reordered.data();
  std::uint8_t* p = scratch.predicted.data();
  p[0] = t[0];
  for (std::size_t i = 1; i < n; ++i) p[i] = std::uint8_t(t[i] - t[i - 1] + 128);
  // Room for one byte less than the chunk: libdeflate returns 0 when the stream does not fit,
  // which is exactly when the chunk is stored as it was.
  std::size_t size = libdeflate_zlib_compress(compressor, p, n, out.data(), n - 1);
  return size == 0 ? store_as_it_was() : size;
}

}  // namespace phong
