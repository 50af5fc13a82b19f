// 8-bit pixels: one colour's bytes, runs of them, and a finished tile's rows into the frame's
// image past the cache.
#include "resolve.hpp"

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace phong::raster {

void copy_past_cache(std::uint8_t* to, const std::uint8_t* from, std::size_t n) {
#if defined(__SSE2__)
  std::size_t head = (16 - (reinterpret_cast<std::uintptr_t>(to) & 15)) & 15;
  if (head > n) head = n;
  std::memcpy(to, from, head);
  std::size_t i = head;
  for (; i + 16 <= n; i += 16)
    _mm_stream_si128(reinterpret_cast<__m128i*>(to + i),
                     _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + i)));
  std::memcpy(to + i, from + i, n - i);
#else
  std::memcpy(to, from, n);
#endif
}

void end_copies_past_cache() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

Bytes3 bytes_of(const Color& c) { return {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b)}; }

Bytes3 bytes_of(const Color& c, ColorEncoding encoding) {
  if (encoding == ColorEncoding::linear) return bytes_of(c);
  return {srgb8_of_linear(c.r), srgb8_of_linear(c.g), srgb8_of_linear(c.b)};
}

// `count` pixels of one colour from p, 16 pixels (48 bytes) a copy: byte by byte, the
// background of a model's tiles was an eighth of the Phong resolve's samples (the bunny).
void fill_bytes(std::uint8_t* p, int count, const Bytes3& rgb) {
  if (count >= 16) {
    std::array<std::uint8_t, 48> sixteen;
    for (std::size_t i = 0; i < 16; ++i) std::copy_n(rgb.data(), 3, &sixteen[3 * i]);
    for (; count >= 16; count -= 16, p += 48) std::copy_n(sixteen.data(), 48, p);
  }
  for (; count > 0; --count, p += 3) std::copy_n(rgb.data(), 3, p);
}

}  // namespace phong::raster
