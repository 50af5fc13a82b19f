// Textures: RGBA8 mip chains and the sampler that filters them as OpenGL does (GL 2.1 section
// 3.8.8), with the arithmetic of Mesa's llvmpipe (docs/textures.md). Texture coordinates (s, t):
// 0..1 spans the image once, t = 0 is its bottom row. Texels are used as stored (value / 255).
// The level of detail lambda is log2 of texels per pixel: <= 0 magnifies, 1 halves.
#pragma once

#include "phong/math/vec.hpp"
#include "phong/result.hpp"

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phong {

enum class TextureWrap { repeat, clamp_to_edge, mirrored_repeat };  // GL_REPEAT, ...EDGE, GL 1.4's
// nearest: GL_NEAREST for min and mag; bilinear: GL_LINEAR for min and mag (level 0 only);
// trilinear: min GL_LINEAR_MIPMAP_LINEAR, mag GL_LINEAR.
enum class TextureFilter { nearest, bilinear, trilinear };

struct SamplerSettings {
  TextureWrap wrap_s = TextureWrap::repeat, wrap_t = TextureWrap::repeat;
  TextureFilter filter = TextureFilter::trilinear;
};

// One mip level: RGBA, 8 bits a channel, rows from t = 0 (the bottom of the picture) upwards,
// as OpenGL's glTexImage2D takes them.
struct TextureLevel {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

struct Texture {
  std::vector<TextureLevel> levels;  // [0] full size, then halved (floor, at least 1) down to 1x1
  int source_channels = 4;           // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA (what the file had)
  bool has_alpha() const { return source_channels == 2 || source_channels == 4; }
};

struct Texel {
  Color color;
  float alpha = 1;
};

// Documented limits (docs/textures.md), checked from a file's header before it is decoded.
inline constexpr int kMaxTextureSide = 16384;
inline constexpr std::uint64_t kMaxTextureTexels = 1ull << 26;
inline constexpr std::uint64_t kMaxTextureFileBytes = 256ull << 20;

// Why a texture of this size cannot be made ("20000x20000 is over the texture limit of 16384 a
// side"), or nothing: the check the decoders make from a file's header, for callers of
// make_texture with sizes from elsewhere (the browser).
std::optional<std::string> texture_size_problem(std::uint64_t width, std::uint64_t height);

// The levels a complete mip chain of this size has: floor(log2(max side)) + 1.
int mip_level_count(int width, int height);

// From RGBA8 rows, TOP row first (as image files and the browser give them): flips to t-up order
// and builds the mip chain (a box filter: docs/textures.md). width and height within the limits
// (texture_size_problem), rgba_top_first.size() == 4 * width * height.
Texture make_texture(int width, int height, std::span<const std::uint8_t> rgba_top_first,
                     int source_channels = 4);
// The same, flipping the rows in place: no copy of level 0 (the decoders hand theirs over).
Texture make_texture(int width, int height, std::vector<std::uint8_t>&& rgba_top_first,
                     int source_channels = 4);

// Lambda from the derivatives of (s, t) across a 2x2 pixel quad (quads at even columns and rows
// of a top-down image, as phong's), in texture-coordinate units per pixel: d/dx from the quad's
// upper-left pixel to the one on its right, d/dy from it to the one below; all four pixels of the
// quad use the quad's lambda. As llvmpipe computes it by default (Mesa 22.3,
// gallivm/lp_bld_sample.c lp_build_rho and lp_build_lod_selector, with GALLIVM_PERF unset: no rho
// approximation, no brilinear): rho^2 = the larger of (w ds/dx)^2 + (h dt/dx)^2 and the same in
// y, lambda = 0.5 * fast_log2(rho^2), where fast_log2 (lp_bld_arit.c lp_build_fast_log2) is the
// float's exponent - 1 plus its mantissa in [1, 2): a piecewise-linear log2, exact at powers of
// two.
inline float level_of_detail(const Texture& texture, float ds_dx, float dt_dx, float ds_dy,
                             float dt_dy);

// The filtered texel at (s, t) at level of detail lod (lod <= 0: magnification). Bilinear and
// nearest read level 0 only; trilinear blends levels floor(lod) and floor(lod) + 1, clamped to
// the chain. Any float is accepted (NaN and infinities give some texel of the texture).
inline Texel sample_texture(const Texture& texture, const SamplerSettings& sampler, float s,
                            float t, float lod);

// Files: PNG (grey, grey+alpha, RGB, RGBA, palette, tRNS, 1 to 16 bits; 16-bit rounded to 8 as a
// GL_RGBA8 texture stores it; gAMA, sRGB and iCCP ignored, as GL ignores them) or JPEG (grey or
// colour; CMYK refused), told apart by the signature, not the extension. Sizes over the limits
// are refused from the header. Errors name the file: "SpiderTex.jpg: not a PNG or JPEG file".
Result<Texture> load_texture(const std::filesystem::path& path);
Result<Texture> decode_texture(std::span<const std::uint8_t> bytes, const std::string& name);

// Decoded once per file, shared between materials (a model's 30 materials naming one JPEG decode
// it once; a file that fails gives its error each time without being read again). Keyed by the
// weakly_canonical path. Thread-safe: one load at a time.
class TextureCache {
 public:
  // Where the images come from instead of files: the browser page has the images dropped with a
  // model (and reads no files), which a map finds by its file name. Its answer for a path, the
  // texture or the reason there is none, is the cache's.
  using Source =
      std::function<Result<std::shared_ptr<const Texture>>(const std::filesystem::path&)>;
  TextureCache() = default;
  explicit TextureCache(Source source) : source_(std::move(source)) {}

  Result<std::shared_ptr<const Texture>> load(const std::filesystem::path& path);
  std::size_t size() const;  // files loaded or refused so far

 private:
  Source source_;
  mutable std::mutex mutex_;
  std::map<std::string, Result<std::shared_ptr<const Texture>>> entries_;
};

// The inline sampler. Two arithmetics, as llvmpipe has two: when both wraps are repeat or
// clamp_to_edge, RGBA8 textures take its AoS path (lp_bld_sample_aos.c), which filters in 8.8
// fixed point; mirrored repeat takes its SoA path (lp_bld_sample_soa.c), in float.
namespace texture_detail {

inline constexpr float kInv255 = 1.0f / 255.0f;

// Round half to even (what cvtps2dq and roundps do) without a libm call; exact for |x| < 2^23,
// and every float at least that large is already an integer. Needs IEEE float arithmetic (no
// -ffast-math, which would fold the two additions away).
inline float round_even(float x) {
  constexpr float kTwo23 = 8388608.0f;
  if (!(x < kTwo23 && x > -kTwo23)) return x;
  return x >= 0 ? (x + kTwo23) - kTwo23 : (x - kTwo23) + kTwo23;
}

inline float floor_fast(float x) {
  constexpr float kTwo23 = 8388608.0f;
  if (!(x < kTwo23 && x > -kTwo23)) return x;
  const float truncated = float(static_cast<std::int32_t>(x));
  return truncated > x ? truncated - 1 : truncated;
}

// x - floor(x), exact in binary floating point; 1.0 for a tiny negative x, as in llvmpipe.
inline float fract(float x) { return x - floor_fast(x); }

// An index of [0, size) from a float that may be anything.
inline int clamp_index(float i, int size) {
  if (!(i >= 0)) return 0;
  if (i >= float(size - 1)) return size - 1;
  return static_cast<int>(i);
}

// GL_MIRRORED_REPEAT as llvmpipe does it on the coordinate before scaling (lp_build_coord_mirror):
// |2 (x/2 - round(x/2))| in [0, 1]; NaN gives 0.
inline float mirror(float s) {
  const float half = s * 0.5f;
  const float f = half - round_even(half);
  const float m = f + f;
  const float a = m < 0 ? -m : m;
  return a >= 0 ? a : 0.0f;
}

// GL_NEAREST's texel index: floor(s * size), wrapped (GL 2.1 section 3.8.8). repeat: floor of
// fract(s) * size, which for power-of-two sizes is llvmpipe's floor(s * size) & (size - 1) exactly.
inline int nearest_index(float s, int size, TextureWrap wrap) {
  const float n = float(size);
  switch (wrap) {
    case TextureWrap::repeat: return clamp_index(floor_fast(fract(s) * n), size);
    case TextureWrap::clamp_to_edge: return clamp_index(floor_fast(s * n), size);
    case TextureWrap::mirrored_repeat: break;
  }
  return clamp_index(floor_fast(mirror(s) * n), size);
}

struct FixedTaps {
  int i0, i1;
  int weight;  // of i1, in 1/256
};

// GL_LINEAR's two texels around s * size - 0.5 with an 8-bit weight, as llvmpipe's AoS path
// (lp_build_sample_image_linear, lp_build_coord_repeat_npot_linear_int): the coordinate is
// rounded to 8 fractional bits first, then split. repeat takes fract(s) first (exact, and equal
// to llvmpipe's power-of-two masking); clamp_to_edge clamps s to [-1, 2] first (no index changes).
inline FixedTaps fixed_taps(float s, int size, TextureWrap wrap) {
  const float n = float(size);
  if (wrap == TextureWrap::repeat) {
    float u = fract(s) * n * 256.0f;
    if (!(u >= 0)) u = 0;
    const int fixed = static_cast<int>(round_even(u)) - 128;
    int i0 = fixed >> 8;
    if (i0 < 0) i0 = size - 1;
    if (i0 > size - 1) i0 = size - 1;
    return {i0, i0 == size - 1 ? 0 : i0 + 1, fixed & 255};
  }
  if (!(s >= -1.0f)) s = -1.0f;
  if (s > 2.0f) s = 2.0f;
  const int fixed = static_cast<int>(round_even(s * (n * 256.0f))) - 128;
  const int i0 = fixed >> 8, weight = fixed & 255;
  if (i0 < 0) return {0, 0, weight};
  if (i0 >= size - 1) return {size - 1, size - 1, weight};
  return {i0, i0 + 1, weight};
}

struct FloatTaps {
  int i0, i1;
  float weight;  // of i1
};

// GL_LINEAR's taps in float, as llvmpipe's SoA path (lp_build_sample_wrap_linear).
inline FloatTaps float_taps(float s, int size, TextureWrap wrap) {
  const float n = float(size);
  switch (wrap) {
    case TextureWrap::repeat: {
      float u = fract(s) * n - 0.5f;
      if (!(u >= -0.5f)) u = -0.5f;
      const float f = floor_fast(u);
      int i0 = f < 0 ? size - 1 : (f > n - 1 ? size - 1 : static_cast<int>(f));
      return {i0, i0 == size - 1 ? 0 : i0 + 1, u - f};
    }
    case TextureWrap::clamp_to_edge: {
      float u = s * n;
      if (!(u <= n)) u = n;
      u -= 0.5f;
      if (u < 0) u = 0;
      const float f = floor_fast(u);
      const int i0 = static_cast<int>(f);
      return {i0, i0 + 1 < size ? i0 + 1 : size - 1, u - f};
    }
    case TextureWrap::mirrored_repeat: break;
  }
  const float u = mirror(s) * n - 0.5f;
  const float f = floor_fast(u);
  const int i = static_cast<int>(f);
  return {i < 0 ? 0 : i, i + 1 < size ? i + 1 : size - 1, u - f};
}

inline const std::uint8_t* texel_at(const TextureLevel& level, int i, int j) {
  return level.rgba.data() + (std::size_t(j) * std::size_t(level.width) + std::size_t(i)) * 4;
}

// llvmpipe's 8-bit lerp (lp_build_lerp_simple, LP_BLD_LERP_PRESCALED_WEIGHTS, on x86 with SSSE3:
// pmulhrsw): a + round((b - a) w / 256), the rounding half up.
inline int lerp8(int a, int b, int w) { return a + ((w * (b - a) + 128) >> 8); }

struct Rgba8 {
  int c[4];
};
struct RgbaF {
  float c[4];
};

inline Rgba8 fetch8(const TextureLevel& level, int i, int j) {
  const std::uint8_t* p = texel_at(level, i, j);
  return {{p[0], p[1], p[2], p[3]}};
}

inline Rgba8 nearest8(const TextureLevel& level, const SamplerSettings& sampler, float s, float t) {
  return fetch8(level, nearest_index(s, level.width, sampler.wrap_s),
                nearest_index(t, level.height, sampler.wrap_t));
}

// Along s in both rows, then along t, each lerp rounded to 8 bits (lp_build_lerp_2d).
inline Rgba8 bilinear8(const TextureLevel& level, const SamplerSettings& sampler, float s,
                       float t) {
  const FixedTaps x = fixed_taps(s, level.width, sampler.wrap_s);
  const FixedTaps y = fixed_taps(t, level.height, sampler.wrap_t);
  const std::uint8_t* p00 = texel_at(level, x.i0, y.i0);
  const std::uint8_t* p01 = texel_at(level, x.i1, y.i0);
  const std::uint8_t* p10 = texel_at(level, x.i0, y.i1);
  const std::uint8_t* p11 = texel_at(level, x.i1, y.i1);
  Rgba8 out;
  for (int c = 0; c < 4; ++c)
    out.c[c] = lerp8(lerp8(p00[c], p01[c], x.weight), lerp8(p10[c], p11[c], x.weight), y.weight);
  return out;
}

inline RgbaF to_float(const Rgba8& v) {
  return {{float(v.c[0]) * kInv255, float(v.c[1]) * kInv255, float(v.c[2]) * kInv255,
           float(v.c[3]) * kInv255}};
}

inline float lerpf(float a, float b, float w) { return a + w * (b - a); }

inline RgbaF bilinearf(const TextureLevel& level, const SamplerSettings& sampler, float s,
                       float t) {
  const FloatTaps x = float_taps(s, level.width, sampler.wrap_s);
  const FloatTaps y = float_taps(t, level.height, sampler.wrap_t);
  const RgbaF p00 = to_float(fetch8(level, x.i0, y.i0)), p01 = to_float(fetch8(level, x.i1, y.i0));
  const RgbaF p10 = to_float(fetch8(level, x.i0, y.i1)), p11 = to_float(fetch8(level, x.i1, y.i1));
  RgbaF out;
  for (int c = 0; c < 4; ++c)
    out.c[c] =
        lerpf(lerpf(p00.c[c], p01.c[c], x.weight), lerpf(p10.c[c], p11.c[c], x.weight), y.weight);
  return out;
}

inline Texel to_texel(const RgbaF& v) { return {{v.c[0], v.c[1], v.c[2]}, v.c[3]}; }
inline Texel to_texel(const Rgba8& v) { return to_texel(to_float(v)); }

// fast_log2 of llvmpipe (lp_build_fast_log2): exponent - 1 + mantissa in [1, 2). memcpy, not
// std::bit_cast, which emscripten 3.1.6's libc++ lacks; both compile to a register move.
inline float fast_log2(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int exponent = static_cast<int>((bits >> 23) & 0xffu) - 128;
  const std::uint32_t mantissa_bits = (bits & 0x7fffffu) | 0x3f800000u;
  float mantissa;
  std::memcpy(&mantissa, &mantissa_bits, sizeof mantissa);
  return float(exponent) + mantissa;
}

}  // namespace texture_detail

inline float level_of_detail(const Texture& texture, float ds_dx, float dt_dx, float ds_dy,
                             float dt_dy) {
  assert(!texture.levels.empty());
  const float w = float(texture.levels[0].width), h = float(texture.levels[0].height);
  const float sx = ds_dx * w, tx = dt_dx * h, sy = ds_dy * w, ty = dt_dy * h;
  const float rho_x = sx * sx + tx * tx, rho_y = sy * sy + ty * ty;
  return 0.5f * texture_detail::fast_log2(rho_x > rho_y ? rho_x : rho_y);
}

inline Texel sample_texture(const Texture& texture, const SamplerSettings& sampler, float s,
                            float t, float lod) {
  using namespace texture_detail;
  assert(!texture.levels.empty());
  const bool fixed_point = sampler.wrap_s != TextureWrap::mirrored_repeat &&
                           sampler.wrap_t != TextureWrap::mirrored_repeat;
  const TextureLevel& base = texture.levels[0];
  switch (sampler.filter) {
    case TextureFilter::nearest: return to_texel(nearest8(base, sampler, s, t));
    case TextureFilter::bilinear:
      return fixed_point ? to_texel(bilinear8(base, sampler, s, t))
                         : to_texel(bilinearf(base, sampler, s, t));
    case TextureFilter::trilinear: break;
  }
  // lp_build_lod_selector (lp_build_ifloor_fract) and lp_build_linear_mip_levels: level
  // floor(lod) and the next, blended by the fraction; below level 0 or from the last level on, that
  // level alone. lod <= 0 is magnification, which is GL_LINEAR on level 0 as well.
  const int last = int(texture.levels.size()) - 1;
  int level = 0;
  float fraction = 0;
  if (lod > 0) {
    if (lod >= float(last)) {
      level = last;
    } else {
      const float whole = floor_fast(lod);
      level = static_cast<int>(whole);
      fraction = lod - whole;
    }
  }
  const TextureLevel& near = texture.levels[std::size_t(level)];
  if (fixed_point) {
    // lp_build_sample_mipmap (AoS): the fraction truncated to 8 bits; the second level is read
    // only when that weight is not 0.
    Rgba8 v = bilinear8(near, sampler, s, t);
    const int weight = static_cast<int>(fraction * 256.0f);
    if (weight > 0) {
      const Rgba8 far = bilinear8(texture.levels[std::size_t(level) + 1], sampler, s, t);
      for (int c = 0; c < 4; ++c) v.c[c] = lerp8(v.c[c], far.c[c], weight);
    }
    return to_texel(v);
  }
  RgbaF v = bilinearf(near, sampler, s, t);
  if (fraction > 0) {
    const RgbaF far = bilinearf(texture.levels[std::size_t(level) + 1], sampler, s, t);
    for (int c = 0; c < 4; ++c) v.c[c] = lerpf(v.c[c], far.c[c], fraction);
  }
  return to_texel(v);
}

}  // namespace phong
