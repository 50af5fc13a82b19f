// to_unorm8 on its own, so that the build without image codecs (WebAssembly) has the same
// conversion as the PNG encoder.
#include "phong/image/image.hpp"
#include "phong/image/unorm8_rule.hpp"

#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace phong {

std::uint8_t to_unorm8(float v) { return std::uint8_t(unorm8_scaled(v)); }

void to_unorm8(const float* in, std::uint8_t* out, std::size_t n) {
  std::size_t i = 0;
#if defined(__SSE2__)
  // 16 channels at a time: the rule in vector types of 4, then SSE2's saturating packs (exact:
  // the levels are 0 to 255), which GCC 12 does not find for a vector conversion to bytes. It
  // does not vectorise the scalar loop either: it turns the clamps into branches.
  typedef float Floats __attribute__((vector_size(16)));
  auto levels = [&](std::size_t at) {
    Floats v;
    std::memcpy(&v, in + at, sizeof v);
    return _mm_cvttps_epi32(__m128(unorm8_scaled(v)));
  };
  for (; i + 16 <= n; i += 16) {
    const __m128i low = _mm_packs_epi32(levels(i), levels(i + 4));
    const __m128i high = _mm_packs_epi32(levels(i + 8), levels(i + 12));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(low, high));
  }
#endif
  for (; i < n; ++i) out[i] = to_unorm8(in[i]);
}

Image8 to_unorm8(const Image& image, ColorEncoding encoding) {
  static_assert(sizeof(Color) == 3 * sizeof(float));
  Image8 out = Image8::unfilled(image.width, image.height);
  const auto* in = reinterpret_cast<const float*>(image.pixels.data());
  if (encoding == ColorEncoding::srgb)
    to_srgb8(in, out.bytes.data(), out.bytes.size());
  else
    to_unorm8(in, out.bytes.data(), out.bytes.size());
  return out;
}

}  // namespace phong
