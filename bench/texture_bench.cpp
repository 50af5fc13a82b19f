// The texture sampler per sample (docs/textures.md): a 1024x1024 noise texture read along a
// tilted row of pixels, as a renderer reads it, for each filter and for the fixed-point (repeat)
// and float (mirrored) arithmetic; magnified (0.7 texels a pixel) and, for trilinear, minified
// (2.1, two levels blended).
#include "phong/texture/texture.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {

const phong::Texture& noise() {
  static const phong::Texture texture = [] {
    std::mt19937 random(1);
    std::vector<std::uint8_t> rgba(1024 * 1024 * 4);
    for (auto& v : rgba) v = std::uint8_t(random() & 0xff);
    return phong::make_texture(1024, 1024, rgba);
  }();
  return texture;
}

void sample(benchmark::State& state, phong::TextureFilter filter, phong::TextureWrap wrap,
            float minification = 1) {
  const phong::Texture& texture = noise();
  const phong::SamplerSettings sampler{.wrap_s = wrap, .wrap_t = wrap, .filter = filter};
  constexpr int kRow = 1920;
  const float ds = 0.7f * minification / 1024, dt = 0.2f * minification / 1024;
  const float lod = phong::level_of_detail(texture, ds, dt, -dt, ds);
  for (auto _ : state) {
    float sum = 0;
    for (int x = 0; x < kRow; ++x) {
      const phong::Texel texel =
          phong::sample_texture(texture, sampler, 0.1f + float(x) * ds, 0.2f + float(x) * dt, lod);
      sum += texel.color.r + texel.alpha;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kRow);
}

using phong::TextureFilter, phong::TextureWrap;
BENCHMARK_CAPTURE(sample, nearest_repeat, TextureFilter::nearest, TextureWrap::repeat);
BENCHMARK_CAPTURE(sample, bilinear_repeat, TextureFilter::bilinear, TextureWrap::repeat);
BENCHMARK_CAPTURE(sample, trilinear_repeat, TextureFilter::trilinear, TextureWrap::repeat);
BENCHMARK_CAPTURE(sample, trilinear_repeat_minified, TextureFilter::trilinear, TextureWrap::repeat,
                  3.0f);
BENCHMARK_CAPTURE(sample, bilinear_mirrored, TextureFilter::bilinear, TextureWrap::mirrored_repeat);
BENCHMARK_CAPTURE(sample, trilinear_mirrored, TextureFilter::trilinear,
                  TextureWrap::mirrored_repeat);
BENCHMARK_CAPTURE(sample, trilinear_mirrored_minified, TextureFilter::trilinear,
                  TextureWrap::mirrored_repeat, 3.0f);

}  // namespace

BENCHMARK_MAIN();
