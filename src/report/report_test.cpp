#include "phong/report/report.hpp"

#include "phong/image/image.hpp"
#include "phong/math/numbers.hpp"
#include "phong/scene/builtin.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <set>

namespace phong::report {
namespace {

using nlohmann::json;

TEST(NumberText, IsTheShortestFormOfTheFloat) {
  EXPECT_EQ(format_number(0.1f), "0.1");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(tidy_number(double(0.1f)), 0.1);
  EXPECT_EQ(format_numbers(std::vector<double>{1, 0.5}), "(1, 0.5)");
}

TEST(InverseLerpReport, GivesTheNotesWorkedExample) {
  // The notes: x1 = (1,0), x2 = (4,1), u = (0,0) gives alpha = -3/10, closest (1/10, -3/10).
  auto a = inverse_lerp_vectors({1, 0}, {4, 1}, {0, 0});
  ASSERT_TRUE(a.ok());
  json j = json::parse(inverse_lerp_json(a.value()));
  EXPECT_EQ(j["alpha"].get<double>(), -0.3);
  EXPECT_EQ(j["closest"], json::parse("[0.1, -0.3]"));
  EXPECT_FALSE(j.contains("degenerate"));
}

TEST(InverseLerpReport, NamesTheDegenerateSegment) {
  json j = json::parse(inverse_lerp_json(inverse_lerp_vectors({1, 1}, {1, 1}, {3, 0}).value()));
  EXPECT_EQ(j["alpha"].get<double>(), 0);
  EXPECT_TRUE(j.contains("degenerate"));
}

TEST(InterpolationReport, RejectsMismatchedDimensionsNamingTheArgument) {
  auto a = lerp_vectors({1, 0}, {1, 0, 0}, 0.5);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().message, "x2 has 3 components but x1 has 2");
  auto b = barycentric_vectors({0}, {1}, {2}, {0});
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().message, "a has 1 components; expected 2 to 3");
}

TEST(BarycentricReport, PutsTheCentroidInside) {
  auto b = barycentric_vectors({0, 0}, {3, 0}, {0, 3}, {1, 1});
  ASSERT_TRUE(b.ok());
  json j = json::parse(barycentric_json(b.value()));
  EXPECT_TRUE(j["inside"].get<bool>());
  EXPECT_EQ(j["point"], json::parse("[1, 1]"));
}

TEST(ExplainReport, DescribesACoveredPixelOfTheBuiltInScene) {
  auto frame = prepare_scene(builtin_scene(), OutputKind::fixed_point);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  frame.value().settings.width = 64;
  frame.value().settings.height = 36;
  PixelExplanation e = explain_pixel(frame.value(), 32, 18);
  ASSERT_TRUE(e.probe.covered);
  json j = json::parse(explain_json(frame.value(), e));
  EXPECT_EQ(j["pixel"], json::parse("[32, 18]"));
  EXPECT_EQ(j["lighting"]["lights"].size(), frame.value().scene.lights.size());
  EXPECT_EQ(j["pixel_color"], j["lighting"]["color"]);  // Phong draws the per-pixel colour
}

TEST(ExplainText, SaysWhyFlatShadingsTermsDifferFromTheColourDrawn) {
  auto frame = prepare_scene(builtin_scene(), OutputKind::fixed_point);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  frame.value().settings.width = 64;
  frame.value().settings.height = 36;
  frame.value().settings.shading = ShadingMode::flat;
  PixelExplanation e = explain_pixel(frame.value(), 32, 18);
  ASSERT_TRUE(e.probe.covered);
  const std::string text = explain_text(frame.value(), e);
  EXPECT_EQ(text.rfind("pixel (32, 18), flat shading\n", 0), 0u) << text;
  EXPECT_NE(text.find("flat: the triangle's colour (lit once at its centroid) is " +
                      format_numbers(e.probe.flat)),
            std::string::npos)
      << text;
  // The per-pixel breakdown follows, one block per light, with the rules it was lit under.
  EXPECT_NE(text.find(options_text(frame.value().lighting)), std::string::npos);
  EXPECT_NE(text.find("\nlight 3: spot at "), std::string::npos);
}

TEST(ExplainText, NamesTheBackgroundWhereNoTriangleIs) {
  auto frame = prepare_scene(builtin_scene(), OutputKind::fixed_point);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  frame.value().settings.width = 64;
  frame.value().settings.height = 36;
  PixelExplanation e = explain_pixel(frame.value(), 0, 0);
  ASSERT_FALSE(e.probe.covered);
  EXPECT_EQ(explain_text(frame.value(), e), "pixel (0, 0): background " +
                                                format_numbers(frame.value().settings.background) +
                                                ": no triangle covers its centre\n");
  frame.value().settings.transparent_background = true;
  EXPECT_EQ(explain_text(frame.value(), e),
            "pixel (0, 0): background none (transparent): no triangle covers its centre\n");
}

TEST(ExplainReport, GivesThePhongColourTheRendererDrewBitForBit) {
  // explain_pixel lights the probe's point as the renderer lit the pixel: its normal is used
  // as the probe normalised it (surface_point_of), not normalised a second time.
  auto frame = prepare_scene(builtin_scene(), OutputKind::floating_point);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  PreparedScene& f = frame.value();
  f.settings.width = 64;
  f.settings.height = 36;
  f.settings.samples = 1;
  f.settings.shading = ShadingMode::phong;
  f.settings.color_format = ColorFormat::linear_float;
  const Image image = render(f.input()).color;
  int covered = 0;
  for (int y = 1; y < f.settings.height; y += 3)
    for (int x = y % 2; x < f.settings.width; x += 3) {
      const PixelExplanation e = explain_pixel(f, x, y);
      if (!e.probe.covered) continue;
      ++covered;
      ASSERT_EQ(e.lighting.color, image.at(x, y)) << "pixel " << x << "," << y;
    }
  EXPECT_GT(covered, 100);
}

// A scene file with a textured sphere on a textured floor, its picture written beside it.
Result<PreparedScene> textured_frame(const std::string& lighting) {
  const std::filesystem::path dir(::testing::TempDir());
  Image picture(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      picture.at(x, y) = {float(x) / 31, float(y) / 31, (x / 4 + y / 4) % 2 ? 0.9f : 0.2f};
  if (!write_png(dir / "picture.png", picture)) return Error{"cannot write the picture"};
  const std::string text = R"({
    "image": {"width": 48, "height": 32},
    "camera": {"eye": [0, 1.2, 3.5], "target": [0, 0, 0]},
    "lighting": )" + lighting +
                           R"(,
    "materials": {
      "ball": {"diffuse": [0.9, 0.8, 0.7], "specular": [0.7, 0.7, 0.7], "shininess": 20,
               "emissive": [0.2, 0.1, 0.3],
               "diffuse_map": {"image": "picture.png", "scale": [3, 2], "filter": "trilinear"},
               "specular_map": {"image": "picture.png", "offset": [0.5, 0]},
               "emissive_map": {"image": "picture.png", "filter": "nearest"},
               "normal_map": {"image": "picture.png", "scale": [2, 2], "strength": 0.6}},
      "floor": {"diffuse": 0.8, "diffuse_map": {"image": "picture.png", "filter": "nearest",
                                                "wrap": "clamp_to_edge"},
                "ambient_map": {"image": "picture.png", "scale": [2, 2]}}},
    "lights": [{"type": "point", "position": [2, 3, 2], "specular": [1, 1, 1]},
               {"type": "directional", "direction": [-0.3, -1, -0.2], "diffuse": 0.4}],
    "objects": [{"primitive": "sphere", "radius": 0.8, "segments": 24, "material": "ball"},
                {"primitive": "plane", "size": 5, "material": "floor",
                 "transform": {"translate": [0, -0.8, 0]}}]})";
  auto scene = parse_scene(text, "textured.json", dir);
  if (!scene) return scene.error();
  return prepare_scene(scene.value(), OutputKind::floating_point);
}

TEST(ExplainReport, GivesTheTexturedColourTheRendererDrewBitForBit) {
  for (const char* lighting : {R"({"profile": "notes"})", R"({"profile": "opengl"})",
                               R"({"profile": "opengl", "separate_specular": true})"})
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
      auto frame = textured_frame(lighting);
      ASSERT_TRUE(frame.ok()) << frame.error().message;
      PreparedScene& f = frame.value();
      f.settings.shading = mode;
      f.settings.samples = 1;
      f.settings.color_format = ColorFormat::linear_float;
      const Image image = render(f.input()).color;
      int textured = 0;
      for (int y = 0; y < f.settings.height; ++y)
        for (int x = (y % 2); x < f.settings.width; x += 2) {
          const PixelExplanation e = explain_pixel(f, x, y);
          if (!e.probe.covered) continue;
          ASSERT_TRUE(e.probe.maps.diffuse.has_value());
          ++textured;
          ASSERT_EQ(e.drawn, image.at(x, y))
              << lighting << ", mode " << int(mode) << ", pixel " << x << "," << y;
        }
      EXPECT_GT(textured, 200);
      const PixelExplanation e = explain_pixel(f, 24, 16);
      const json j = json::parse(explain_json(f, e));
      EXPECT_EQ(j["diffuse_map"]["image"],
                (std::filesystem::path(::testing::TempDir()) / "picture.png").string());
      EXPECT_EQ(j["pixel_color"].size(), 3u);
      EXPECT_EQ(j["diffuse_map"]["rule"], name_of(f.lighting.texturing));
      EXPECT_EQ(j["specular_map"]["applied"], "the texel scales rho_s before lighting");
      EXPECT_TRUE(j.contains("emissive_map"));
    }
}

TEST(ExplainReport, GivesThePixelMappedColourTheRendererDrewBitForBit) {
  // Maps that change the material per pixel (metallic-roughness with the ball's factors,
  // occlusion, shininess), on the textured scene: each pixel's material from material_at_pixel,
  // its exponent per lane in the kernel, and explain's one point of that material agree to the
  // bit, under both texture rules, Blinn and Phong's r.v.
  for (const char* lighting :
       {R"({"profile": "notes"})", R"({"profile": "notes", "specular": "phong"})",
        R"({"profile": "opengl", "separate_specular": true})"}) {
    auto frame = textured_frame(lighting);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    PreparedScene& f = frame.value();
    f.settings.samples = 1;
    f.settings.color_format = ColorFormat::linear_float;
    SurfaceMaterial& ball = f.world.materials[0];
    SurfaceMaterial& floor = f.world.materials[1];
    PbrMaterial pbr;
    pbr.base_color = {0.9f, 0.6f, 0.3f};
    pbr.metallic = 0.8f;
    pbr.roughness = 0.7f;
    ball.pbr = pbr;
    ball.material = phong_material_from_pbr(pbr);
    ball.maps.pixel.metallic_roughness = ball.maps.diffuse;
    ball.maps.pixel.occlusion = ball.maps.specular;
    ball.maps.pixel.occlusion_strength = 0.7f;
    // KHR_materials_specular's maps: the colour from a picture, the factor from an alpha.
    ball.maps.pixel.specular_color = ball.maps.emissive;
    std::vector<std::uint8_t> rgba(16 * 16 * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = std::uint8_t((i * 37) % 256);
    ball.maps.pixel.specular.texture = std::make_shared<const Texture>(make_texture(16, 16, rgba));
    ball.maps.pixel.specular.source = "alpha.png";
    ball.maps.pixel.specular.reads_alpha = true;
    floor.maps.pixel.shininess = floor.maps.ambient;
    floor.material.shininess = 37.3f;
    floor.material.specular = {0.5f, 0.5f, 0.5f};
    // The occlusion map on a second uv set (glTF TEXCOORD_1), not a copy of the first.
    for (const Vec2& uv : f.world.mesh.uvs)
      f.world.mesh.second_uvs.push_back({1.7f * uv.x + 0.2f, 0.6f * uv.y});
    const Image on_first_set = render(f.input()).color;
    ball.maps.pixel.occlusion.uv_set = 1;
    const Image image = render(f.input()).color;
    EXPECT_NE(image.pixels, on_first_set.pixels);
    int mapped = 0;
    std::set<float> exponents;
    for (int y = 0; y < f.settings.height; ++y)
      for (int x = 0; x < f.settings.width; ++x) {
        const PixelExplanation e = explain_pixel(f, x, y);
        if (!e.probe.covered) continue;
        const bool on_ball = e.probe.pixel_maps.metallic_roughness.has_value();
        ASSERT_TRUE(on_ball || e.probe.pixel_maps.shininess.has_value());
        ++mapped;
        exponents.insert(e.probe.material.material.shininess);
        ASSERT_EQ(e.drawn, image.at(x, y)) << lighting << ", pixel " << x << "," << y;
      }
    EXPECT_GT(mapped, 400);
    EXPECT_GT(exponents.size(), 100u) << "the exponent differs from pixel to pixel";
    const json j = json::parse(explain_json(f, explain_pixel(f, 24, 16)));
    EXPECT_TRUE(j.contains("metallic_roughness_map")) << j.dump();
    EXPECT_TRUE(j.contains("occlusion_map"));
    EXPECT_TRUE(j.contains("specular_factor_map"));
    EXPECT_TRUE(j.contains("specular_color_map"));
    const json& factor = j["specular_factor_map"]["texel"];
    EXPECT_EQ(factor[0], factor[1]);  // the alpha, in all three
    EXPECT_EQ(factor[0], factor[2]);
  }
}

}  // namespace
}  // namespace phong::report
