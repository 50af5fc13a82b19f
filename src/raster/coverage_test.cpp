#include "coverage.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace phong {
namespace {

using namespace testing;

// Every sample of the image lies in exactly one triangle of a fan that tiles it: shared edges
// and the shared centre vertex are neither dropped nor drawn twice (the top-left rule).
TEST(FillRule, TrianglesTilingTheImageCoverEachSampleExactlyOnce) {
  const int width = 48, height = 40;
  raster::Viewport viewport{width, height};
  std::mt19937 random(7);
  std::uniform_real_distribution<float> inside(0.1f, 0.9f);
  auto to_clip = [&](float x, float y) {
    return raster::ClipVertex{{2 * x / width - 1, 1 - 2 * y / height, 0, 1}, {1, 0, 0}};
  };
  auto offsets = raster::sample_offsets(4);
  offsets.push_back({0, 0});  // pixel corners: where snapped vertices land
  for (int trial = 0; trial < 50; ++trial) {
    // A centre on a pixel centre or corner now and then, to hit the exact ties.
    float cx = inside(random) * width, cy = inside(random) * height;
    if (trial % 3 == 0) cx = std::floor(cx) + 0.5f, cy = std::floor(cy) + 0.5f;
    if (trial % 3 == 1) cx = std::floor(cx), cy = std::floor(cy);
    std::vector<std::pair<float, float>> rim;
    for (int k = 0; k < 12; ++k) {
      float angle = 2 * kPi * (float(k) + 0.5f * inside(random)) / 12;
      // Points on a circle enclosing the image, so the fan covers all of it.
      rim.push_back({cx + 200 * std::cos(angle), cy + 200 * std::sin(angle)});
    }
    std::vector<raster::TriangleSetup> setups;
    for (int k = 0; k < 12; ++k) {
      raster::TriangleSetup t;
      raster::SetupCorners corners;
      auto a = rim[k], b = rim[(k + 1) % 12];
      if (raster::setup_triangle(to_clip(cx, cy), to_clip(a.first, a.second),
                                 to_clip(b.first, b.second), 0, viewport, CullMode::none, t,
                                 corners))
        setups.push_back(t);
    }
    for (int py = 0; py < height; ++py)
      for (int px = 0; px < width; ++px)
        for (auto [ox, oy] : offsets) {
          std::int64_t X = std::int64_t(px) * raster::kSubpixel + ox;
          std::int64_t Y = std::int64_t(py) * raster::kSubpixel + oy;
          int count = 0;
          for (const auto& t : setups) count += raster::covers(t, X, Y);
          ASSERT_EQ(count, 1) << "trial " << trial << " sample " << X << "," << Y;
        }
  }
}

}  // namespace
}  // namespace phong
