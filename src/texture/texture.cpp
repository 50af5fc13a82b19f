// The mip chain: each level an area-weighted box filter of the one above it.
#include "phong/texture/texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace phong {

namespace {

// The source texels a destination texel covers along one axis, and their shares of it.
struct Taps {
  int first = 0, count = 0;
  double weight[4] = {};
};

// Destination texel i of a side halved from `from` to `to` covers [i, i + 1) * from / to: for an
// even side two texels at 1/2 each, for an odd one up to four with their overlaps (a 3-texel
// side halves to one texel of the three at 1/3 each).
std::vector<Taps> box_taps(int from, int to) {
  std::vector<Taps> taps(static_cast<std::size_t>(to));
  const double ratio = double(from) / double(to);
  for (int i = 0; i < to; ++i) {
    const double lo = i * ratio, hi = (i + 1) * ratio;
    Taps& t = taps[std::size_t(i)];
    t.first = int(std::floor(lo));
    for (int k = t.first; k < from && k < hi && t.count < 4; ++k) {
      const double overlap = std::min(hi, double(k + 1)) - std::max(lo, double(k));
      if (overlap > 0) t.weight[t.count] = overlap / ratio;
      ++t.count;
    }
  }
  return taps;
}

// What the box filter averages: the stored values of a linear texture; for an sRGB one the
// light its colour channels stand for, encoded again after (alpha is linear in both).
struct ChannelLight {
  const std::array<float, 256>* decoded = nullptr;  // srgb8_decoded() for an sRGB texture

  double of(std::uint8_t value, int c) const {
    return decoded && c < 3 ? double((*decoded)[value]) : double(value);
  }
  std::uint8_t level(double sum, int c) const {
    if (decoded && c < 3) return srgb8_of_linear(float(sum));
    // The weights sum to 1 up to rounding: the result stays in [0, 255].
    return std::uint8_t(std::clamp(std::lround(sum), 0L, 255L));
  }
};

TextureLevel halve(const TextureLevel& from, const ChannelLight& light) {
  TextureLevel to;
  to.width = std::max(1, from.width / 2);
  to.height = std::max(1, from.height / 2);
  to.rgba.resize(std::size_t(to.width) * std::size_t(to.height) * 4);
  if (!light.decoded && from.width % 2 == 0 && from.height % 2 == 0) {
    // The mean of four, rounded half up: exact in integers.
    for (int j = 0; j < to.height; ++j)
      for (int i = 0; i < to.width; ++i) {
        const std::uint8_t* a = texture_detail::texel_at(from, 2 * i, 2 * j);
        const std::uint8_t* b = texture_detail::texel_at(from, 2 * i, 2 * j + 1);
        std::uint8_t* out = to.rgba.data() + (std::size_t(j) * to.width + i) * 4;
        for (int c = 0; c < 4; ++c)
          out[c] = std::uint8_t((a[c] + a[c + 4] + b[c] + b[c + 4] + 2) / 4);
      }
    return to;
  }
  const std::vector<Taps> xs = box_taps(from.width, to.width);
  const std::vector<Taps> ys = box_taps(from.height, to.height);
  for (int j = 0; j < to.height; ++j)
    for (int i = 0; i < to.width; ++i) {
      const Taps& x = xs[std::size_t(i)];
      const Taps& y = ys[std::size_t(j)];
      double sum[4] = {};
      for (int b = 0; b < y.count; ++b)
        for (int a = 0; a < x.count; ++a) {
          const std::uint8_t* p = texture_detail::texel_at(from, x.first + a, y.first + b);
          const double w = x.weight[a] * y.weight[b];
          for (int c = 0; c < 4; ++c) sum[c] += w * light.of(p[c], c);
        }
      std::uint8_t* out = to.rgba.data() + (std::size_t(j) * to.width + i) * 4;
      for (int c = 0; c < 4; ++c) out[c] = light.level(sum[c], c);
    }
  return to;
}

// Levels 1 on from level 0, as the texture's encoding says.
void build_mip_chain(Texture& texture) {
  const ChannelLight light{texture.encoding == ColorEncoding::srgb ? &srgb8_decoded() : nullptr};
  texture.levels.resize(1);
  while (texture.levels.back().width > 1 || texture.levels.back().height > 1)
    texture.levels.push_back(halve(texture.levels.back(), light));
}

}  // namespace

std::optional<std::string> texture_size_problem(std::uint64_t width, std::uint64_t height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0) return size + " has no texels";
  if (width > std::uint64_t(kMaxTextureSide) || height > std::uint64_t(kMaxTextureSide))
    return size + " is over the texture limit of " + std::to_string(kMaxTextureSide) + " a side";
  if (width * height > kMaxTextureTexels)
    return size + " is over the texture limit of " + std::to_string(kMaxTextureTexels) + " texels";
  return std::nullopt;
}

int mip_level_count(int width, int height) {
  int side = std::max(width, height), levels = 1;
  while (side > 1) side /= 2, ++levels;
  return levels;
}

Texture make_texture(int width, int height, std::vector<std::uint8_t>&& rgba_top_first,
                     int source_channels) {
  assert(width >= 1 && height >= 1 &&
         !texture_size_problem(std::uint64_t(width), std::uint64_t(height)));
  assert(rgba_top_first.size() == std::size_t(width) * std::size_t(height) * 4);
  assert(source_channels >= 1 && source_channels <= 4);
  Texture texture;
  texture.source_channels = source_channels;
  texture.levels.reserve(std::size_t(mip_level_count(width, height)));
  TextureLevel base;
  base.width = width;
  base.height = height;
  base.rgba = std::move(rgba_top_first);
  const std::size_t row = std::size_t(width) * 4;
  for (int j = 0, k = height - 1; j < k; ++j, --k)
    std::swap_ranges(base.rgba.begin() + std::ptrdiff_t(std::size_t(j) * row),
                     base.rgba.begin() + std::ptrdiff_t(std::size_t(j + 1) * row),
                     base.rgba.begin() + std::ptrdiff_t(std::size_t(k) * row));
  texture.levels.push_back(std::move(base));
  build_mip_chain(texture);
  return texture;
}

Texture make_texture(int width, int height, std::span<const std::uint8_t> rgba_top_first,
                     int source_channels) {
  return make_texture(width, height,
                      std::vector<std::uint8_t>(rgba_top_first.begin(), rgba_top_first.end()),
                      source_channels);
}

Texture with_encoding(const Texture& texture, ColorEncoding encoding) {
  if (texture.encoding == encoding) return texture;
  Texture out;
  out.source_channels = texture.source_channels;
  out.encoding = encoding;
  out.levels.reserve(texture.levels.size());
  out.levels.push_back(texture.levels.front());
  build_mip_chain(out);
  return out;
}

}  // namespace phong
