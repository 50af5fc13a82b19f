// libFuzzer target: the texture decoders (PNG through libpng, JPEG through libjpeg-turbo) and
// the mip chain built from what they decode, from bytes, as decode_texture takes them.
#include "phong/texture/texture.hpp"
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  auto r = decode_texture(std::span(data, size), "input");
  if (!r) {
    fuzz::check_error(r.error(), "input: ");
    return 0;
  }
  const Texture& t = r.value();
  fuzz::require(t.source_channels >= 1 && t.source_channels <= 4, "source channels are 1 to 4");
  fuzz::require(!t.levels.empty(), "a texture has a level");
  const TextureLevel& base = t.levels[0];
  fuzz::require(base.width >= 1 && base.height >= 1 && base.width <= kMaxTextureSide &&
                    base.height <= kMaxTextureSide &&
                    std::uint64_t(base.width) * std::uint64_t(base.height) <= kMaxTextureTexels,
                "level 0 is within the texture limits");
  fuzz::require(t.levels.size() == std::size_t(mip_level_count(base.width, base.height)),
                "the mip chain is complete");
  for (std::size_t i = 0; i < t.levels.size(); ++i) {
    const TextureLevel& l = t.levels[i];
    fuzz::require(l.rgba.size() == std::size_t(l.width) * std::size_t(l.height) * 4,
                  "a level holds width x height RGBA texels");
    if (i > 0)
      fuzz::require(l.width == std::max(1, t.levels[i - 1].width / 2) &&
                        l.height == std::max(1, t.levels[i - 1].height / 2),
                    "each level halves the one above");
  }
  fuzz::require(t.levels.back().width == 1 && t.levels.back().height == 1, "the chain ends at 1x1");
  if (!t.has_alpha())
    for (std::size_t i = 3; i < base.rgba.size(); i += 4)
      fuzz::require(base.rgba[i] == 255, "a file without alpha decodes opaque");
  // The sampler on what was decoded, at a few places and levels.
  const SamplerSettings settings[] = {
      {.filter = TextureFilter::trilinear},
      {.wrap_s = TextureWrap::mirrored_repeat, .filter = TextureFilter::bilinear}};
  for (const SamplerSettings& s : settings)
    for (float lod : {-1.0f, 0.5f, 3.25f, 40.0f}) {
      const Texel texel = sample_texture(t, s, 0.3f, -1.7f, lod);
      fuzz::require(
          texel.color.r >= 0 && texel.color.r <= 1 && texel.alpha >= 0 && texel.alpha <= 1,
          "a texel is in [0, 1]");
    }
  return 0;
}
