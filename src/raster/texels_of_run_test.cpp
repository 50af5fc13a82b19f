// The lane kernel texels_of_run against the scalar sampler (scalar_texels_of_run) on every SIMD
// target: random runs of random triangles' planes, every filter and wrap, textures of
// power-of-two, odd and one-texel sizes, magnified and minified, bit for bit.
#include "lane_kernels.hpp"
#include "texturing.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

namespace phong {
namespace {

std::shared_ptr<const Texture> noise_texture(int width, int height, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
  for (auto& v : rgba) v = std::uint8_t(random() & 0xff);
  return std::make_shared<const Texture>(make_texture(width, height, rgba));
}

// Runs of pixels of triangles whose uv changes from 1/10000 to 3 texture widths a pixel, in
// any direction, over a 1/w plane that varies like a steep perspective's.
void expect_lanes_match_scalar(const TextureMap& map, int uv_slot, std::mt19937& random,
                               const std::string& what) {
  testing::TestScene scene = testing::varied_scene();
  const DrawInput input = scene.input();
  raster::DrawContext frame = raster::make_draw_context(input);
  frame.planes.uv = uv_slot;
  constexpr int kPlanes = 7;  // 1/w, then six attribute planes; the uv at slot 3 (planes 4, 5)
  std::uniform_real_distribution<float> unit(-1, 1), exponent(-4, 0.5f);
  std::uniform_int_distribution<int> origin(0, 300), offset(0, 40), length(1, 50);
  for (int run = 0; run < 400; ++run) {
    float planes[2 + 3 * kPlanes];
    planes[0] = float(origin(random)), planes[1] = float(origin(random));
    for (int k = 0; k < 3 * kPlanes; ++k) planes[2 + k] = unit(random);  // unused planes
    const float inv_w = 0.05f + 2 * std::abs(unit(random));
    planes[2] = inv_w * 0.02f * unit(random), planes[3] = inv_w * 0.02f * unit(random);
    planes[4] = inv_w;
    for (int k = 0; k < 2; ++k) {
      float* p = planes + 2 + 3 * (4 + k);
      const float per_pixel = std::exp2(exponent(random) * 3.3f);
      p[0] = inv_w * per_pixel * unit(random), p[1] = inv_w * per_pixel * unit(random);
      p[2] = inv_w * 2 * unit(random);
    }
    const int x = int(planes[0]) + offset(random), y = int(planes[1]) + offset(random);
    const int n = length(random);
    std::vector<float> expected[3], got[3];
    for (int k = 0; k < 3; ++k) expected[k].assign(std::size_t(n), -1), got[k] = expected[k];
    float* const reference[3] = {expected[0].data(), expected[1].data(), expected[2].data()};
    raster::scalar_texels_of_run(frame, map, planes, x, y, n, reference);
    for (SimdTarget target : supported_simd_targets()) {
      // Padded by a sentinel: the kernel writes the run's values and nothing past them.
      for (int k = 0; k < 3; ++k) got[k].assign(std::size_t(n + raster::kMaxLanes), -2);
      float* const out[3] = {got[0].data(), got[1].data(), got[2].data()};
      raster::raster_lanes(target).texels_of_run(map, planes, uv_slot < 0 ? -1 : 1 + uv_slot, x, y,
                                                 n, out);
      for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < n; ++j)
          ASSERT_EQ(
              std::memcmp(&got[k][std::size_t(j)], &expected[k][std::size_t(j)], sizeof(float)), 0)
              << what << ", " << simd_target_name(target) << ", run " << run << " at (" << x << ", "
              << y << ") of " << n << ", pixel " << j << " channel " << k << ": "
              << got[k][std::size_t(j)] << " != " << expected[k][std::size_t(j)];
        for (int j = n; j < n + raster::kMaxLanes; ++j)
          ASSERT_EQ(got[k][std::size_t(j)], -2) << what << ": written past the run";
      }
    }
  }
}

TEST(TexelsOfRun, TheLanesGiveTheScalarSamplersBitsOnEveryTarget) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> unit(-1, 1);
  const TextureWrap wraps[] = {TextureWrap::repeat, TextureWrap::clamp_to_edge,
                               TextureWrap::mirrored_repeat};
  for (const auto& texture : {noise_texture(64, 64, 1), noise_texture(37, 29, 2),
                              noise_texture(1, 1, 3), noise_texture(512, 8, 4)})
    for (TextureFilter filter :
         {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear})
      for (TextureWrap wrap_s : wraps)
        for (TextureWrap wrap_t : wraps) {
          TextureMap map;
          map.texture = texture;
          map.sampler = {.wrap_s = wrap_s, .wrap_t = wrap_t, .filter = filter};
          map.scale = {1 + 3 * unit(random), 1 + 3 * unit(random)};  // some negative
          map.offset = {unit(random), unit(random)};
          const std::string what = std::to_string(texture->levels[0].width) + "x" +
                                   std::to_string(texture->levels[0].height) + " filter " +
                                   std::to_string(int(filter)) + " wraps " +
                                   std::to_string(int(wrap_s)) + "," + std::to_string(int(wrap_t));
          expect_lanes_match_scalar(map, 3, random, what);
        }
}

TEST(TexelsOfRun, WithoutUvsEveryPixelHasTheTexelAtTheOrigin) {
  std::mt19937 random(4);
  TextureMap map;
  map.texture = noise_texture(37, 29, 2);
  map.offset = {0.3f, 0.6f};
  expect_lanes_match_scalar(map, -1, random, "no uvs");
}

}  // namespace
}  // namespace phong
