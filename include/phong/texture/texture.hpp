// Textures: RGBA8 mip chains and the sampler that filters them as OpenGL does (GL 2.1 section
// 3.8.8), with the arithmetic of Mesa's llvmpipe (docs/textures.md). Texture coordinates (s, t):
// 0..1 spans the image once, t = 0 is its bottom row. A linear texture's texels are used as
// stored (value / 255); an sRGB one's colour channels are decoded to linear light first.
// The level of detail lambda is log2 of texels per pixel: <= 0 magnifies, 1 halves.
#pragma once

#include "phong/math/srgb.hpp"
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
  // srgb: the RGB values are sRGB-encoded (glTF's colour textures); the sampler decodes them to
  // linear light before filtering, and the mip chain averages light, not encoded values.
  ColorEncoding encoding = ColorEncoding::linear;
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

// The same picture with its RGB values read as `encoding` says: level 0 as it is, the mip chain
// built again (for srgb, averaging in linear light). A texture already so encoded is returned as
// it is.
Texture with_encoding(const Texture& texture, ColorEncoding encoding);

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

  // encoding: how the picture's RGB values are read (with_encoding); a file read both ways is
  // decoded once.
  Result<std::shared_ptr<const Texture>> load(const std::filesystem::path& path,
                                              ColorEncoding encoding = ColorEncoding::linear);
  // An image a model file holds (a .glb's buffer view, a data: URI), decoded once under name.
  Result<std::shared_ptr<const Texture>> load_embedded(
      const std::string& name, std::span<const std::uint8_t> bytes,
      ColorEncoding encoding = ColorEncoding::linear);
  std::size_t size() const;  // entries made so far: a file's linear and sRGB readings count apart

 private:
  using Entry = Result<std::shared_ptr<const Texture>>;
  // The entry under key, made by make() the first time (the mutex held).
  Entry linear_entry(const std::string& key, const std::function<Entry()>& make);
  Entry encoded_entry(const std::string& key, ColorEncoding encoding,
                      const std::function<Entry()>& make);

  Source source_;
  mutable std::mutex mutex_;
  std::map<std::string, Result<std::shared_ptr<const Texture>>> entries_;
};

// The inline sampler: sample_lanes.hpp, its arithmetic written once over lanes and scalars. Two
// arithmetics, as llvmpipe has two: when both wraps are repeat or clamp_to_edge, RGBA8 textures
// take its AoS path (lp_bld_sample_aos.c), which filters in 8.8 fixed point; mirrored repeat
// takes its SoA path (lp_bld_sample_soa.c), in float.
namespace texture_detail {

inline const std::uint8_t* texel_at(const TextureLevel& level, int i, int j) {
  return level.rgba.data() + (std::size_t(j) * std::size_t(level.width) + std::size_t(i)) * 4;
}

}  // namespace texture_detail

}  // namespace phong

#include "phong/texture/sample_lanes.hpp"  // the definitions of the inline sampler
