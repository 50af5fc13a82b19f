#include "phong/raster/render.hpp"

#include "pipeline.hpp"
#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <thread>

namespace phong {
namespace {

using namespace testing;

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
    EXPECT_FLOAT_EQ(image.at(x, 59).r, 1.0f) << x;  // floor right under the camera
    EXPECT_FLOAT_EQ(image.at(x, 0).r, 0.25f) << x;  // sky
  }
}

TEST(Render, GivesTheSameImageForEveryThreadCount) {
  TestScene s;
  s.mesh = sphere_on_floor(64, 16);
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
                            reference.color.pixels.size() * sizeof(Color)),
                0)
          << threads << " threads, mode " << int(mode);
      ASSERT_EQ(std::memcmp(reference.diffuse->pixels.data(), other.diffuse->pixels.data(),
                            reference.diffuse->pixels.size() * sizeof(Color)),
                0);
    }
  }
}

// A frame whose setups would outgrow RenderSettings::setup_memory is set up and drawn in bands
// of tile rows: each tile must get the same setups in the same order, so the same image.
TEST(Render, GivesTheSameImageDrawnInBandsOfTileRows) {
  TestScene s = varied_scene();
  // A blended material on part of the floor, drawn over the tiles after the opaque ones.
  s.materials.push_back(s.materials[1]);
  s.materials[2].alpha = {AlphaMode::blend, 0.5f};
  for (std::size_t t = s.mesh.triangles.size() - 60; t < s.mesh.triangles.size(); ++t)
    s.mesh.triangle_materials[t] = 2;
  s.camera.eye = {0, 0.2f, 2.6f};  // the floor reaches behind the eye: clipped pieces too
  s.settings.height = 200;         // four tile rows, the last not whole
  s.settings.threads = 2;
  s.settings.aovs.diffuse = true;
  for_each_resolve_case(s, {1, 4}, [&](const std::string& what) {
    s.lighting.sides = s.settings.shading == ShadingMode::gouraud ? Sides::two : Sides::one;
    s.settings.aovs.diffuse = true;
    s.settings.setup_memory = RenderSettings{}.setup_memory;
    const RenderOutput whole = s.draw();
    ASSERT_EQ(whole.stats.bands, 1) << what;
    // One byte: a band a tile row (each has setups). Room for the setups of a quarter of the
    // mesh's triangles (their planes not counted), which is banded from twice that: two bands
    // or more.
    const std::size_t quarter = whole.stats.triangles_in * sizeof(raster::TriangleSetup) / 4;
    for (std::size_t memory : {std::size_t(1), quarter}) {
      s.settings.setup_memory = memory;
      const RenderOutput banded = s.draw();
      if (memory == 1)
        EXPECT_EQ(banded.stats.bands, 4) << what;
      else
        EXPECT_GE(banded.stats.bands, 2) << what;
      EXPECT_EQ(banded.stats.triangles_drawn, whole.stats.triangles_drawn) << what;
      ASSERT_EQ(std::memcmp(banded.color.pixels.data(), whole.color.pixels.data(),
                            whole.color.pixels.size() * sizeof(Color)),
                0)
          << what << ", setup memory " << memory;
      ASSERT_EQ(std::memcmp(banded.diffuse->pixels.data(), whole.diffuse->pixels.data(),
                            whole.diffuse->pixels.size() * sizeof(Color)),
                0)
          << what << ", setup memory " << memory;
    }
  });
}

TEST(Render, DrawsASmallFrameOnOneThreadByDefaultAndALargeOneOnEveryCore) {
  TestScene s;
  s.mesh = sphere_on_floor(32, 4);
  s.lights = {directional_light({0, -1, 0})};
  s.camera = looking_down(4, 60);
  // 640x360 at 4 samples is under the threshold ...
  s.settings.width = 640, s.settings.height = 360, s.settings.samples = 4;
  ASSERT_LT(640 * 360 * 4, kThreadedSamples);
  EXPECT_EQ(s.draw().stats.threads, 1);
  // ... 1280x720 at 4 samples over it: one thread per hardware thread.
  s.settings.width = 1280, s.settings.height = 720;
  const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(s.draw().stats.threads, hardware);
  // A count asked for is the count used.
  s.settings.width = 64, s.settings.height = 36, s.settings.threads = 3;
  EXPECT_EQ(s.draw().stats.threads, 3);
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
                          reference.pixels.size() * sizeof(Color)),
              0)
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
  // The coverage kernels lay a pixel's samples out in each target's lanes differently (16
  // samples: a pixel a group on AVX-512, over four groups on the 4-lane targets; 3: groups with
  // idle lanes), so the layouts are checked against each other.
  TestScene s = varied_scene();
  for (int samples : {1, 3, 4, 8, 16, 64})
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
                              reference.pixels.size() * sizeof(Color)),
                  0)
            << simd_target_name(target) << ", mode " << int(mode) << ", " << samples << " samples";
      }
    }
}

TEST(Render, EightBitOutputIsTheFloatImageConverted) {
  // Every byte of a ColorFormat::unorm8 image must be to_unorm8 of the float image's value (of
  // a ColorFormat::srgb8 one, srgb8_of_linear of it),
  // through both resolves (an extra image sends a frame through the general one), at one
  // sample, at 2 and 4 and at 3 (not a power of two: general), flat shading with either source
  // of its colour. The specialised resolve writes the bytes itself, run by run (Phong's after
  // the lighting kernel, in the order of the pieces of its rows); the general one converts the
  // tile's colours.
  TestScene s = varied_scene();
  s.settings.width = 150, s.settings.height = 97;  // partial tiles on the right and bottom
  for_each_resolve_case(s, {1, 2, 3, 4}, [&](const std::string& what_case) {
    for (bool with_normals : {false, true})
      for (ColorEncoding encoding : {ColorEncoding::linear, ColorEncoding::srgb}) {
        s.settings.aovs.normal = with_normals;
        s.settings.color_format = ColorFormat::linear_float;
        const RenderOutput floats = s.draw();
        s.settings.color_format =
            encoding == ColorEncoding::srgb ? ColorFormat::srgb8 : ColorFormat::unorm8;
        const RenderOutput bytes = s.draw();
        const std::string what = what_case + (with_normals ? ", with normals" : "") +
                                 (encoding == ColorEncoding::srgb ? ", sRGB" : "");
        ASSERT_TRUE(bytes.color.pixels.empty()) << what;
        ASSERT_EQ(bytes.color8.width, s.settings.width) << what;
        const Image8 expected = to_unorm8(floats.color, encoding);
        ASSERT_TRUE(bytes.color8.bytes == expected.bytes) << what;
        if (with_normals) {
          ASSERT_EQ(std::memcmp(bytes.normal->pixels.data(), floats.normal->pixels.data(),
                                floats.normal->pixels.size() * sizeof(Color)),
                    0)
              << what;
        }
      }
  });
}

TEST(Render, LargeTrianglesGiveTheSameImageOnEverySimdTarget) {
  // At this size the floor's triangles are too large for 32-bit edge lanes (narrow_edges is
  // false), so the 64-bit lanes draw them; at 8 samples the 4-lane targets split a pixel's
  // samples over two groups.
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
                            reference.pixels.size() * sizeof(Color)),
                0)
          << simd_target_name(target) << ", " << samples << " samples";
    }
  }
}

}  // namespace
}  // namespace phong
