// to_unorm8 on its own, so that the build without image codecs (WebAssembly) has the same
// conversion as the PNG encoder.
#include "phong/image/image.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace phong {

std::uint8_t to_unorm8(float v) {
  // v > 0 is false for NaN, so NaN (a bug upstream) becomes 0 and the cast is never UB.
  float c = v > 0 ? v : 0;
  c = c < 1 ? c : 1;
  return std::uint8_t(c * 255 + 0.5f);
}

void to_unorm8(const float* in, std::uint8_t* out, std::size_t n) {
  std::size_t i = 0;
#if defined(__SSE2__)
  // 16 channels at a time, exactly as the scalar to_unorm8 (the same multiply, then add, then
  // truncation): GCC 12 does not vectorise the scalar loop (it turns the clamps into branches).
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1), scale = _mm_set1_ps(255), half = _mm_set1_ps(0.5f);
  auto four = [&](const float* p) {
    // MAXPS returns its second operand when the first is NaN, so NaN becomes 0 as in to_unorm8.
    __m128 c = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(p), zero), one);
    return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(c, scale), half));
  };
  for (; i + 16 <= n; i += 16) {
    __m128i low = _mm_packs_epi32(four(in + i), four(in + i + 4));
    __m128i high = _mm_packs_epi32(four(in + i + 8), four(in + i + 12));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(low, high));
  }
#endif
  for (; i < n; ++i) out[i] = to_unorm8(in[i]);
}

Image8 to_unorm8(const Image& image) {
  static_assert(sizeof(Color) == 3 * sizeof(float));
  Image8 out = Image8::unfilled(image.width, image.height);
  to_unorm8(reinterpret_cast<const float*>(image.pixels.data()), out.bytes.data(), out.bytes.size());
  return out;
}

}  // namespace phong
