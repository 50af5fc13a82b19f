// A finished tile's 8-bit rows into the frame's image, past the cache.
#include "pipeline.hpp"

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

}  // namespace phong::raster
