// Textured materials through the renderer: how a texel enters each shading under each rule set,
// and that a textured frame keeps the renderer's promises (the same bits for every thread count
// and SIMD target).
#include "texturing.hpp"
#include "test_scene.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::TestScene;
using testing::varied_scene;

// A texture of one colour (8 x 8, so it has a mip chain).
std::shared_ptr<const Texture> flat_texture(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < 64; ++i) rgba.insert(rgba.end(), {r, g, b, 255});
  return std::make_shared<const Texture>(make_texture(8, 8, rgba));
}

// A 64 x 64 picture of colour stripes and a checker, so every filter and level shows.
std::shared_ptr<const Texture> picture() {
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      rgba.insert(rgba.end(), {std::uint8_t(4 * x), std::uint8_t(4 * y),
                               std::uint8_t((x / 4 + y / 4) % 2 ? 230 : 40), 255});
  return std::make_shared<const Texture>(make_texture(64, 64, rgba));
}

TextureMap map_of(std::shared_ptr<const Texture> texture) {
  return {std::move(texture), {}, {3, 3}, {0, 0}, "test"};
}

bool same_bits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin(),
                    [](const Color& x, const Color& y) { return x == y; });
}

TEST(Texturing, AWhiteMapChangesNoBitWhereTheTexelOnlyMultiplies) {
  for (Profile profile : {Profile::notes, Profile::opengl})
    for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud, ShadingMode::flat}) {
      // Flat and Gouraud under the notes' rule add the texel's parts apart (textured_color):
      // other sums, other last bits.
      if (profile == Profile::notes && mode != ShadingMode::phong) continue;
      TestScene s = varied_scene();
      s.lighting = profile_options(profile);
      s.settings.shading = mode;
      const Image plain = s.draw().color;
      for (SurfaceMaterial& m : s.materials) m.maps.diffuse = map_of(flat_texture(255, 255, 255));
      EXPECT_TRUE(same_bits(s.draw().color, plain))
          << "profile " << int(profile) << ", mode " << int(mode);
    }
}

TEST(Texturing, UnderTheNotesATexelIsTheReflectanceBeforeLighting) {
  // A grey texel T under the notes' rule is rho_a T and rho_d T: the image of the material with
  // those reflectances, bit for bit; the specular term is not scaled.
  TestScene s = varied_scene();
  s.materials[1].vertex_colors = VertexColors::ignored;
  const auto grey = flat_texture(128, 128, 128);
  const float t = sample_texture(*grey, {}, 0.5f, 0.5f, 0).color.r;
  TestScene scaled = s;
  for (SurfaceMaterial& m : scaled.materials) {
    m.material.ambient = m.material.ambient * t;
    m.material.diffuse = m.material.diffuse * t;
  }
  for (SurfaceMaterial& m : s.materials) m.maps.diffuse = map_of(grey);
  EXPECT_TRUE(same_bits(s.draw().color, scaled.draw().color));
}

TEST(Texturing, UnderOpenGLATexelMultipliesTheLitColourSpecularIncluded) {
  for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud, ShadingMode::flat}) {
    TestScene s = varied_scene();
    s.lighting = profile_options(Profile::opengl);
    s.settings.shading = mode;
    const Image plain = s.draw().color;
    const auto texture = flat_texture(51, 102, 204);
    for (SurfaceMaterial& m : s.materials) m.maps.diffuse = map_of(texture);
    const Image textured = s.draw().color;
    const Color t = sample_texture(*texture, {}, 0.5f, 0.5f, 0).color;
    for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
      if (plain.pixels[i] == s.settings.background) continue;
      for (std::size_t k = 0; k < 3; ++k)
        ASSERT_EQ(textured.pixels[i][k], plain.pixels[i][k] * t[k]) << "pixel " << i;
    }
  }
}

TEST(Texturing, SeparateSpecularAddsTheSpecularTermAfterTheTexel) {
  // With a black texel the diffuse and ambient light is gone and the highlight stays, whole.
  TestScene s = varied_scene();
  s.lighting = profile_options(Profile::opengl);
  s.lighting.specular_color = SpecularColor::separate;
  for (SurfaceMaterial& m : s.materials) m.maps.diffuse = map_of(flat_texture(0, 0, 0));
  s.settings.aovs.specular = true;
  const RenderOutput out = s.draw();
  float brightest = 0;
  for (std::size_t i = 0; i < out.color.pixels.size(); ++i) {
    const Color& specular = out.specular->pixels[i];
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_FLOAT_EQ(out.color.pixels[i][k], std::min(specular[k], 1.0f)) << "pixel " << i;
      brightest = std::max(brightest, out.color.pixels[i][k]);
    }
  }
  EXPECT_GT(brightest, 0.5f);  // the highlight is there
}

// Under both rules and in every shading, the image of one thread on the scalar target.
void expect_the_same_for_every_thread_count_and_target(TestScene s) {
  for (Profile profile : {Profile::notes, Profile::opengl})
    for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud, ShadingMode::flat}) {
      s.lighting = profile_options(profile);
      s.settings.shading = mode;
      s.settings.threads = 1;
      s.settings.simd = SimdTarget::scalar;
      const Image reference = s.draw().color;
      for (SimdTarget target : supported_simd_targets())
        for (int threads : {1, 3}) {
          s.settings.simd = target, s.settings.threads = threads;
          EXPECT_TRUE(same_bits(s.draw().color, reference))
              << simd_target_name(target) << ", " << threads << " threads, mode " << int(mode);
        }
    }
}

TEST(Texturing, ATexturedFrameIsTheSameForEveryThreadCountAndSimdTarget) {
  TestScene s = varied_scene();
  for (SurfaceMaterial& m : s.materials) m.maps.diffuse = map_of(picture());
  expect_the_same_for_every_thread_count_and_target(s);
}

// Ambient, specular and emissive maps scale their reflectance before lighting under every
// rule. A white one changes no bit in Phong shading, where the texel is the reflectance's factor.
TEST(Texturing, AWhiteAmbientSpecularOrEmissiveMapChangesNoBitInPhongShading) {
  for (Profile profile : {Profile::notes, Profile::opengl})
    for (MapSlot slot : {MapSlot::ambient, MapSlot::specular, MapSlot::emissive}) {
      TestScene s = varied_scene();
      s.lighting = profile_options(profile);
      for (SurfaceMaterial& m : s.materials) m.material.emissive = {0.1f, 0.05f, 0};
      const Image plain = s.draw().color;
      for (SurfaceMaterial& m : s.materials) m.maps[slot] = map_of(flat_texture(255, 255, 255));
      EXPECT_TRUE(same_bits(s.draw().color, plain))
          << "profile " << int(profile) << ", " << map_slot_name(slot);
    }
}

// A grey texel T of such a map is the material with that reflectance times T: bit for bit in
// Phong shading (the kernel lights each point with it). Flat and Gouraud light without it and
// the texel meets the term after (textured_color), from terms interpolated as the term images
// are: the sum of the scaled material's term images, within rounding of the sums (no clamping,
// so the sums before and after the texel are the same numbers).
TEST(Texturing, AnAmbientSpecularOrEmissiveTexelScalesItsReflectance) {
  const auto grey = flat_texture(128, 128, 128);
  const float t = sample_texture(*grey, {}, 0.5f, 0.5f, 0).color.r;
  for (Profile profile : {Profile::notes, Profile::opengl})
    for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud, ShadingMode::flat})
      for (MapSlot slot : {MapSlot::ambient, MapSlot::specular, MapSlot::emissive}) {
        TestScene s = varied_scene();
        s.materials[1].vertex_colors = VertexColors::ignored;
        s.lighting = profile_options(profile);
        s.lighting.clamp = ColorClamp::none;
        s.settings.shading = mode;
        for (SurfaceMaterial& m : s.materials) m.material.emissive = {0.1f, 0.05f, 0.2f};
        TestScene scaled = s;
        for (SurfaceMaterial& m : scaled.materials)
          reflectance_of(m.material, slot) = reflectance_of(m.material, slot) * t;
        for (SurfaceMaterial& m : s.materials) m.maps[slot] = map_of(grey);
        const Image textured = s.draw().color;
        const std::string what = "profile " + std::to_string(int(profile)) + ", mode " +
                                 std::to_string(int(mode)) + ", " + map_slot_name(slot);
        if (mode == ShadingMode::phong) {
          EXPECT_TRUE(same_bits(textured, scaled.draw().color)) << what;
          continue;
        }
        AovSelection& terms = scaled.settings.aovs;
        terms.emissive = terms.ambient = terms.diffuse = terms.specular = true;
        const RenderOutput expected = scaled.draw();
        float worst = 0;
        for (std::size_t i = 0; i < textured.pixels.size(); ++i)
          for (std::size_t k = 0; k < 3; ++k) {
            const float sum = expected.emissive->pixels[i][k] + expected.ambient->pixels[i][k] +
                              expected.diffuse->pixels[i][k] + expected.specular->pixels[i][k];
            if (expected.color.pixels[i] != s.settings.background)
              worst = std::max(worst, std::abs(textured.pixels[i][k] - sum));
          }
        EXPECT_LT(worst, 1e-6f) << what;  // values up to about 2.2: a few units in the last place
      }
}

// With an ambient map the diffuse map scales rho_d alone under the notes' rule: a black ambient
// map takes the ambient light away, and the image is the material's with rho_a = 0 and rho_d T.
TEST(Texturing, AnAmbientMapTakesRhoAFromTheDiffuseMapUnderTheNotes) {
  TestScene s = varied_scene();
  s.materials[1].vertex_colors = VertexColors::ignored;
  const auto grey = flat_texture(128, 128, 128);
  const float t = sample_texture(*grey, {}, 0.5f, 0.5f, 0).color.r;
  TestScene scaled = s;
  for (SurfaceMaterial& m : scaled.materials) {
    m.material.ambient = {};
    m.material.diffuse = m.material.diffuse * t;
  }
  for (SurfaceMaterial& m : s.materials) {
    m.maps.diffuse = map_of(grey);
    m.maps.ambient = map_of(flat_texture(0, 0, 0));
  }
  EXPECT_TRUE(same_bits(s.draw().color, scaled.draw().color));
}

TEST(Texturing, FramesWithEveryKindOfMapAreTheSameForEveryThreadCountAndSimdTarget) {
  TestScene s = varied_scene();
  for (SurfaceMaterial& m : s.materials) {
    m.material.emissive = {0.1f, 0.05f, 0.2f};
    m.maps.diffuse = map_of(picture());
    m.maps.specular = map_of(picture());
    m.maps.specular.scale = {1, 2};
    m.maps.emissive = map_of(picture());
    m.maps.emissive.offset = {0.5f, 0.25f};
    m.maps.normal = map_of(picture());
    m.maps.normal_strength = 0.5f;
  }
  expect_the_same_for_every_thread_count_and_target(s);
}

// A normal map turns the normal in the tangent frame: on a plane facing +y whose s runs along +x
// (its tangent), lit from +x at a grazing angle, a map tilting the normals towards +x lights it
// more than the plain plane, one tilting them towards -x less, under Phong shading; flat and
// Gouraud shading do not apply it.
TEST(Texturing, ANormalMapTiltsTheNormalInTheTangentFrame) {
  TestScene s;
  s.mesh = make_plane(2, 4);
  s.camera = testing::looking_down(2, 53.13f);
  s.settings.width = s.settings.height = 32;
  s.materials[0].material = testing::white_diffuse();
  s.lights = {testing::directional_light(normalize_or_zero(Vec3{-1, -0.3f, 0}))};
  auto mean_red = [&](const std::shared_ptr<const Texture>& map, ShadingMode mode) {
    s.settings.shading = mode;
    s.materials[0].maps.normal = map ? map_of(map) : TextureMap{};
    const Image image = s.draw().color;
    double sum = 0;
    for (const Color& c : image.pixels) sum += c.r;
    return sum / double(image.pixels.size());
  };
  const auto towards_plus_x = flat_texture(200, 128, 200),
             towards_minus_x = flat_texture(56, 128, 200);
  const double plain = mean_red(nullptr, ShadingMode::phong);
  EXPECT_GT(mean_red(towards_plus_x, ShadingMode::phong), plain + 0.1);
  EXPECT_LT(mean_red(towards_minus_x, ShadingMode::phong), plain - 0.1);
  EXPECT_EQ(mean_red(towards_plus_x, ShadingMode::gouraud),
            mean_red(nullptr, ShadingMode::gouraud));
  // The probe gives the mapped normal: (2 T - 1) in the frame (+x, -z, +y), made unit.
  s.settings.shading = ShadingMode::phong;
  s.materials[0].maps.normal = map_of(towards_plus_x);
  const PixelProbe probe = probe_pixel(s.input(), 16, 16);
  ASSERT_TRUE(probe.covered && probe.normal_map);
  const Color t = probe.normal_map->texel.color;
  const Vec3 expected = normalize_or_zero(Vec3{2 * t.r - 1, 2 * t.b - 1, -(2 * t.g - 1)});
  EXPECT_NEAR(probe.normal.x, expected.x, 1e-5f);
  EXPECT_NEAR(probe.normal.y, expected.y, 1e-5f);
  EXPECT_NEAR(probe.normal.z, expected.z, 1e-5f);
}

TEST(Texturing, TheProbeReportsTheInterpolatedUv) {
  // A 2 x 2 plane filling the view from above: uv (x + 1) / 2 and (1 - z) / 2 at each point.
  TestScene s;
  s.mesh = make_plane(2, 1);
  s.camera = testing::looking_down(2, 53.13f);  // tan(26.565 deg) = 1/2: the plane's edges
  s.settings.width = s.settings.height = 64;
  const PixelProbe probe = probe_pixel(s.input(), 48, 16);
  ASSERT_TRUE(probe.covered);
  const Vec3 p = probe.position;
  EXPECT_NEAR(probe.uv.x, (p.x + 1) / 2, 1e-5f);
  EXPECT_NEAR(probe.uv.y, (1 - p.z) / 2, 1e-5f);
  EXPECT_GT(probe.uv.x, 0.5f);  // right of centre
  EXPECT_GT(probe.uv.y, 0.5f);  // above the centre: -z
}

TEST(Texturing, TheUvAndAlbedoImagesShowTheCoordinatesAndTheTexturedReflectance) {
  TestScene s;
  s.mesh = make_plane(2, 1);
  s.camera = testing::looking_down(2, 53.13f);
  s.settings.width = s.settings.height = 32;
  s.materials[0].material.diffuse = {0.5f, 1, 1};
  const auto texture = flat_texture(255, 128, 0);
  s.materials[0].maps.diffuse = map_of(texture);
  s.settings.aovs.uv = s.settings.aovs.albedo = true;
  const RenderOutput out = s.draw();
  ASSERT_TRUE(out.uv && out.albedo);
  const Color texel = sample_texture(*texture, {}, 0.5f, 0.5f, 0).color;
  for (int y = 0; y < 32; y += 5)
    for (int x = 0; x < 32; x += 5) {
      const PixelProbe probe = probe_pixel(s.input(), x, y);
      ASSERT_TRUE(probe.covered);
      EXPECT_EQ(out.uv->at(x, y), (Color{probe.uv.x, probe.uv.y, 0}));
      EXPECT_EQ(out.albedo->at(x, y), (Color{0.5f, 1, 1} * texel));
    }
  EXPECT_LT(out.uv->at(1, 30).r, 0.1f);  // bottom left: s near 0, t near 0
  EXPECT_LT(out.uv->at(1, 30).g, 0.1f);
}

TEST(Texturing, AMinifiedMapIsFilteredFromItsSmallerLevels) {
  // Far off, the checker's stripes average out: trilinear gives a smoother image than nearest,
  // which aliases. Measured as the mean difference between neighbouring pixels in the far half.
  TestScene s;
  s.mesh = make_plane(40, 8);
  s.materials[0].material = testing::white_diffuse();
  s.lights = {testing::directional_light({0, -1, 0})};
  s.camera = {{0, 0.5f, 20}, {0, 0, -20}, {0, 1, 0}, 40, 0.1f, 100};
  s.settings.width = 160, s.settings.height = 120;
  auto roughness = [&](TextureFilter filter) {
    TextureMap map = map_of(picture());
    map.scale = {40, 40};
    map.sampler.filter = filter;
    s.materials[0].maps.diffuse = map;
    const Image image = s.draw().color;
    double sum = 0;
    int count = 0;
    for (int y = 62; y < 70; ++y)
      for (int x = 1; x < image.width; ++x, ++count)
        sum += std::abs(image.at(x, y).b - image.at(x - 1, y).b);
    return sum / count;
  };
  EXPECT_LT(roughness(TextureFilter::trilinear), 0.5 * roughness(TextureFilter::nearest));
}

}  // namespace
}  // namespace phong
