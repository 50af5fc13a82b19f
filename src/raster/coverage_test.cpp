#include "coverage.hpp"

#include "lane_kernels.hpp"
#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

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

// The lane kernels write every sample's triangle, depth and submission number as the
// one-sample loop does, bit for bit, on every target (4, 8 and 16 lanes), at sample counts of
// each layout: groups of several pixels, groups with idle lanes (3, 5, 17, ...), a pixel's
// samples over several groups (more samples than lanes, with or without idle lanes); with 32-
// and 64-bit edges, and depth ties decided by submission.
TEST(Coverage, TheLaneKernelsCoverEverySampleCountAsTheOneSampleLoopDoes) {
  const int width = 192, height = 128;
  const int tile_x = 64, tile_y = 64;  // the tile drawn: [64, 127] x [64, 127]
  std::mt19937 random(11);
  std::uniform_real_distribution<float> near(-40.0f, 240.0f), far(-4000.0f, 4000.0f),
      depth(-0.9f, 0.9f);
  auto to_clip = [&](float x, float y, float z) {
    return raster::ClipVertex{{2 * x / width - 1, 1 - 2 * y / height, z, 1}, {1, 0, 0}};
  };
  std::vector<std::array<raster::ClipVertex, 3>> triangles;
  for (int k = 0; k < 36; ++k) {
    std::array<raster::ClipVertex, 3> v;
    for (auto& corner : v)
      corner = k % 6 == 5 ? to_clip(far(random), far(random), depth(random))
                          : to_clip(near(random), near(random), depth(random));
    triangles.push_back(v);
    if (k % 4 == 0) triangles.push_back(v);  // the same depths: a tie for the submission order
  }
  for (int samples : {1, 2, 3, 4, 5, 7, 8, 9, 12, 16, 17, 24, 31, 32, 33, 48, 63, 64}) {
    const auto offsets = raster::sample_offsets(samples);
    const raster::Viewport viewport = raster::sampled_viewport(width, height, offsets);
    std::vector<raster::TriangleSetup> setups;
    int wide = 0;
    for (std::uint32_t k = 0; k < triangles.size(); ++k) {
      raster::TriangleSetup t;
      raster::SetupCorners corners;
      const auto& v = triangles[k];
      if (!raster::setup_triangle(v[0], v[1], v[2], k, viewport, CullMode::none, t, corners))
        continue;
      setups.push_back(t);
      wide += !t.narrow_edges;
    }
    ASSERT_GT(wide, 0) << samples << " samples: no triangle takes the 64-bit edges";
    const std::size_t entries = std::size_t(raster::kTileSize) * raster::kTileSize * samples;
    const std::size_t padded = entries + raster::kMaxLanes;
    for (SimdTarget target : supported_simd_targets())
      for (bool ties : {false, true}) {
        const raster::RasterLanes& lanes = raster::raster_lanes(target);
        const raster::LanePattern pattern =
            raster::lane_pattern(lanes.lanes, offsets.data(), samples);
        std::vector<std::uint32_t> triangle[2], submission[2];
        std::vector<float> depths[2];
        raster::CoverageBuffer buffer[2];
        for (int b = 0; b < 2; ++b) {
          triangle[b].assign(padded, raster::kNoTriangle);
          depths[b].assign(padded, raster::kClearDepth);
          submission[b].assign(padded, 0);
          buffer[b] = {triangle[b].data(),
                       depths[b].data(),
                       tile_x,
                       tile_y,
                       samples,
                       &pattern,
                       ties ? submission[b].data() : nullptr};
        }
        for (std::size_t k = 0; k < setups.size(); ++k) {
          const raster::TriangleSetup& t = setups[k];
          const int x0 = std::max(t.min_x, tile_x), x1 = std::min(t.max_x, tile_x + 63);
          const int y0 = std::max(t.min_y, tile_y), y1 = std::min(t.max_y, tile_y + 63);
          if (x0 > x1 || y0 > y1) continue;
          // Drawn in reverse submission order, so that ties go against the drawing order.
          const auto in_mesh = std::uint32_t(setups.size() - k);
          lanes.cover(t, std::uint32_t(k), in_mesh, x0, y0, x1, y1, buffer[0]);
          raster::cover_by_sample(t, std::uint32_t(k), in_mesh, x0, y0, x1, y1, buffer[1], offsets);
        }
        const std::string what = std::string(simd_target_name(target)) + ", " +
                                 std::to_string(samples) + " samples" + (ties ? ", ties" : "");
        std::size_t drawn = 0;
        for (std::size_t i = 0; i < entries; ++i) drawn += triangle[1][i] != raster::kNoTriangle;
        ASSERT_GT(drawn, entries / 2) << what;
        ASSERT_TRUE(std::equal(triangle[0].begin(), triangle[0].begin() + long(entries),
                               triangle[1].begin()))
            << what;
        ASSERT_EQ(std::memcmp(depths[0].data(), depths[1].data(), entries * sizeof(float)), 0)
            << what;
        if (!ties) continue;
        for (std::size_t i = 0; i < entries; ++i) {
          if (triangle[1][i] == raster::kNoTriangle) continue;
          ASSERT_EQ(submission[0][i], submission[1][i]) << what << ", entry " << i;
        }
      }
  }
}

}  // namespace
}  // namespace phong
