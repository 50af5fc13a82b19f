// The sampler's arithmetic (texture.hpp's sample_texture and level_of_detail, docs/textures.md),
// written once over a lane type F: float for one sample (the scalar sampler, `explain`, the
// probe) and GCC vectors of floats for a group of pixels (the rasterizer's lane kernels). Each
// lane computes bit for bit what the scalar code computes for its sample: IEEE float with no
// fused multiply-add, integer fixed point, and choices made as per-lane selects.
//
// It lives in the SIMD target's namespace (PHONG_SIMD_TARGET, phong/math/lanes.hpp): code built
// for AVX-512 instantiating these templates is a symbol of its own, never the copy that baseline
// code links to. texture.hpp includes this header; it may be included on its own as well.
#pragma once

#include "phong/math/lanes.hpp"
#include "phong/texture/texture.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace phong::simd::PHONG_SIMD_TARGET::sampling {

// The integer lanes that go with F: 32-bit signed (indices, fixed point) and unsigned (texels:
// RGBA8 words, two channels of a word in 16-bit fields).
template <class F, bool kScalar = std::is_same_v<F, float>>
struct LaneInts {
  using I = std::int32_t;
  using U = std::uint32_t;
};
template <class F>
struct LaneInts<F, false> {
  using I = typename LaneVectors<int(sizeof(F) / 4)>::Int32;
  using U = typename LaneVectors<int(sizeof(F) / 4)>::Uint32;
};
template <class F>
using IntOf = typename LaneInts<F>::I;
template <class F>
using UintOf = typename LaneInts<F>::U;

// Each element of v as To's element type (C++'s conversions: truncation toward zero from float).
template <class To, class From>
[[gnu::always_inline]] inline To convert(const From& v) {
  if constexpr (std::is_arithmetic_v<From>)
    return To(v);
  else
    return __builtin_convertvector(v, To);
}

// Whether any lane of a mask (a bool, or a vector comparison's -1/0 lanes) is set.
template <class M>
[[gnu::always_inline]] inline bool any_lane(const M& m) {
  if constexpr (std::is_arithmetic_v<M>) {
    return m != 0;
  } else {
    bool any = false;
    for (int k = 0; k < int(sizeof(M) / 4); ++k) any |= m[k] != 0;
    return any;
  }
}

// Masks below are combined with & (bools promote to int, vector lanes are -1 or 0) and used as
// `mask ? a : b`, which for vectors picks lane by lane (GCC's vector conditional).

inline constexpr float kInv255 = 1.0f / 255.0f;
inline constexpr float kTwo23 = 8388608.0f;

// Round half to even (what cvtps2dq and roundps do) without a libm call; exact for |x| < 2^23,
// and every float at least that large is already an integer (NaN and infinities pass through).
// Needs IEEE float arithmetic (no -ffast-math, which would fold the two additions away).
template <class F>
[[gnu::always_inline]] inline F round_even(const F& x) {
  const auto small = (x < kTwo23) & (x > -kTwo23);
  const F rounded = x >= 0.0f ? (x + kTwo23) - kTwo23 : (x - kTwo23) + kTwo23;
  return small ? rounded : x;
}

template <class F>
[[gnu::always_inline]] inline F floor_fast(const F& x) {
  const auto small = (x < kTwo23) & (x > -kTwo23);
  const F in_range = small ? x : 0.0f;  // converted to integers: only values that fit
  const F truncated = convert<F>(convert<IntOf<F>>(in_range));
  const F floored = truncated > in_range ? truncated - 1.0f : truncated;
  return small ? floored : x;
}

// x - floor(x), exact in binary floating point; 1.0 for a tiny negative x, as in llvmpipe.
template <class F>
[[gnu::always_inline]] inline F fract(const F& x) {
  return x - floor_fast(x);
}

// An index of [0, size) from a float that may be anything (NaN: 0).
template <class F, class I>
[[gnu::always_inline]] inline I clamp_index(const F& i, const I& size) {
  const F top = convert<F>(size - 1);
  const auto inside = (i >= 0.0f) & (i < top);
  const I whole = convert<I>(inside ? i : 0.0f);
  return i >= top ? size - 1 : (inside ? whole : 0);
}

// GL_MIRRORED_REPEAT as llvmpipe does it on the coordinate before scaling (lp_build_coord_mirror):
// |2 (x/2 - round(x/2))| in [0, 1]; NaN gives 0.
template <class F>
[[gnu::always_inline]] inline F mirror(const F& s) {
  const F half = s * 0.5f;
  const F f = half - round_even(half);
  const F m = f + f;
  const F a = m < 0.0f ? -m : m;
  return a >= 0.0f ? a : 0.0f;
}

// GL_NEAREST's texel index: floor(s * size), wrapped (GL 2.1 section 3.8.8). repeat: floor of
// fract(s) * size, which for power-of-two sizes is llvmpipe's floor(s * size) & (size - 1) exactly.
template <class F, class I>
[[gnu::always_inline]] inline I nearest_index(const F& s, const I& size, TextureWrap wrap) {
  const F n = convert<F>(size);
  switch (wrap) {
    case TextureWrap::repeat: return clamp_index(floor_fast(fract(s) * n), size);
    case TextureWrap::clamp_to_edge: return clamp_index(floor_fast(s * n), size);
    case TextureWrap::mirrored_repeat: break;
  }
  return clamp_index(floor_fast(mirror(s) * n), size);
}

template <class I>
struct FixedTaps {
  I i0, i1;
  I weight;  // of i1, in 1/256
};

// GL_LINEAR's two texels around s * size - 0.5 with an 8-bit weight, as llvmpipe's AoS path
// (lp_build_sample_image_linear, lp_build_coord_repeat_npot_linear_int): the coordinate is
// rounded to 8 fractional bits first, then split. repeat takes fract(s) first (exact, and equal
// to llvmpipe's power-of-two masking; at most 2^22, so no overflow); clamp_to_edge clamps s to
// [-1, 2] first (no index changes).
template <class F, class I>
[[gnu::always_inline]] inline FixedTaps<I> fixed_taps(F s, const I& size, TextureWrap wrap) {
  const F n = convert<F>(size);
  const I last = size - 1;
  if (wrap == TextureWrap::repeat) {
    F u = fract(s) * n * 256.0f;
    u = u >= 0.0f ? u : 0.0f;
    const I fixed = convert<I>(round_even(u)) - 128;
    I i0 = fixed >> 8;
    i0 = i0 < 0 ? last : i0;
    i0 = i0 > last ? last : i0;
    return {i0, i0 == last ? 0 : i0 + 1, fixed & 255};
  }
  s = s >= -1.0f ? s : -1.0f;
  s = s > 2.0f ? 2.0f : s;
  const I fixed = convert<I>(round_even(s * (n * 256.0f))) - 128;
  const I i0 = fixed >> 8, weight = fixed & 255;
  const auto below = i0 < 0, beyond = i0 >= last;
  return {below ? 0 : (beyond ? last : i0), below ? 0 : (beyond ? last : i0 + 1), weight};
}

template <class F, class I>
struct FloatTaps {
  I i0, i1;
  F weight;  // of i1
};

// GL_LINEAR's taps in float, as llvmpipe's SoA path (lp_build_sample_wrap_linear).
template <class F, class I>
[[gnu::always_inline]] inline FloatTaps<F, I> float_taps(const F& s, const I& size,
                                                         TextureWrap wrap) {
  const F n = convert<F>(size);
  const I last = size - 1;
  switch (wrap) {
    case TextureWrap::repeat: {
      F u = fract(s) * n - 0.5f;
      u = u >= -0.5f ? u : -0.5f;
      const F f = floor_fast(u);  // in [-1, n - 1]
      const I i0 = ((f < 0.0f) | (f > n - 1.0f)) ? last : convert<I>(f);
      return {i0, i0 == last ? 0 : i0 + 1, u - f};
    }
    case TextureWrap::clamp_to_edge: {
      F u = s * n;
      u = u <= n ? u : n;
      u -= 0.5f;
      u = u < 0.0f ? 0.0f : u;
      const F f = floor_fast(u);
      const I i0 = convert<I>(f);
      return {i0, i0 + 1 < size ? i0 + 1 : last, u - f};
    }
    case TextureWrap::mirrored_repeat: break;
  }
  const F u = mirror(s) * n - 0.5f;
  const F f = floor_fast(u);
  const I i = convert<I>(f);
  return {i < 0 ? 0 : i, i + 1 < size ? i + 1 : last, u - f};
}

// llvmpipe's 8-bit lerp (lp_build_lerp_simple, LP_BLD_LERP_PRESCALED_WEIGHTS, on x86 with SSSE3:
// pmulhrsw): a + round((b - a) w / 256), the rounding half up. One sample's lerps (Rgba8);
// lanes compute it as lerp8_pairs.
inline int lerp8(int a, int b, int w) { return a + ((w * (b - a) + 128) >> 8); }

// lerp8 of two channels at once, each in a 16-bit field of a 32-bit word (bits 0-7 and 16-23),
// w in [0, 255]: a + floor((w (b - a) + 128) / 256) is floor(((256 - w) a + w b + 128) / 256),
// as 256 a is a multiple of 256, and each field's sum is at most 255 * 256 + 128 < 2^16, so no
// carry crosses into the next (sampler_test checks every a, b and w).
template <class U>
[[gnu::always_inline]] inline U lerp8_pairs(const U& a, const U& b, const U& w) {
  return ((a * (256u - w) + b * w + 0x00800080u) >> 8) & 0x00ff00ffu;
}

// An RGBA8 texel, or a filtered one in 8 bits, as channels 0 and 2 (rb) and 1 and 3 (ga) in
// lerp8_pairs' fields.
template <class U>
struct Pairs {
  U rb, ga;
};
template <class U>
[[gnu::always_inline]] inline Pairs<U> pairs_of(const U& word) {
  return {word & 0x00ff00ffu, (word >> 8) & 0x00ff00ffu};
}
template <class U>
[[gnu::always_inline]] inline Pairs<U> lerp8_pairs(const Pairs<U>& a, const Pairs<U>& b,
                                                   const U& w) {
  return {lerp8_pairs(a.rb, b.rb, w), lerp8_pairs(a.ga, b.ga, w)};
}

// One sample's texel in 8 bits a channel: the scalar form, whose per-channel lerp8s GCC puts in
// one SSE register (faster than lerp8_pairs in general registers, the same values).
struct Rgba8 {
  int c[4];
};
[[gnu::always_inline]] inline Rgba8 lerp8_pairs(const Rgba8& a, const Rgba8& b, std::uint32_t w) {
  Rgba8 out;
  for (int k = 0; k < 4; ++k) out.c[k] = lerp8(a.c[k], b.c[k], int(w));
  return out;
}

template <class F>
struct RgbaF {
  F c[4];
};

// Channel c of a texel word (RGBA in memory order: little-endian, red in the low byte) as
// value / 255.
template <class F, class U>
[[gnu::always_inline]] inline F channel_of(const U& word, int c) {
  return convert<F>(convert<IntOf<F>>((word >> (8 * c)) & 255u)) * kInv255;
}
template <class F, class U>
[[gnu::always_inline]] inline RgbaF<F> to_float(const Pairs<U>& v) {
  return {{convert<F>(convert<IntOf<F>>(v.rb & 255u)) * kInv255,
           convert<F>(convert<IntOf<F>>(v.ga & 255u)) * kInv255,
           convert<F>(convert<IntOf<F>>(v.rb >> 16)) * kInv255,
           convert<F>(convert<IntOf<F>>(v.ga >> 16)) * kInv255}};
}

template <class F>
[[gnu::always_inline]] inline RgbaF<F> to_float(const Rgba8& v) {
  return {{float(v.c[0]) * kInv255, float(v.c[1]) * kInv255, float(v.c[2]) * kInv255,
           float(v.c[3]) * kInv255}};
}

// table[index] in each lane: a gather where there is one (GCC makes none of the loop).
template <class F, class I>
[[gnu::always_inline]] inline F table_lookup(const float* table, const I& index) {
  if constexpr (std::is_arithmetic_v<I>) {
    return table[index];
  } else {
#if defined(__AVX512F__)
    if constexpr (sizeof(I) == 64)
      return F(_mm512_mask_i32gather_ps(_mm512_setzero_ps(), 0xffff, __m512i(index), table, 4));
#endif
#if defined(__AVX2__)
    if constexpr (sizeof(I) == 32) return F(_mm256_i32gather_ps(table, __m256i(index), 4));
    if constexpr (sizeof(I) == 16) return F(_mm_i32gather_ps(table, __m128i(index), 4));
#endif
    F out;
    for (int k = 0; k < int(sizeof(I) / 4); ++k) out[k] = table[index[k]];
    return out;
  }
}

// Channel c of a texel word as the light it stands for: value / 255 for a linear texture; for
// an sRGB one its colour channels through the transfer function (srgb8_decoded, the table
// passed in), before any filtering, as GL_SRGB8_ALPHA8 textures are (GL 2.1 section 3.8.15);
// alpha is always linear.
template <ColorEncoding kEncoding, class F, class U>
[[gnu::always_inline]] inline F texel_channel(const U& word, int c, const float* srgb) {
  if constexpr (kEncoding == ColorEncoding::srgb) {
    if (c < 3) return table_lookup<F>(srgb, convert<IntOf<F>>((word >> (8 * c)) & 255u));
  }
  return channel_of<F>(word, c);
}

template <class F>
[[gnu::always_inline]] inline F lerpf(const F& a, const F& b, const F& w) {
  return a + w * (b - a);
}

// The 32-bit RGBA word of a texel of a level's data; may_alias: the level holds bytes.
using TexelWord [[gnu::may_alias]] = std::uint32_t;
[[gnu::always_inline]] inline std::uint32_t texel_word(const std::uint8_t* rgba, std::int32_t i) {
  return reinterpret_cast<const TexelWord*>(rgba)[i];
}

// The texel words rgba[index] of each lane (index signed, in texels), by the gather
// instructions where there are some: GCC makes none of the loop.
template <class U, class I>
[[gnu::always_inline]] inline U gather_words(const std::uint8_t* rgba, const I& index) {
  if constexpr (std::is_arithmetic_v<I>) {
    return texel_word(rgba, index);
  } else {
#if defined(__AVX512F__)
    if constexpr (sizeof(I) == 64)  // masked: GCC 12 warns of the unmasked one's source
      return U(
          _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), 0xffff, __m512i(index), rgba, 4));
#endif
#if defined(__AVX2__)
    if constexpr (sizeof(I) == 32)
      return U(_mm256_i32gather_epi32(reinterpret_cast<const int*>(rgba), __m256i(index), 4));
    if constexpr (sizeof(I) == 16)
      return U(_mm_i32gather_epi32(reinterpret_cast<const int*>(rgba), __m128i(index), 4));
#endif
    U out;
    for (int k = 0; k < int(sizeof(I) / 4); ++k) out[k] = texel_word(rgba, index[k]);
    return out;
  }
}

// One mip level read by every lane: its size and its texels. fetch(i, j): the words of texels
// (i, j), the rows from t = 0 up.
template <class F>
struct OneLevel {
  using I = IntOf<F>;
  using U = UintOf<F>;
  I width, height;
  const std::uint8_t* rgba;
  int row;  // texels a row: the width

  explicit OneLevel(const TextureLevel& level)
      : width(I{} + level.width),
        height(I{} + level.height),
        rgba(level.rgba.data()),
        row(level.width) {}
  // Texel (i, j)'s bytes (one lane).
  [[gnu::always_inline]] const std::uint8_t* texel(int i, int j) const {
    return rgba + (std::size_t(j) * std::size_t(row) + std::size_t(i)) * 4;
  }
  [[gnu::always_inline]] U fetch(const I& i, const I& j) const {
    return gather_words<U>(rgba, j * row + i);
  }
};

// Lane k reads level `level[k]` of a texture (trilinear filtering where the levels of detail
// of a group's pixels straddle a whole number).
template <class F>
struct LaneLevels {
  using I = IntOf<F>;
  using U = UintOf<F>;
  static constexpr int kN = int(sizeof(F) / 4);
  I width, height;
  const std::uint8_t* rgba[kN];
  // Each lane's level from lane 0's, in texels, when every one is a whole number of texels
  // within 2^30 of it (near): then a fetch is one gather of 32-bit indices from rgba[0]. The
  // levels are blocks of their own, usually that near; if not, the gathers take 64-bit addresses.
  I level_offset{};
  bool near = true;

  LaneLevels(const Texture& texture, const I& level) {
    for (int k = 0; k < kN; ++k) {
      const TextureLevel& l = texture.levels[std::size_t(level[k])];
      width[k] = l.width;
      height[k] = l.height;
      rgba[k] = l.rgba.data();
      // Addresses as integers: pointers into two blocks cannot be subtracted.
      const auto bytes = std::int64_t(reinterpret_cast<std::uintptr_t>(rgba[k]) -
                                      reinterpret_cast<std::uintptr_t>(rgba[0]));
      near = near && bytes % 4 == 0 && bytes / 4 < (std::int64_t(1) << 30) &&
             bytes / 4 > -(std::int64_t(1) << 30);
      level_offset[k] = std::int32_t(bytes / 4);
    }
  }
  [[gnu::always_inline]] U fetch(const I& i, const I& j) const {
    const I index = j * width + i;  // of a texel: at least 0, below kMaxTextureTexels
    if (near) return gather_words<U>(rgba[0], index + level_offset);
      // Otherwise the gathers with 64-bit addresses where there are some (GCC makes none of the
      // loop).
#if defined(__AVX2__)
    if constexpr (kN == 16 || kN == 8 || kN == 4) {
      using Offsets = std::uint32_t __attribute__((vector_size(16)));
      using Addresses = std::uint64_t __attribute__((vector_size(32)));
      // Lanes [first, first + 4): the addresses of their texels, gathered.
      auto four = [&](int first) __attribute__((always_inline)) {
        Offsets offset;
        Addresses base;
        for (int k = 0; k < 4; ++k) offset[k] = std::uint32_t(index[first + k]);
        std::memcpy(&base, rgba + first, sizeof base);
        const Addresses at = base + __builtin_convertvector(offset, Addresses) * 4u;
        return _mm256_i64gather_epi32(static_cast<const int*>(nullptr), __m256i(at), 1);
      };
      U out;
      for (int q = 0; q < kN / 4; ++q) {
        const __m128i words = four(4 * q);
        std::memcpy(reinterpret_cast<char*>(&out) + 16 * q, &words, sizeof words);
      }
      return out;
    }
#endif
    U out;
    for (int k = 0; k < kN; ++k) out[k] = texel_word(rgba[k], index[k]);
    return out;
  }
};

// fn(level) for the level each lane reads, as a OneLevel when all lanes read the same one.
template <class F, class Fn>
[[gnu::always_inline]] inline void with_levels(const Texture& texture, const IntOf<F>& level,
                                               Fn&& fn) {
  if constexpr (std::is_arithmetic_v<IntOf<F>>) {
    fn(OneLevel<F>(texture.levels[std::size_t(level)]));
  } else {
    bool same = true;
    for (int k = 1; k < int(sizeof(F) / 4); ++k) same &= level[k] == level[0];
    if (same)
      fn(OneLevel<F>(texture.levels[std::size_t(level[0])]));
    else
      fn(LaneLevels<F>(texture, level));
  }
}

template <class F, class Level>
[[gnu::always_inline]] inline auto nearest8(const Level& level, const SamplerSettings& sampler,
                                            const F& s, const F& t) {
  return pairs_of(level.fetch(nearest_index(s, level.width, sampler.wrap_s),
                              nearest_index(t, level.height, sampler.wrap_t)));
}

// Along s in both rows, then along t, each lerp rounded to 8 bits (lp_build_lerp_2d).
template <class F, class Level>
[[gnu::always_inline]] inline auto bilinear8(const Level& level, const SamplerSettings& sampler,
                                             const F& s, const F& t) {
  using U = UintOf<F>;
  const auto x = fixed_taps(s, level.width, sampler.wrap_s);
  const auto y = fixed_taps(t, level.height, sampler.wrap_t);
  if constexpr (std::is_arithmetic_v<U>) {
    const std::uint8_t* p00 = level.texel(x.i0, y.i0);
    const std::uint8_t* p01 = level.texel(x.i1, y.i0);
    const std::uint8_t* p10 = level.texel(x.i0, y.i1);
    const std::uint8_t* p11 = level.texel(x.i1, y.i1);
    Rgba8 out;
    for (int c = 0; c < 4; ++c)
      out.c[c] = lerp8(lerp8(p00[c], p01[c], x.weight), lerp8(p10[c], p11[c], x.weight), y.weight);
    return out;
  } else {
    const U wx = convert<U>(x.weight), wy = convert<U>(y.weight);
    const Pairs<U> p00 = pairs_of(level.fetch(x.i0, y.i0)), p01 = pairs_of(level.fetch(x.i1, y.i0));
    const Pairs<U> p10 = pairs_of(level.fetch(x.i0, y.i1)), p11 = pairs_of(level.fetch(x.i1, y.i1));
    return lerp8_pairs(lerp8_pairs(p00, p01, wx), lerp8_pairs(p10, p11, wx), wy);
  }
}

// GL_NEAREST in float: the texel's channels as texel_channel gives them.
template <ColorEncoding kEncoding, class F, class Level>
[[gnu::always_inline]] inline RgbaF<F> nearestf(const Level& level, const SamplerSettings& sampler,
                                                const F& s, const F& t, const float* srgb) {
  const auto word = level.fetch(nearest_index(s, level.width, sampler.wrap_s),
                                nearest_index(t, level.height, sampler.wrap_t));
  RgbaF<F> out;
  for (int c = 0; c < 4; ++c) out.c[c] = texel_channel<kEncoding, F>(word, c, srgb);
  return out;
}

template <ColorEncoding kEncoding, class F, class Level>
[[gnu::always_inline]] inline RgbaF<F> bilinearf(const Level& level, const SamplerSettings& sampler,
                                                 const F& s, const F& t, const float* srgb) {
  const auto x = float_taps(s, level.width, sampler.wrap_s);
  const auto y = float_taps(t, level.height, sampler.wrap_t);
  const auto p00 = level.fetch(x.i0, y.i0), p01 = level.fetch(x.i1, y.i0);
  const auto p10 = level.fetch(x.i0, y.i1), p11 = level.fetch(x.i1, y.i1);
  RgbaF<F> out;
  for (int c = 0; c < 4; ++c)
    out.c[c] = lerpf(lerpf(texel_channel<kEncoding, F>(p00, c, srgb),
                           texel_channel<kEncoding, F>(p01, c, srgb), x.weight),
                     lerpf(texel_channel<kEncoding, F>(p10, c, srgb),
                           texel_channel<kEncoding, F>(p11, c, srgb), x.weight),
                     y.weight);
  return out;
}

// fast_log2 of llvmpipe (lp_build_fast_log2): exponent - 1 + mantissa in [1, 2). memcpy, not
// std::bit_cast, which emscripten 3.1.6's libc++ lacks; both compile to a register move.
template <class F>
[[gnu::always_inline]] inline F fast_log2(const F& x) {
  using I = IntOf<F>;
  I bits;
  std::memcpy(&bits, &x, sizeof bits);
  const I exponent = ((bits >> 23) & 0xff) - 128;
  const I mantissa_bits = (bits & 0x7fffff) | 0x3f800000;
  F mantissa;
  std::memcpy(&mantissa, &mantissa_bits, sizeof mantissa);
  return convert<F>(exponent) + mantissa;
}

// level_of_detail's lambda (texture.hpp): w and h the size of level 0.
template <class F>
[[gnu::always_inline]] inline F level_of_detail(float w, float h, const F& ds_dx, const F& dt_dx,
                                                const F& ds_dy, const F& dt_dy) {
  const F sx = ds_dx * w, tx = dt_dx * h, sy = ds_dy * w, ty = dt_dy * h;
  const F rho_x = sx * sx + tx * tx, rho_y = sy * sy + ty * ty;
  return 0.5f * fast_log2(rho_x > rho_y ? rho_x : rho_y);
}

// Trilinear filtering in float (llvmpipe's SoA path): level floor(lod) and the next, blended by
// the fraction; texels decoded as kEncoding says before any filtering.
template <ColorEncoding kEncoding, class F>
[[gnu::always_inline]] inline RgbaF<F> trilinearf(const Texture& texture,
                                                  const SamplerSettings& sampler, const F& s,
                                                  const F& t, const IntOf<F>& level,
                                                  const IntOf<F>& next, const F& fraction,
                                                  const float* srgb) {
  RgbaF<F> v;
  with_levels<F>(
      texture, level, [&](const auto& near) __attribute__((always_inline)) {
        v = bilinearf<kEncoding>(near, sampler, s, t, srgb);
      });
  const auto blends = fraction > 0.0f;
  if (any_lane(blends))
    with_levels<F>(
        texture, next, [&](const auto& far) __attribute__((always_inline)) {
          const RgbaF<F> f = bilinearf<kEncoding>(far, sampler, s, t, srgb);
          for (int c = 0; c < 4; ++c) v.c[c] = blends ? lerpf(v.c[c], f.c[c], fraction) : v.c[c];
        });
  return v;
}

// sample_texture (texture.hpp) in lanes: each lane's RGBA at its (s, t, lod). An sRGB texture
// takes the float path whatever its wraps: its texels are decoded to linear light first, which
// the 8-bit fixed point cannot hold.
template <class F>
[[gnu::always_inline]] inline RgbaF<F> sample(const Texture& texture,
                                              const SamplerSettings& sampler, const F& s,
                                              const F& t, const F& lod) {
  using I = IntOf<F>;
  using U = UintOf<F>;
  const bool srgb = texture.encoding == ColorEncoding::srgb;
  const float* table = srgb ? srgb8_decoded().data() : nullptr;
  const bool fixed_point = !srgb && sampler.wrap_s != TextureWrap::mirrored_repeat &&
                           sampler.wrap_t != TextureWrap::mirrored_repeat;
  const OneLevel<F> base(texture.levels[0]);
  switch (sampler.filter) {
    case TextureFilter::nearest:
      return srgb ? nearestf<ColorEncoding::srgb>(base, sampler, s, t, table)
                  : to_float<F>(nearest8(base, sampler, s, t));
    case TextureFilter::bilinear:
      if (fixed_point) return to_float<F>(bilinear8(base, sampler, s, t));
      return srgb ? bilinearf<ColorEncoding::srgb>(base, sampler, s, t, table)
                  : bilinearf<ColorEncoding::linear>(base, sampler, s, t, table);
    case TextureFilter::trilinear: break;
  }
  // lp_build_lod_selector (lp_build_ifloor_fract) and lp_build_linear_mip_levels: level
  // floor(lod) and the next, blended by the fraction; below level 0 or from the last level on,
  // that level alone. lod <= 0 (or NaN) is magnification, which is GL_LINEAR on level 0 as well.
  const int last = int(texture.levels.size()) - 1;
  const auto positive = lod > 0.0f;
  const auto between = positive & (lod < float(last));
  const F whole = floor_fast(between ? lod : 0.0f);
  const I level = (positive & (lod >= float(last))) ? I{} + last : convert<I>(whole);
  const F fraction = between ? lod - whole : 0.0f;
  // The next level where a lane blends; the same level where it does not (it may be the last).
  const I next = level < last ? level + 1 : level;
  if (fixed_point) {
    // lp_build_sample_mipmap (AoS): the fraction truncated to 8 bits; the second level is read
    // only when that weight is not 0 (a weight of 0 leaves a lane's value as it is).
    std::conditional_t<std::is_arithmetic_v<U>, Rgba8, Pairs<U>> v;
    with_levels<F>(
        texture, level, [&](const auto& near) __attribute__((always_inline)) {
          v = bilinear8(near, sampler, s, t);
        });
    const I weight = convert<I>(fraction * 256.0f);
    if (any_lane(weight > 0))
      with_levels<F>(
          texture, next, [&](const auto& far) __attribute__((always_inline)) {
            v = lerp8_pairs(v, bilinear8(far, sampler, s, t), convert<U>(weight));
          });
    return to_float<F>(v);
  }
  return srgb
             ? trilinearf<ColorEncoding::srgb>(texture, sampler, s, t, level, next, fraction, table)
             : trilinearf<ColorEncoding::linear>(texture, sampler, s, t, level, next, fraction,
                                                 table);
}

}  // namespace phong::simd::PHONG_SIMD_TARGET::sampling

namespace phong {

inline float level_of_detail(const Texture& texture, float ds_dx, float dt_dx, float ds_dy,
                             float dt_dy) {
  assert(!texture.levels.empty());
  return simd::PHONG_SIMD_TARGET::sampling::level_of_detail(
      float(texture.levels[0].width), float(texture.levels[0].height), ds_dx, dt_dx, ds_dy, dt_dy);
}

inline Texel sample_texture(const Texture& texture, const SamplerSettings& sampler, float s,
                            float t, float lod) {
  assert(!texture.levels.empty());
  const auto v = simd::PHONG_SIMD_TARGET::sampling::sample(texture, sampler, s, t, lod);
  return {{v.c[0], v.c[1], v.c[2]}, v.c[3]};
}

}  // namespace phong
