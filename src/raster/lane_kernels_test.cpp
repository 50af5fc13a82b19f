#include "lane_kernels.hpp"
#include "pipeline.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>

namespace phong {
namespace {

using namespace testing;

TEST(Setup, TheLaneKernelProjectsVerticesBitForBitAsTheScalarFormulasDo) {
  // project_vertices against outcode and to_screen of transform_point on every target: points in
  // front of the camera, beside the view volume, behind the camera and on the camera's plane
  // (w = 0), in ranges that end part way through a group of lanes.
  TestScene s = varied_scene();
  s.settings.width = 1921, s.settings.height = 1079;
  // Askew, so that no entry of the matrix is 0 and every sum's order shows.
  s.camera = {{1.3f, 2.1f, 4.7f}, {0.2f, -0.1f, 0.3f}, {0.1f, 1, 0.2f}, 50, 0.1f, 100};
  const DrawInput input = s.input();
  const raster::DrawContext frame = raster::make_draw_context(input);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> spread(-6, 6);
  std::vector<Vec3> positions;
  for (int i = 0; i < 5000; ++i) positions.push_back({spread(rng), spread(rng), spread(rng)});
  // On the camera's plane, where w is 0.
  const Vec3 forward = normalize_or_zero(s.camera.target - s.camera.eye);
  for (int i = 0; i < 100; ++i) {
    const Vec3 p{spread(rng), spread(rng), spread(rng)};
    positions.push_back(p - forward * dot(p - s.camera.eye, forward));
  }
  const std::size_t n = positions.size();
  int inside = 0, outside = 0;
  for (SimdTarget target : supported_simd_targets()) {
    std::vector<std::uint8_t> code(n, 255);
    std::vector<raster::ScreenVertex> screen(n);
    for (std::size_t begin = 0, step = 1; begin < n; begin += step, step = step % 37 + 1)
      raster::raster_lanes(target).project_vertices(
          &positions.data()->x, begin, std::min(n, begin + step),
          &frame.clip_from_world.columns[0].x, frame.viewport, code.data(), screen.data());
    for (std::size_t v = 0; v < n; ++v) {
      const std::string what =
          std::string(simd_target_name(target)) + ", vertex " + std::to_string(v);
      const Vec4 expected = transform_point(frame.clip_from_world, positions[v]);
      ASSERT_EQ(int(code[v]), raster::outcode(expected)) << what;
      if (code[v] != 0) {
        ++outside;
        continue;
      }
      const raster::ScreenVertex on_screen = raster::to_screen(expected, frame.viewport);
      ASSERT_EQ(screen[v].x, on_screen.x) << what;
      ASSERT_EQ(screen[v].y, on_screen.y) << what;
      ASSERT_EQ(std::memcmp(&screen[v].z, &on_screen.z, sizeof(double)), 0) << what;
      ASSERT_EQ(std::memcmp(&screen[v].inv_w, &on_screen.inv_w, sizeof(float)), 0) << what;
      ++inside;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST(Setup, TheLaneKernelSetsUpWholeTrianglesBitForBitAsTheScalarSetupDoes) {
  // setup_unclipped against setup_triangle, field by field, on every target: the sphere's small
  // triangles (many with no sample in their box, at 1 and 4 samples), the floor running past
  // the screen (batches with a triangle to clip go to the scalar path), every cull mode, and at
  // 1800x1200 the floor's triangles too large for 32-bit edges.
  TestScene s = varied_scene();
  int batches = 0, clipped_batches = 0, kept = 0, wide = 0, facing[2] = {0, 0};
  for (int size : {240, 1800})
    for (int samples : {1, 4})
      for (CullMode cull : {CullMode::none, CullMode::back, CullMode::front}) {
        s.settings.width = size, s.settings.height = size * 2 / 3;
        s.settings.samples = samples;
        s.settings.cull = cull;
        const SetUpScene set_up(s);
        const raster::VertexStage& v = set_up.vertices;
        const TriangleMesh& mesh = s.mesh;
        for (SimdTarget target : supported_simd_targets()) {
          const raster::RasterLanes& lanes = raster::raster_lanes(target);
          std::vector<raster::TriangleSetup> out(std::size_t(lanes.lanes));
          for (std::uint32_t first = 0; first + std::uint32_t(lanes.lanes) <= mesh.triangles.size();
               first += std::uint32_t(lanes.lanes)) {
            std::vector<raster::TriangleSetup> expected;
            bool clipped = false;
            for (std::uint32_t i = first; i < first + std::uint32_t(lanes.lanes); ++i) {
              const auto& tri = mesh.triangles[i];
              const int c0 = v.outcode[tri[0]], c1 = v.outcode[tri[1]], c2 = v.outcode[tri[2]];
              if (c0 & c1 & c2) continue;
              if (c0 | c1 | c2) {
                clipped = true;
                continue;
              }
              raster::TriangleSetup t;
              raster::SetupCorners corners;
              if (raster::setup_triangle(v.screen[tri[0]], v.screen[tri[1]], v.screen[tri[2]],
                                         nullptr, i, set_up.frame.viewport, cull, t, corners))
                expected.push_back(t);
            }
            const int count = lanes.setup_unclipped(
                mesh.triangles.data()->data(), first, v.outcode.data(), v.screen.data(),
                set_up.frame.viewport, cull != CullMode::front, cull != CullMode::back, out.data());
            ++batches;
            const std::string what = std::string(simd_target_name(target)) + ", size " +
                                     std::to_string(size) + ", " + std::to_string(samples) +
                                     " samples, cull " + std::to_string(int(cull)) + ", from " +
                                     std::to_string(first);
            if (clipped) {
              ASSERT_EQ(count, -1) << what;
              ++clipped_batches;
              continue;
            }
            ASSERT_EQ(count, int(expected.size())) << what;
            for (std::size_t k = 0; k < expected.size(); ++k) {
              out[k].material = expected[k].material = 0;  // set by the caller
              ASSERT_EQ(std::memcmp(&out[k], &expected[k], sizeof(raster::TriangleSetup)), 0)
                  << what << ", triangle " << expected[k].triangle;
              ++kept;
              wide += !expected[k].narrow_edges;
              ++facing[expected[k].facing == Facing::front ? 0 : 1];
            }
          }
        }
      }
  EXPECT_GT(clipped_batches, 10);
  EXPECT_GT(batches - clipped_batches, 100);
  EXPECT_GT(wide, 10);
  EXPECT_GT(facing[0], 100);
  EXPECT_GT(facing[1], 100);
  EXPECT_GT(kept, 1000);
}

TEST(Setup, TheLaneKernelMakesTheWholeTrianglesPlanesBitForBitAsTheScalarSetupDoes) {
  // planes_of_unclipped against setup_planes on every target, for the planes each mode
  // interpolates: Phong (positions, normals and the mesh's colours), Gouraud lit on both sides (the
  // lit colours, from the back ones for triangles facing away), flat.
  TestScene s = varied_scene();
  s.settings.cull = CullMode::none;
  s.lighting.sides = Sides::two;
  int compared = 0, facing_away = 0;
  for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud, ShadingMode::flat}) {
    s.settings.shading = mode;
    const SetUpScene set_up(s);
    const raster::DrawContext& frame = set_up.frame;
    ASSERT_TRUE(raster::planes_in_lanes(frame));
    const raster::PlaneSources sources = raster::plane_sources(frame, set_up.vertices);
    ASSERT_EQ(sources.slots, mode == ShadingMode::phong ? 3 : mode == ShadingMode::gouraud ? 1 : 0);
    if (mode == ShadingMode::gouraud) {
      ASSERT_NE(sources.slot[0].back, sources.slot[0].front) << "two-sided: back colours";
    }
    std::vector<raster::TriangleSetup> whole;
    for (int c = 0; c < set_up.setups.chunk_count; ++c) {
      const auto& chunk = set_up.setups.chunks[std::size_t(c)];
      for (std::size_t i = 0; i < chunk.count; ++i) {
        const auto& tri = s.mesh.triangles[chunk.triangles[i].triangle];
        const auto& code = set_up.vertices.outcode;
        if ((code[tri[0]] | code[tri[1]] | code[tri[2]]) == 0) whole.push_back(chunk.triangles[i]);
      }
    }
    const std::size_t stride = std::size_t(frame.planes.stride);
    std::vector<float> expected(whole.size() * stride);
    for (std::size_t k = 0; k < whole.size(); ++k) {
      raster::setup_planes(frame, set_up.vertices, whole[k],
                           raster::corners_of_unclipped(whole[k], s.mesh, set_up.vertices),
                           &expected[k * stride]);
      facing_away += whole[k].facing == Facing::back;
    }
    for (SimdTarget target : supported_simd_targets()) {
      std::vector<float> planes(expected.size(), -1);
      // In uneven batches, so that some end part way through a group of lanes.
      for (std::size_t first = 0, batch = 1; first < whole.size();
           first += batch, batch = batch % 23 + 1) {
        const int count = int(std::min(batch, whole.size() - first));
        raster::raster_lanes(target).planes_of_unclipped(
            &whole[first], count, s.mesh.triangles.data()->data(), set_up.vertices.screen.data(),
            sources, int(stride), &planes[first * stride]);
      }
      for (std::size_t k = 0; k < whole.size(); ++k)
        ASSERT_EQ(std::memcmp(&planes[k * stride], &expected[k * stride], stride * sizeof(float)),
                  0)
            << simd_target_name(target) << ", mode " << int(mode) << ", triangle "
            << whole[k].triangle;
      compared += int(whole.size());
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(facing_away, 100);
}

}  // namespace
}  // namespace phong
