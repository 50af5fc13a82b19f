#include "coverage.hpp"
#include "pipeline.hpp"

#include "phong/mesh/mesh.hpp"
#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace phong {
namespace {

using namespace testing;

TEST(Setup, ATilePartOfALargeTriangleKeepsExactlyTheSamplesItCovers) {
  // Large triangles (up to several times the image) cut into 64-pixel tiles: each tile part is
  // either rejected, when none of its samples is inside, or fitted with the same samples
  // inside; edges the whole part is inside become constants, and wide triangles get 32-bit
  // edges in most parts.
  const int width = 400, height = 300;
  raster::Viewport viewport{width, height};
  std::mt19937 random(11);
  std::uniform_real_distribution<float> anywhere(-300, 700);
  auto to_clip = [&](float x, float y) {
    return raster::ClipVertex{{2 * x / width - 1, 1 - 2 * y / height, 0, 1}, {1, 0, 0}};
  };
  int rejected = 0, constant_edges = 0, narrowed = 0, parts = 0;
  for (int samples : {1, 4}) {
    const auto offsets = raster::sample_offsets(samples);
    const raster::Viewport sampled = raster::sampled_viewport(width, height, offsets);
    for (int trial = 0; trial < 90; ++trial) {
      std::array<float, 6> v;
      for (float& c : v) c = anywhere(random);
      // Now and then corners on pixel centres with a horizontal or vertical edge, whose samples
      // lie exactly on it: the ties at a part's last row or column.
      if (trial % 3 != 0) {
        for (float& c : v) c = std::floor(c) + 0.5f;
        v[trial % 3 == 1 ? 3 : 2] = v[trial % 3 == 1 ? 1 : 0];
      }
      raster::TriangleSetup t;
      raster::SetupCorners corners;
      if (!raster::setup_triangle(to_clip(v[0], v[1]), to_clip(v[2], v[3]), to_clip(v[4], v[5]), 0,
                                  viewport, CullMode::none, t, corners))
        continue;
      std::vector<std::array<int, 4>> rectangles;  // x0, y0, x1, y1
      for (int tile_y = 0; tile_y < height; tile_y += raster::kTileSize)
        for (int tile_x = 0; tile_x < width; tile_x += raster::kTileSize) {
          const int x0 = std::max(t.min_x, tile_x),
                    x1 = std::min(t.max_x, tile_x + raster::kTileSize - 1);
          const int y0 = std::max(t.min_y, tile_y),
                    y1 = std::min(t.max_y, tile_y + raster::kTileSize - 1);
          if (x0 > x1 || y0 > y1) continue;
          rectangles.push_back({x0, y0, x1, y1});
          // Also the part's first and last row and column alone (a part can be one row where
          // a tile begins): where the samples exactly on an edge are all that is inside.
          rectangles.push_back({x0, y0, x1, y0});
          rectangles.push_back({x0, y1, x1, y1});
          rectangles.push_back({x0, y0, x0, y1});
          rectangles.push_back({x1, y0, x1, y1});
        }
      for (auto [x0, y0, x1, y1] : rectangles) {
        ++parts;
        raster::TriangleSetup fitted;
        const bool kept = raster::fit_to_tile_part(t, x0, y0, x1, y1, sampled, fitted);
        rejected += !kept;
        if (kept) {
          for (int i = 0; i < 3; ++i)
            constant_edges += fitted.a[i] == 0 && fitted.b[i] == 0 && fitted.c[i] == 0;
          narrowed += fitted.narrow_edges && !t.narrow_edges;
        }
        for (int py = y0; py <= y1; ++py)
          for (int px = x0; px <= x1; ++px)
            for (auto [ox, oy] : offsets) {
              const std::int64_t X = std::int64_t(px) * raster::kSubpixel + ox;
              const std::int64_t Y = std::int64_t(py) * raster::kSubpixel + oy;
              ASSERT_EQ(kept && raster::covers(fitted, X, Y), raster::covers(t, X, Y))
                  << "trial " << trial << ", sample " << X << "," << Y;
            }
      }
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(constant_edges, 0);
  EXPECT_GT(narrowed, 0);
  EXPECT_GT(parts, rejected);
}

// Triangles that each reach in front of the near plane, which cuts every one into two pieces;
// with `hidden_after_each` triangles behind the camera (clipped away whole) after each of them.
TestScene near_plane_crossings(int count, int hidden_after_each) {
  TestScene s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> spread(-0.4f, 0.4f);
  auto add = [&](Vec3 a, Vec3 b, Vec3 c) {
    const auto base = std::uint32_t(s.mesh.positions.size());
    for (const Vec3& p : {a, b, c})
      s.mesh.positions.push_back(p), s.mesh.normals.push_back({0, 0, 1});
    s.mesh.triangles.push_back({base, base + 1, base + 2});
  };
  for (int i = 0; i < count; ++i) {
    const float x = spread(rng), y = spread(rng);
    add({x, y, -1}, {x + 0.06f, y + 0.01f, -1}, {0.05f * (x + 0.01f), 0.05f * (y + 0.06f), -0.05f});
    for (int h = 0; h < hidden_after_each; ++h)
      add({x, y, 1}, {x + 0.03f, y, 1}, {x, y + 0.03f, 1});
  }
  s.materials = {{white_diffuse()}};
  s.lights = {directional_light({0.3f, -0.2f, -1})};
  s.camera = {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60, 0.1f, 100};
  s.settings.width = 160, s.settings.height = 120;
  s.settings.threads = 1;
  return s;
}

TEST(Setup, AChunkWhosePiecesOutgrowItsSliceGivesTheSameImage) {
  // 2048 crossings make 4096 pieces in two chunks, more than a chunk's slice of the shared
  // buffers holds, so each chunk moves to buffers of its own; with three hidden triangles after
  // each crossing the same pieces are spread over eight chunks that fit their slices.
  const TestScene crowded = near_plane_crossings(2048, 0);
  const TestScene spread_out = near_plane_crossings(2048, 3);
  {
    const SetUpScene set_up(crowded);
    ASSERT_EQ(set_up.setups.triangle_count(), 4096u);
    ASSERT_EQ(set_up.setups.chunks[0].triangles, set_up.setups.chunks[0].own_triangles.data())
        << "the slice did not overflow";
  }
  for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong}) {
    TestScene a = crowded, b = spread_out;
    a.settings.shading = b.settings.shading = mode;
    const Image expected = b.draw().color, overflowed = a.draw().color;
    ASSERT_EQ(std::memcmp(expected.pixels.data(), overflowed.pixels.data(),
                          expected.pixels.size() * sizeof(Color)),
              0)
        << "mode " << int(mode);
    int lit = 0;
    for (const Color& c : expected.pixels) lit += c[0] > 0;
    EXPECT_GT(lit, 1000) << "the crossings should cover much of the image";
  }
}

TEST(Setup, AWholeTrianglesCornersAreMadeAgainFromItsSetup) {
  // finish_setup makes a whole triangle's planes from corners_of_unclipped, not from the corners
  // setup_triangle gave: they must be the same, for both orientations.
  TestScene s = varied_scene();
  s.settings.shading = ShadingMode::gouraud;
  const SetUpScene set_up(s);
  const TriangleMesh& mesh = s.mesh;
  const raster::VertexStage& v = set_up.vertices;
  int compared[2] = {0, 0};
  for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& tri = mesh.triangles[i];
    if (v.outcode[tri[0]] | v.outcode[tri[1]] | v.outcode[tri[2]]) continue;
    raster::TriangleSetup t;
    raster::SetupCorners given;
    if (!raster::setup_triangle(v.screen[tri[0]], v.screen[tri[1]], v.screen[tri[2]], nullptr, i,
                                set_up.frame.viewport, CullMode::none, t, given))
      continue;
    const raster::SetupCorners again = raster::corners_of_unclipped(t, mesh, v);
    ASSERT_TRUE(given.unclipped);
    ASSERT_EQ(again.inv_area2, given.inv_area2) << "triangle " << i;
    ASSERT_EQ(again.corner, given.corner) << "triangle " << i;
    ASSERT_EQ(again.inv_w, given.inv_w) << "triangle " << i;
    ++compared[t.facing == Facing::front ? 0 : 1];
  }
  EXPECT_GT(compared[0], 10);
  EXPECT_GT(compared[1], 10);
}

TEST(Setup, DropsTheSmallTrianglesThatCoverNoSampleAndKeepsEveryOther) {
  // Random triangles from a tenth of a pixel to a few pixels across: setup keeps exactly those
  // that cover a sample of the image (looked for over the whole image, not only their box) and
  // those whose box holds more than 16 samples, at each sample pattern; the probe's frame, which
  // asks about pixel centres, keeps them all.
  TestScene s;
  s.camera = {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60, 0.1f, 100};
  s.settings.width = 48, s.settings.height = 36;
  s.settings.threads = 1;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> where(-0.5f, 0.5f), size(0.002f, 0.08f);
  for (int i = 0; i < 3000; ++i) {
    const float x = where(rng), y = where(rng), d = size(rng);
    const auto base = std::uint32_t(s.mesh.positions.size());
    s.mesh.positions.push_back({x, y, -1});
    s.mesh.positions.push_back({x + d, y + 0.3f * d, -1});
    s.mesh.positions.push_back({x + 0.2f * d, y + d, -1});
    for (int k = 0; k < 3; ++k) s.mesh.normals.push_back({0, 0, 1});
    s.mesh.triangles.push_back({base, base + 1, base + 2});
  }
  for (int samples : {1, 4, 16}) {
    s.settings.samples = samples;
    const SetUpScene set_up(s);
    const auto offsets = raster::sample_offsets(samples);
    std::vector<bool> kept(s.mesh.triangles.size());
    for (int c = 0; c < set_up.setups.chunk_count; ++c)
      for (const raster::TriangleSetup& t : set_up.setups.chunks[std::size_t(c)].setups())
        kept[t.triangle] = true;
    int dropped = 0, small_kept = 0;
    for (std::uint32_t i = 0; i < s.mesh.triangles.size(); ++i) {
      const auto& tri = s.mesh.triangles[i];
      const raster::VertexStage& v = set_up.vertices;
      raster::TriangleSetup t;
      raster::SetupCorners corners;
      const bool set =
          raster::setup_triangle(v.screen[tri[0]], v.screen[tri[1]], v.screen[tri[2]], nullptr, i,
                                 set_up.frame.viewport, CullMode::none, t, corners);
      bool covered = false;
      for (int py = 0; py < s.settings.height && set && !covered; ++py)
        for (int px = 0; px < s.settings.width && !covered; ++px)
          for (auto [ox, oy] : offsets)
            covered = covered || raster::covers(t, std::int64_t(px) * raster::kSubpixel + ox,
                                                std::int64_t(py) * raster::kSubpixel + oy);
      const bool small = (t.max_x - t.min_x + 1) * (t.max_y - t.min_y + 1) * samples <= 16;
      ASSERT_EQ(kept[i], set && (covered || !small))
          << "triangle " << i << " at " << samples << " samples";
      dropped += set && !kept[i];
      small_kept += small && kept[i];
    }
    EXPECT_GT(dropped, 100) << samples << " samples";
    EXPECT_GT(small_kept, 100) << samples << " samples";
    DrawInput input = s.input();
    raster::DrawContext probe_frame = raster::make_draw_context(input, raster::DrawPurpose::probe);
    raster::VertexStage vertices;
    raster::SetupStage setups;
    raster::WorkerPool pool(1);
    raster::run_geometry(probe_frame, vertices, setups, pool);
    EXPECT_EQ(setups.triangle_count(), set_up.setups.triangle_count() + std::size_t(dropped));
  }
}

TEST(Setup, PacksALargeMeshsSetupsWithoutGapsAndDrawsTheSameImageOnAnyThreads) {
  // A sphere of 360k triangles needs setup storage over the size kept twice, so each chunk's
  // kept setups are copied to the next free place of the shared buffers: together they fill
  // its start without gaps or overlaps, and the image is the same bytes on 1, 2 and 3 threads
  // (where each chunk lands depends on which finishes first).
  TestScene s;
  s.mesh = make_sphere(1, 600);
  s.materials = {{white_diffuse()}};
  s.lights = {directional_light({0.3f, -0.2f, -1})};
  s.camera = {{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45, 0.1f, 100};
  s.settings.width = 320, s.settings.height = 240;
  s.settings.shading = ShadingMode::phong;
  s.settings.cull = CullMode::back;
  for (int threads : {1, 2}) {
    s.settings.threads = threads;
    raster::WorkerPool pool(threads);
    const DrawInput input = s.input();
    const raster::DrawContext frame = raster::make_draw_context(input);
    raster::VertexStage vertices;
    raster::SetupStage setups;
    raster::run_geometry(frame, vertices, setups, pool);
    std::vector<std::pair<const raster::TriangleSetup*, std::size_t>> placed;
    for (int c = 0; c < setups.chunk_count; ++c) {
      const raster::SetupStage::Chunk& chunk = setups.chunks[std::size_t(c)];
      ASSERT_GE(chunk.triangles, setups.shared_triangles.data()) << "chunk " << c;
      EXPECT_EQ(
          chunk.planes - setups.shared_planes.data(),
          (chunk.triangles - setups.shared_triangles.data()) * std::ptrdiff_t(setups.plane_stride));
      placed.push_back({chunk.triangles, chunk.count});
    }
    std::sort(placed.begin(), placed.end());
    const raster::TriangleSetup* next = setups.shared_triangles.data();
    for (const auto& [at, count] : placed) {
      ASSERT_EQ(at, next) << "a gap or an overlap on " << threads << " threads";
      next = at + count;
    }
    EXPECT_GT(setups.triangle_count(), 10000u);
  }
  std::vector<Image> images;
  for (int threads : {1, 2, 3}) {
    s.settings.threads = threads;
    images.push_back(s.draw().color);
  }
  for (std::size_t k = 1; k < images.size(); ++k)
    ASSERT_EQ(std::memcmp(images[0].pixels.data(), images[k].pixels.data(),
                          images[0].pixels.size() * sizeof(Color)),
              0)
        << "threads " << k + 1;
}

}  // namespace
}  // namespace phong
