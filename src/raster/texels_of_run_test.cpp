// The lane kernel texels_of_runs against the scalar sampler (scalar_texels_of_run) on every SIMD
// target: rows of random runs, each of its own random triangle's planes, every filter and wrap,
// textures of power-of-two, odd and one-texel sizes, magnified and minified, bit for bit.
#include "lane_kernels.hpp"
#include "texturing.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <array>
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

constexpr int kPlanes = 7;  // 1/w, then six attribute planes; the uv at slot 3 (planes 4, 5)
using Planes = std::array<float, 2 + 3 * kPlanes>;

// A triangle's planes whose uv changes from 1/10000 to 3 texture widths a pixel, in any
// direction, over a 1/w plane that varies like a steep perspective's.
Planes random_planes(std::mt19937& random) {
  std::uniform_real_distribution<float> unit(-1, 1), exponent(-4, 0.5f);
  std::uniform_int_distribution<int> origin(0, 300);
  Planes planes;
  planes[0] = float(origin(random)), planes[1] = float(origin(random));
  for (int k = 0; k < 3 * kPlanes; ++k) planes[std::size_t(2 + k)] = unit(random);  // unused
  const float inv_w = 0.05f + 2 * std::abs(unit(random));
  planes[2] = inv_w * 0.02f * unit(random), planes[3] = inv_w * 0.02f * unit(random);
  planes[4] = inv_w;
  for (int k = 0; k < 2; ++k) {
    float* p = planes.data() + 2 + 3 * (4 + k);
    const float per_pixel = std::exp2(exponent(random) * 3.3f);
    p[0] = inv_w * per_pixel * unit(random), p[1] = inv_w * per_pixel * unit(random);
    p[2] = inv_w * 2 * unit(random);
  }
  return planes;
}

// Rows of one to twelve runs of one to fifty pixels, each run of its own triangle (the lanes of
// a group read several triangles' planes), against the scalar sampler run by run.
void expect_lanes_match_scalar(const TextureMap& map, int uv_slot, std::mt19937& random,
                               const std::string& what) {
  testing::TestScene scene = testing::varied_scene();
  const DrawInput input = scene.input();
  raster::DrawContext frame = raster::make_draw_context(input);
  frame.planes.uv = uv_slot;
  std::uniform_int_distribution<int> offset(0, 40), length(1, 50), runs_a_row(1, 12), row(0, 340);
  for (int trial = 0; trial < 150; ++trial) {
    const int run_count = runs_a_row(random), y = row(random);
    std::vector<Planes> planes(static_cast<std::size_t>(run_count));
    std::vector<raster::PixelRun> runs;
    std::vector<float> expected[3], got[3];
    for (Planes& p : planes) {
      p = random_planes(random);
      const raster::PixelRun run{p.data(), int(p[0]) + offset(random), length(random)};
      std::vector<float> one[3];
      for (int k = 0; k < 3; ++k) one[k].assign(std::size_t(run.count), -1);
      float* const reference[3] = {one[0].data(), one[1].data(), one[2].data()};
      raster::scalar_texels_of_run(frame, map, run.planes, run.x, y, run.count, reference);
      for (int k = 0; k < 3; ++k)
        expected[k].insert(expected[k].end(), one[k].begin(), one[k].end());
      runs.push_back(run);
    }
    const std::size_t n = expected[0].size();
    for (SimdTarget target : supported_simd_targets()) {
      // Padded by a sentinel: the kernel writes the runs' values and nothing past them.
      for (int k = 0; k < 3; ++k) got[k].assign(n + raster::kMaxLanes, -2);
      float* const out[3] = {got[0].data(), got[1].data(), got[2].data()};
      raster::raster_lanes(target).texels_of_runs(map, runs.data(), run_count,
                                                  uv_slot < 0 ? -1 : 1 + uv_slot, y, out);
      for (int k = 0; k < 3; ++k) {
        for (std::size_t j = 0; j < n; ++j)
          ASSERT_EQ(std::memcmp(&got[k][j], &expected[k][j], sizeof(float)), 0)
              << what << ", " << simd_target_name(target) << ", trial " << trial << ": "
              << run_count << " runs of row " << y << ", pixel " << j << " channel " << k << ": "
              << got[k][j] << " != " << expected[k][j];
        for (std::size_t j = n; j < n + raster::kMaxLanes; ++j)
          ASSERT_EQ(got[k][j], -2) << what << ": written past the runs";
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
