#include "phong/raster/render.hpp"

#include "coverage.hpp"
#include "parallel.hpp"
#include "pipeline.hpp"
#include "sample_groups.hpp"
#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <numbers>
#include <random>
#include <string>

namespace phong {
namespace {

using namespace testing;

TEST(WorkerPool, RunsEveryTaskExactlyOnceWhateverTheThreadCount) {
  // Each thread takes its own range of tasks from the front and the others' from the back: no
  // task may be run twice or skipped, however the ranges divide (fewer tasks than threads,
  // uneven splits), run after run on the same pool.
  for (int threads : {1, 2, 3, 8}) {
    raster::WorkerPool pool(threads);
    for (int count : {0, 1, 2, 5, 17, 1000}) {
      std::vector<std::atomic<int>> runs(std::size_t(count) + 1);
      for (int round = 0; round < 3; ++round)
        pool.run(count, [&](int i) { runs[std::size_t(i)].fetch_add(1, std::memory_order_relaxed); });
      for (int i = 0; i < count; ++i)
        ASSERT_EQ(runs[std::size_t(i)].load(), 3) << threads << " threads, " << count << " tasks, task " << i;
      EXPECT_EQ(runs[std::size_t(count)].load(), 0) << threads << " threads, " << count << " tasks";
    }
  }
}

TEST(Render, APlaneUnderADirectionalLightHasTheAnalyticValueInEveryMode) {
  TestScene s;
  s.mesh = make_plane(40, 4);
  s.materials = {{white_diffuse()}};
  // 60 degrees from the normal
  s.lights = {directional_light({-std::sin(kPi / 3), -std::cos(kPi / 3), 0})};
  s.camera = looking_down(3, 60);
  s.settings.width = 64, s.settings.height = 48;
  for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
    s.settings.shading = mode;
    Image image = s.draw().color;
    for (const Color& c : image.pixels) {
      ASSERT_NEAR(c.r, 0.5f, 1e-5f) << int(mode);
      ASSERT_NEAR(c.b, 0.5f, 1e-5f) << int(mode);
    }
  }
}

TEST(Render, TheLitDiscOfASpotlightHasTheExpectedRadius) {
  TestScene s;
  s.mesh = make_plane(40, 64);
  s.materials = {{white_diffuse()}};
  Light spot;
  spot.type = LightType::spot;
  spot.position = {0, 2, 0};
  spot.direction = {0, -1, 0};
  spot.cos_cutoff = cos_deg(30);
  s.lights = {spot};
  s.camera = looking_down(4, 90);  // the image spans 8 x 8 units of the plane
  s.settings.width = s.settings.height = 400;
  Image image = s.draw().color;
  int lit = 0;
  for (int x = 0; x < 400; ++x) lit += image.at(x, 200).r > 0.5f;
  double expected_pixels = 2 * 2 * std::tan(30 * std::numbers::pi / 180) / (8.0 / 400);
  EXPECT_NEAR(lit, expected_pixels, 2.0);
}

TEST(Render, GouraudMissesAHighlightInsideAFaceThatPhongShows) {
  TestScene s;
  s.mesh = make_sphere(1, 8);
  // Turn the sphere so the mirror point faces the middle of a face, away from every vertex.
  transform_mesh(s.mesh, rotation_x(kPi / 8) * rotation_y(kPi / 8));
  Material shiny;
  shiny.ambient = shiny.diffuse = {0, 0, 0};
  shiny.specular = {1, 1, 1};
  shiny.shininess = 200;
  s.materials = {{shiny}};
  Light headlight;
  headlight.position = {0, 0, 5};
  s.lights = {headlight};
  s.camera = {{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 30, 0.1f, 100};
  s.settings.width = s.settings.height = 128;
  auto brightest = [&](ShadingMode mode) {
    s.settings.shading = mode;
    float best = 0;
    for (const Color& c : s.draw().color.pixels) best = std::max(best, c.r);
    return best;
  };
  EXPECT_GT(brightest(ShadingMode::phong), 0.9f);
  EXPECT_LT(brightest(ShadingMode::gouraud), 0.3f);
}

TEST(Render, ATriangleCrossingTheNearPlaneRenders) {
  TestScene s;
  s.mesh = make_plane(200, 1);  // two triangles reaching far behind the camera
  s.materials = {{white_diffuse()}};
  s.lights = {directional_light({0, -1, 0})};
  s.camera = {{0, 1, 0}, {0, 1, -10}, {0, 1, 0}, 60, 0.1f, 1000};
  s.settings.width = 80, s.settings.height = 60;
  s.settings.background = {0.25f, 0, 0};
  Image image = s.draw().color;
  for (const Color& c : image.pixels) ASSERT_TRUE(all_finite(c));
  for (int x = 0; x < 80; ++x) {
    EXPECT_FLOAT_EQ(image.at(x, 59).r, 1.0f) << x;   // floor right under the camera
    EXPECT_FLOAT_EQ(image.at(x, 0).r, 0.25f) << x;   // sky
  }
}

TEST(Render, GivesTheSameImageForEveryThreadCount) {
  TestScene s;
  s.mesh = make_sphere(1, 64);
  TriangleMesh plane = make_plane(6, 16);
  transform_mesh(plane, translation({0, -1, 0}));
  std::uint32_t base = std::uint32_t(s.mesh.positions.size());
  s.mesh.positions.insert(s.mesh.positions.end(), plane.positions.begin(), plane.positions.end());
  s.mesh.normals.insert(s.mesh.normals.end(), plane.normals.begin(), plane.normals.end());
  for (auto t : plane.triangles) s.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  Material m;
  m.specular = {0.8f, 0.8f, 0.8f};
  m.shininess = 40;
  s.materials = {{m}};
  Light a, b;
  a.position = {2, 3, 2};
  b.type = LightType::spot, b.position = {0, 4, 0}, b.direction = {0, -1, 0};
  b.cos_cutoff = cos_deg(25), b.spot_exponent = 8;
  s.lights = {a, b};
  s.camera = {{0, 1, 4}, {0, 0, 0}, {0, 1, 0}, 45, 0.1f, 100};
  s.settings.width = 300, s.settings.height = 200, s.settings.samples = 4;
  s.settings.aovs.diffuse = true;
  for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
    s.settings.shading = mode;
    s.settings.threads = 1;
    RenderOutput reference = s.draw();
    for (int threads : {2, 3, 8}) {
      s.settings.threads = threads;
      RenderOutput other = s.draw();
      ASSERT_EQ(std::memcmp(reference.color.pixels.data(), other.color.pixels.data(),
                            reference.color.pixels.size() * sizeof(Color)), 0)
          << threads << " threads, mode " << int(mode);
      ASSERT_EQ(std::memcmp(reference.diffuse->pixels.data(), other.diffuse->pixels.data(),
                            reference.diffuse->pixels.size() * sizeof(Color)), 0);
    }
  }
}

TEST(Render, ARendererReusedAcrossFramesAndThreadCountsGivesTheSameImage) {
  TestScene s;
  s.mesh = make_sphere(1, 48);
  Light light;
  light.position = {2, 2, 3};
  s.lights = {light};
  s.camera = {{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40, 0.1f, 100};
  s.settings.width = 160, s.settings.height = 120;
  const Image reference = s.draw().color;
  Renderer renderer;
  for (int threads : {2, 2, 3, 1, 8, 8}) {
    s.settings.threads = threads;
    const RenderOutput& out = renderer.render(s.input());
    ASSERT_EQ(std::memcmp(out.color.pixels.data(), reference.pixels.data(),
                          reference.pixels.size() * sizeof(Color)), 0)
        << threads << " threads";
  }
}

TEST(Render, TermImagesSumToTheColour) {
  TestScene s;
  s.mesh = make_sphere(1, 32);
  Material m;
  m.emissive = {0.05f, 0, 0};
  m.specular = {0.5f, 0.5f, 0.5f};
  m.shininess = 20;
  s.materials = {{m}};
  Light light;
  light.position = {2, 2, 3};
  light.ambient = {0.1f, 0.1f, 0.1f};
  s.lights = {light};
  s.lighting.global_ambient = {0.2f, 0.2f, 0.2f};
  s.camera = {{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40, 0.1f, 100};
  s.settings.width = s.settings.height = 64;
  s.settings.aovs = {true, true, true, true, false, false};
  RenderOutput out = s.draw();
  for (std::size_t i = 0; i < out.color.pixels.size(); ++i) {
    Color sum = out.emissive->pixels[i] + out.ambient->pixels[i] + out.diffuse->pixels[i] +
                out.specular->pixels[i];
    ASSERT_NEAR(sum.r, out.color.pixels[i].r, 1e-5f);
    ASSERT_NEAR(sum.g, out.color.pixels[i].g, 1e-5f);
  }
}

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
                                 to_clip(b.first, b.second), 0, viewport, CullMode::none, t, corners))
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
      if (!raster::setup_triangle(to_clip(v[0], v[1]), to_clip(v[2], v[3]), to_clip(v[4], v[5]),
                                  0, viewport, CullMode::none, t, corners))
        continue;
      std::vector<std::array<int, 4>> rectangles;  // x0, y0, x1, y1
      for (int tile_y = 0; tile_y < height; tile_y += raster::kTileSize)
        for (int tile_x = 0; tile_x < width; tile_x += raster::kTileSize) {
          const int x0 = std::max(t.min_x, tile_x), x1 = std::min(t.max_x, tile_x + raster::kTileSize - 1);
          const int y0 = std::max(t.min_y, tile_y), y1 = std::min(t.max_y, tile_y + raster::kTileSize - 1);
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
          for (int i = 0; i < 3; ++i) constant_edges += fitted.a[i] == 0 && fitted.b[i] == 0 && fitted.c[i] == 0;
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

TEST(Clip, KeepsATriangleInsideUnchangedAndCutsOneThroughTheNearPlane) {
  raster::ClipPolygon polygon;
  std::array<raster::ClipVertex, 3> inside{raster::ClipVertex{{0, 0, 0, 1}, {1, 0, 0}},
                                           raster::ClipVertex{{0.5f, 0, 0, 1}, {0, 1, 0}},
                                           raster::ClipVertex{{0, 0.5f, 0, 1}, {0, 0, 1}}};
  raster::clip_triangle(inside, polygon);
  EXPECT_EQ(polygon.count, 3);
  // One vertex behind the eye (w < 0): the near plane z >= -w cuts it off.
  std::array<raster::ClipVertex, 3> through{raster::ClipVertex{{0, 0, 0.5f, 1}, {1, 0, 0}},
                                            raster::ClipVertex{{0.2f, 0, 0.5f, 1}, {0, 1, 0}},
                                            raster::ClipVertex{{0, 0, 2, -2}, {0, 0, 1}}};
  raster::clip_triangle(through, polygon);
  ASSERT_EQ(polygon.count, 4);
  for (int i = 0; i < polygon.count; ++i) {
    const auto& v = polygon.vertices[i];
    EXPECT_GE(v.clip.z + v.clip.w, -1e-6f);
    EXPECT_GT(v.clip.w, 0);
    EXPECT_NEAR(v.weights[0] + v.weights[1] + v.weights[2], 1.0f, 1e-6f);
  }
}

// A lit sphere on a floor with vertex colours, point, spot and directional lights: every term of
// the equation and every interpolated attribute shows somewhere in the image.
TestScene varied_scene() {
  TestScene s;
  s.mesh = make_sphere(1, 40);
  TriangleMesh plane = make_plane(6, 12);
  transform_mesh(plane, translation({0, -1, 0}));
  std::uint32_t base = std::uint32_t(s.mesh.positions.size());
  s.mesh.positions.insert(s.mesh.positions.end(), plane.positions.begin(), plane.positions.end());
  s.mesh.normals.insert(s.mesh.normals.end(), plane.normals.begin(), plane.normals.end());
  for (auto t : plane.triangles) s.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  for (const Vec3& p : s.mesh.positions)
    s.mesh.colors.push_back({0.5f + 0.4f * p.x / 3, 0.6f, 0.5f - 0.4f * p.z / 3});
  s.mesh.triangle_materials.assign(s.mesh.triangles.size(), 0);
  for (std::size_t t = base / 3; t < s.mesh.triangles.size(); ++t) s.mesh.triangle_materials[t] = 1;
  Material shiny;
  shiny.specular = {0.8f, 0.8f, 0.8f};
  shiny.shininess = 40;
  Material floor = shiny;
  floor.shininess = 7.5f;  // fractional: pow
  s.materials = {{shiny}, {floor, VertexColors::ambient_and_diffuse}};
  Light a, b, c;
  a.position = {2, 3, 2};
  a.attenuation = {1, 0.05f, 0.01f};
  b.type = LightType::spot, b.position = {0, 4, 0}, b.direction = {0, -1, 0};
  b.cos_cutoff = cos_deg(25), b.spot_exponent = 8;
  c.type = LightType::directional, c.direction = normalize_or_zero(Vec3{-1, -1, -1});
  c.diffuse = c.specular = {0.3f, 0.3f, 0.3f};
  s.lights = {a, b, c};
  s.lighting = profile_options(Profile::notes);
  s.camera = {{0, 1, 4}, {0, 0, 0}, {0, 1, 0}, 45, 0.1f, 100};
  s.settings.width = 240, s.settings.height = 160;
  return s;
}

// Many triangles, all in the plane z = 0 that faces the camera, overlapping: every corner has
// the same window depth, so every overlap is a depth tie, which GL_LESS gives to the triangle
// first in the mesh. Each triangle has corners of its own (and colours of its own), numbered
// in the order of the triangles (locality) or at random (none: the Renderer draws a copy in an
// order of its own, so the ties are met in another order).
TestScene overlapping_ties_scene(bool numbered_at_random) {
  TestScene s;
  constexpr std::uint32_t kTriangles = 20000;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> where(-1.0f, 1.0f), size(-0.25f, 0.25f), shade(0.1f, 0.9f);
  std::vector<std::uint32_t> number(3 * kTriangles);
  for (std::uint32_t v = 0; v < number.size(); ++v) number[v] = v;
  if (numbered_at_random) std::shuffle(number.begin(), number.end(), random);
  s.mesh.positions.resize(number.size());
  s.mesh.normals.assign(number.size(), Vec3{0, 0, 1});
  s.mesh.colors.resize(number.size());
  std::mt19937 same(11);  // the same triangles for both numberings
  for (std::uint32_t t = 0; t < kTriangles; ++t) {
    const Vec3 centre{where(same), where(same), 0};
    const Color color{shade(same), shade(same), shade(same)};
    std::array<std::uint32_t, 3> corners{};
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = number[3 * t + k];
      s.mesh.positions[v] = centre + Vec3{size(same), size(same), 0};
      s.mesh.colors[v] = color;
      corners[k] = v;
    }
    s.mesh.triangles.push_back(corners);
  }
  // Two materials, triangles in turn: each vertex's material (Gouraud's) is its triangle's.
  Material m;
  m.specular = {0.5f, 0.5f, 0.5f};
  m.shininess = 20;
  Material dull = m;
  dull.specular = {0.05f, 0.1f, 0.05f};
  dull.emissive = {0.1f, 0.0f, 0.2f};
  s.materials = {{m, VertexColors::ambient_and_diffuse}, {dull, VertexColors::ambient_and_diffuse}};
  for (std::uint32_t t = 0; t < kTriangles; ++t) s.mesh.triangle_materials.push_back(t % 2);
  Light light;
  light.position = {1, 1, 3};
  s.lights = {light};
  s.camera = {{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 30, 0.1f, 100};
  s.settings.width = 96, s.settings.height = 96;
  s.settings.cull = CullMode::none;  // random triangles face either way
  return s;
}

TEST(DrawOrder, TiesGoToTheTriangleFirstInTheMeshWhateverOrderItIsDrawnIn) {
  const TestScene in_order = overlapping_ties_scene(false);
  TestScene at_random = overlapping_ties_scene(true);
  for (int samples : {1, 3, 4})  // 3: the one-sample-at-a-time loop, not the lanes
    for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong, ShadingMode::flat})
      for (SimdTarget target : {SimdTarget::scalar, SimdTarget::automatic}) {
        TestScene reference = in_order;
        for (TestScene* s : {&reference, &at_random}) {
          s->settings.samples = samples;
          s->settings.shading = mode;
          s->settings.simd = target;
        }
        Renderer in_order_renderer, renderer;
        in_order_renderer.render(reference.input());
        const RenderOutput& expected = in_order_renderer.render(reference.input());
        ASSERT_FALSE(expected.stats.local_order);
        // A mesh's first frame is drawn in its own order, the next ones in the Renderer's.
        for (bool second : {false, true}) {
          const RenderOutput& drawn = renderer.render(at_random.input());
          ASSERT_EQ(drawn.stats.local_order, second);
          ASSERT_EQ(std::memcmp(drawn.color.pixels.data(), expected.color.pixels.data(),
                                expected.color.pixels.size() * sizeof(Color)), 0)
              << "mode " << int(mode) << ", " << samples << " samples, "
              << simd_target_name(target) << ", frame " << (second ? 2 : 1);
        }
      }
}

TEST(DrawOrder, ARendererDrawsTheMeshAsItIsNowNotAsTheOrderFoundIt) {
  // Gouraud too: its table of each vertex's material is kept for the mesh it draws, here the copy.
  for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud}) {
    TestScene s = overlapping_ties_scene(true);
    s.settings.color_format = ColorFormat::unorm8;
    s.settings.shading = mode;
    Renderer renderer;
    renderer.render(s.input());
    ASSERT_TRUE(renderer.render(s.input()).stats.local_order);
    // The same arrays, changed in place: positions moved, colours changed.
    for (Vec3& p : s.mesh.positions) p = Vec3{p.y * 0.8f, p.x * 0.8f, 0};
    for (Color& c : s.mesh.colors) c = Color{c.b, c.r, c.g};
    const Image8 expected = s.draw().color8;
    const RenderOutput& again = renderer.render(s.input());
    ASSERT_TRUE(again.stats.local_order);
    EXPECT_TRUE(again.color8.bytes == expected.bytes) << int(mode);
    // The triangles changed in place, without forget_meshes(): each takes its neighbour's first
    // corner. Drawn as they are now (as a new mesh: in its own order first).
    for (std::size_t t = 0; t + 1 < s.mesh.triangles.size(); t += 2)
      std::swap(s.mesh.triangles[t][0], s.mesh.triangles[t + 1][0]);
    const Image8 rewired = s.draw().color8;
    ASSERT_FALSE(rewired.bytes == expected.bytes);
    const RenderOutput& after = renderer.render(s.input());
    EXPECT_FALSE(after.stats.local_order);
    EXPECT_TRUE(after.color8.bytes == rewired.bytes) << int(mode);
    EXPECT_TRUE(renderer.render(s.input()).stats.local_order);
    EXPECT_TRUE(renderer.render(s.input()).color8.bytes == rewired.bytes) << int(mode);
  }
}

TEST(Render, ARendererSwitchedFromTwoSidedToOneSidedLightingLightsBackFacesOneSided) {
  // A Renderer keeps its vertex stage between frames: the back faces' colours of a two-sided
  // frame must not be used by the next, one-sided, one.
  TestScene s = varied_scene();
  s.camera = {{0, -3, 4}, {0, 0, 0}, {0, 1, 0}, 45, 0.1f, 100};  // under the floor: its back faces
  s.settings.shading = ShadingMode::gouraud;
  s.settings.cull = CullMode::none;
  const Image one_sided = s.draw().color;
  Renderer renderer;
  s.lighting.sides = Sides::two;
  const Image two_sided = renderer.render(s.input()).color;
  const std::size_t bytes = one_sided.pixels.size() * sizeof(Color);
  ASSERT_NE(std::memcmp(two_sided.pixels.data(), one_sided.pixels.data(), bytes), 0)
      << "the scene must show back faces";
  s.lighting.sides = Sides::one;
  const Image again = renderer.render(s.input()).color;
  EXPECT_EQ(std::memcmp(again.pixels.data(), one_sided.pixels.data(), bytes), 0);
}

TEST(Render, EverySimdTargetGivesTheSameImage) {
  // The kernels of every target do the same IEEE operations, so the images are identical; the
  // promise to users is weaker (at most 1/255 on 0.1% of pixels), the test holds the stronger one.
  // 8 and 16 samples: the lane kernels draw them on the wide targets and the one-sample-at-a-
  // time loop on the 4-lane ones, so the two coverage paths are checked against each other.
  TestScene s = varied_scene();
  for (int samples : {1, 4, 8, 16})
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
      s.settings.samples = samples;
      s.settings.shading = mode;
      s.settings.simd = SimdTarget::scalar;
      const Image reference = s.draw().color;
      for (SimdTarget target : supported_simd_targets()) {
        s.settings.simd = target;
        const RenderOutput out = s.draw();
        ASSERT_EQ(out.stats.simd, target);
        const Image& image = out.color;
        ASSERT_EQ(std::memcmp(image.pixels.data(), reference.pixels.data(),
                              reference.pixels.size() * sizeof(Color)), 0)
            << simd_target_name(target) << ", mode " << int(mode) << ", " << samples << " samples";
      }
    }
}

// Every shading mode at each of the sample counts, flat shading with either source of its
// colour: check() after they are set in s, with what to report if it fails.
template <class Check>
void for_each_resolve_case(TestScene& s, std::initializer_list<int> sample_counts, Check&& check) {
  for (int samples : sample_counts)
    for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong, ShadingMode::flat})
      for (FlatSource flat : {FlatSource::centroid, FlatSource::last_vertex}) {
        if (mode != ShadingMode::flat && flat != FlatSource::centroid) continue;
        s.settings.samples = samples;
        s.settings.shading = mode;
        s.lighting.flat = flat;
        s.settings.aovs = {};
        check("mode " + std::to_string(int(mode)) + ", flat source " + std::to_string(int(flat)) +
              ", " + std::to_string(samples) + " samples");
      }
}

TEST(Render, TheSpecialisedResolveGivesTheGeneralResolvesImage) {
  // Asking for an extra image sends a frame through the general resolve; the colour image must
  // not change, at one sample and at several (where edge pixels mix triangles). 2 samples take
  // whole_pixel_ids' plain loop, 4 its four-pixel one, 8 the SSE2 one. Flat shading with
  // either source of its colour.
  TestScene s = varied_scene();
  for_each_resolve_case(s, {1, 2, 4, 8}, [&](const std::string& what) {
    const Image specialised = s.draw().color;
    s.settings.aovs.normal = true;
    const Image general = s.draw().color;
    ASSERT_EQ(std::memcmp(specialised.pixels.data(), general.pixels.data(),
                          general.pixels.size() * sizeof(Color)), 0)
        << what;
  });
}

TEST(Render, ATileNoTriangleTouchesShowsTheBackgroundAsTheGeneralResolveDraws) {
  // The specialised and drawn-colour resolves write a tile with no triangle binned to it as the
  // background at once; the general resolve (an extra image asked for) goes through coverage.
  // A wide frame leaves the model's sides uncovered: a whole column of tiles at each end.
  TestScene s = varied_scene();
  s.settings.width = 640, s.settings.height = 160;
  s.settings.background = {0.25f, 0.5f, 0.75f};
  for (ColorFormat format : {ColorFormat::linear_float, ColorFormat::unorm8}) {
    s.settings.color_format = format;
    for_each_resolve_case(s, {1, 4}, [&](const std::string& what) {
      const RenderOutput specialised = s.draw();
      s.settings.aovs.normal = true;
      const RenderOutput general = s.draw();
      if (format == ColorFormat::linear_float) {
        for (int y = 0; y < raster::kTileSize; ++y)
          for (int x = 0; x < raster::kTileSize; ++x)
            ASSERT_TRUE(general.color.at(x, y) == s.settings.background) << what << ": tile 0 covered";
        ASSERT_EQ(std::memcmp(specialised.color.pixels.data(), general.color.pixels.data(),
                              general.color.pixels.size() * sizeof(Color)), 0)
            << what;
      } else {
        EXPECT_EQ(general.color8.row(0)[0], to_unorm8(s.settings.background.r)) << what;
        ASSERT_TRUE(specialised.color8.bytes == general.color8.bytes) << what << ", 8 bits";
      }
    });
  }
}

TEST(Render, FourSamplesGroupAsOneByOne) {
  // Every pattern of four samples over four triangles and the background: group_samples' form
  // for four samples must give the groups of the one-by-one loop, in the same order (the
  // resolve adds their colours in that order).
  const std::vector<std::array<int, 2>> offsets = raster::sample_offsets(4);
  const std::uint32_t choices[] = {7, 8, 9, 10, raster::kNoTriangle};
  std::array<raster::SampleGroup, raster::kMaxSamples> fast, plain;
  for (int pattern = 0; pattern < 5 * 5 * 5 * 5; ++pattern) {
    std::uint32_t ids[4];
    for (int s = 0, p = pattern; s < 4; ++s, p /= 5) ids[s] = choices[p % 5];
    const int count = raster::group_samples(ids, offsets, fast);
    ASSERT_EQ(count, raster::group_samples_one_by_one(ids, offsets, plain))
        << "pattern " << pattern;
    for (int g = 0; g < count; ++g) {
      ASSERT_EQ(fast[g].triangle, plain[g].triangle) << "pattern " << pattern << ", group " << g;
      ASSERT_EQ(fast[g].count, plain[g].count) << "pattern " << pattern << ", group " << g;
      ASSERT_EQ(fast[g].sum_x, plain[g].sum_x) << "pattern " << pattern << ", group " << g;
      ASSERT_EQ(fast[g].sum_y, plain[g].sum_y) << "pattern " << pattern << ", group " << g;
    }
  }
}

TEST(Render, EightBitOutputIsTheFloatImageConverted) {
  // Every byte of a ColorFormat::unorm8 image must be to_unorm8 of the float image's value,
  // through both resolves (an extra image sends a frame through the general one), at one
  // sample, at 2 and 4 and at 3 (not a power of two: general), flat shading with either source
  // of its colour. The specialised resolve writes the bytes itself, run by run (Phong's after
  // the lighting kernel, in the order of the pieces of its rows); the general one converts the
  // tile's colours.
  TestScene s = varied_scene();
  s.settings.width = 150, s.settings.height = 97;  // partial tiles on the right and bottom
  for_each_resolve_case(s, {1, 2, 3, 4}, [&](const std::string& what_case) {
    for (bool with_normals : {false, true}) {
      s.settings.aovs.normal = with_normals;
      s.settings.color_format = ColorFormat::linear_float;
      const RenderOutput floats = s.draw();
      s.settings.color_format = ColorFormat::unorm8;
      const RenderOutput bytes = s.draw();
      const std::string what = what_case + (with_normals ? ", with normals" : "");
      ASSERT_TRUE(bytes.color.pixels.empty()) << what;
      ASSERT_EQ(bytes.color8.width, s.settings.width) << what;
      const Image8 expected = to_unorm8(floats.color);
      ASSERT_TRUE(bytes.color8.bytes == expected.bytes) << what;
      if (with_normals) {
        ASSERT_EQ(std::memcmp(bytes.normal->pixels.data(), floats.normal->pixels.data(),
                              floats.normal->pixels.size() * sizeof(Color)), 0)
            << what;
      }
    }
  });
}

TEST(Render, LargeTrianglesGiveTheSameImageOnEverySimdTarget) {
  // At this size the floor's triangles are too large for 32-bit edge lanes (narrow_edges is
  // false), so the 64-bit lanes draw them; at 8 samples the 4-lane targets draw them one sample
  // at a time instead.
  TestScene s = varied_scene();
  s.settings.width = 1800, s.settings.height = 1200;
  s.settings.shading = ShadingMode::gouraud;
  {
    const SetUpScene set_up(s);
    int wide = 0;
    for (int c = 0; c < set_up.setups.chunk_count; ++c)
      for (const raster::TriangleSetup& t : set_up.setups.chunks[std::size_t(c)].setups())
        wide += !t.narrow_edges;
    ASSERT_GT(wide, 0);
  }
  for (int samples : {1, 8}) {
    s.settings.samples = samples;
    s.settings.simd = SimdTarget::scalar;
    const Image reference = s.draw().color;
    for (SimdTarget target : supported_simd_targets()) {
      s.settings.simd = target;
      const Image image = s.draw().color;
      ASSERT_EQ(std::memcmp(image.pixels.data(), reference.pixels.data(),
                            reference.pixels.size() * sizeof(Color)), 0)
          << simd_target_name(target) << ", " << samples << " samples";
    }
  }
}

// Triangles that each reach in front of the near plane, which cuts every one into two pieces;
// with `hidden_after_each` triangles behind the camera (clipped away whole) after each of them.
TestScene near_plane_crossings(int count, int hidden_after_each) {
  TestScene s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> spread(-0.4f, 0.4f);
  auto add = [&](Vec3 a, Vec3 b, Vec3 c) {
    const auto base = std::uint32_t(s.mesh.positions.size());
    for (const Vec3& p : {a, b, c}) s.mesh.positions.push_back(p), s.mesh.normals.push_back({0, 0, 1});
    s.mesh.triangles.push_back({base, base + 1, base + 2});
  };
  for (int i = 0; i < count; ++i) {
    const float x = spread(rng), y = spread(rng);
    add({x, y, -1}, {x + 0.06f, y + 0.01f, -1}, {0.05f * (x + 0.01f), 0.05f * (y + 0.06f), -0.05f});
    for (int h = 0; h < hidden_after_each; ++h) add({x, y, 1}, {x + 0.03f, y, 1}, {x, y + 0.03f, 1});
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
                          expected.pixels.size() * sizeof(Color)), 0)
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
      raster::raster_lanes(target).project_vertices(&positions.data()->x, begin, std::min(n, begin + step),
                                                    &frame.clip_from_world.columns[0].x, frame.viewport,
                                                    code.data(), screen.data());
    for (std::size_t v = 0; v < n; ++v) {
      const std::string what = std::string(simd_target_name(target)) + ", vertex " + std::to_string(v);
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
              if (raster::setup_triangle(v.screen[tri[0]], v.screen[tri[1]], v.screen[tri[2]], nullptr,
                                         i, set_up.frame.viewport, cull, t, corners))
                expected.push_back(t);
            }
            const int count = lanes.setup_unclipped(mesh.triangles.data()->data(), first, v.outcode.data(),
                                                v.screen.data(), set_up.frame.viewport,
                                                cull != CullMode::front, cull != CullMode::back, out.data());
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
  // planes_of_unclipped against setup_planes on every target, for the planes each mode interpolates:
  // Phong (positions, normals and the mesh's colours), Gouraud lit on both sides (the lit
  // colours, from the back ones for triangles facing away), flat.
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
                           raster::corners_of_unclipped(whole[k], s.mesh, set_up.vertices), &expected[k * stride]);
      facing_away += whole[k].facing == Facing::back;
    }
    for (SimdTarget target : supported_simd_targets()) {
      std::vector<float> planes(expected.size(), -1);
      // In uneven batches, so that some end part way through a group of lanes.
      for (std::size_t first = 0, batch = 1; first < whole.size(); first += batch, batch = batch % 23 + 1) {
        const int count = int(std::min(batch, whole.size() - first));
        raster::raster_lanes(target).planes_of_unclipped(&whole[first], count, s.mesh.triangles.data()->data(),
                                                  set_up.vertices.screen.data(), sources, int(stride),
                                                  &planes[first * stride]);
      }
      for (std::size_t k = 0; k < whole.size(); ++k)
        ASSERT_EQ(std::memcmp(&planes[k * stride], &expected[k * stride], stride * sizeof(float)), 0)
            << simd_target_name(target) << ", mode " << int(mode) << ", triangle " << whole[k].triangle;
      compared += int(whole.size());
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(facing_away, 100);
}

TEST(Render, GouraudMarksForLightingTheVerticesOfTheTrianglesSetUpAndNoOthers) {
  // The back half of a sphere is culled, so its vertices are not in use and not lit; every
  // vertex of a triangle drawn is.
  TestScene s;
  s.mesh = make_sphere(1, 40);
  s.materials = {{white_diffuse()}};
  s.lights = {directional_light({0, 0, -1})};
  s.camera = {{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45, 0.1f, 100};
  s.settings.width = 200, s.settings.height = 150;
  s.settings.shading = ShadingMode::gouraud;
  s.settings.cull = CullMode::back;
  const SetUpScene set_up(s);
  const raster::VertexStage& v = set_up.vertices;
  std::vector<bool> drawn(s.mesh.positions.size(), false);
  for (int c = 0; c < set_up.setups.chunk_count; ++c)
    for (const raster::TriangleSetup& t : set_up.setups.chunks[std::size_t(c)].setups())
      for (std::uint32_t k : s.mesh.triangles[t.triangle]) drawn[k] = true;
  std::size_t in_use = 0, used = 0;
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    ASSERT_EQ(bool(v.in_use[k]), bool(drawn[k])) << "vertex " << k;
    in_use += v.in_use[k] != 0;
    used += drawn[k];
  }
  EXPECT_GT(used, drawn.size() / 5);  // from 3 radii away a third of the sphere faces the camera
  EXPECT_LT(in_use, drawn.size() / 2) << "the back half should not be in use";
}

TEST(Probe, AgreesWithTheRenderedPixelInEveryModeOnEveryPixel) {
  // What `phong explain` shows (probe_pixel, then explain_lighting for Phong) is the pixel the
  // renderer drew, bit for bit, at the covered pixels of a varied scene (every other pixel:
  // each probe runs the frame's geometry stages again).
  TestScene s = varied_scene();
  s.settings.width = 64, s.settings.height = 40;
  for (Profile profile : {Profile::notes, Profile::opengl})
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
      s.lighting = profile_options(profile);
      s.settings.shading = mode;
      const Image image = s.draw().color;
      const DrawInput input = s.input();
      int covered = 0;
      for (int y = 0; y < s.settings.height; y += 2)
        for (int x = y % 4 / 2; x < s.settings.width; x += 2) {
          PixelProbe probe = probe_pixel(input, x, y);
          if (!probe.covered) {
            ASSERT_EQ(image.at(x, y), s.settings.background);
            continue;
          }
          ++covered;
          Color expected = probe.flat;
          if (mode == ShadingMode::gouraud) expected = probe.gouraud;
          if (mode == ShadingMode::phong) {
            expected = explain_lighting(surface_point_of(probe), eye_of(s.camera),
                                        probe.material.material, s.lights, s.lighting).color;
          }
          ASSERT_EQ(image.at(x, y), expected) << "pixel " << x << "," << y << " mode " << int(mode);
        }
      EXPECT_GT(covered, s.settings.width * s.settings.height / 12);
    }
}

}  // namespace
}  // namespace phong
