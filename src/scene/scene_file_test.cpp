// Every key of the scene file and each of its errors (the one reader the command line, Python
// and the page share), with the exact messages: over 400 lines because the format is.
#include "phong/scene/scene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace phong {
namespace {

Result<Scene> parse(std::string_view text) { return parse_scene(text, "scene.json", "."); }

std::string error_of(std::string_view text) {
  auto r = parse(text);
  return r ? std::string("(no error)") : r.error().message;
}

TEST(SceneFile, NormalisesLightDirectionsWhoseSquaresLeaveFloatRange) {
  // Found by the scene fuzz target's promise check: in float, [3e38, 3e38, 0] became (0, 0, 0)
  // and [1e-30, 0, 0] was called the zero vector.
  auto r = parse(R"({"lights": [{"type": "directional", "direction": [3e38, 3e38, 0]},
                                {"type": "spot", "direction": [1e-30, 0, 0]}]})");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NEAR(r.value().lights[0].direction.x, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(r.value().lights[0].direction.y, std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(r.value().lights[1].direction, (Vec3{1, 0, 0}));
}

TEST(SceneFile, RefusesAGreyColourBeyondFloatRange) {
  EXPECT_EQ(error_of(R"({"materials": {"m": {"diffuse": 1e300}}})"),
            "scene.json /materials/m/diffuse: 1e+300 is not a colour value in [0, 3.4e38]");
}

TEST(SceneFile, EscapesControlCharactersSoAMessageStaysOneLine) {
  // Found by the scene fuzz target's one-line check: a quoted string carried its newline.
  EXPECT_EQ(error_of(R"({"shading": "a\nb\u001b[2J"})"),
            R"(scene.json /shading: "a\nb\x1b[2J" is not one of flat, gouraud, phong)");
  auto r = parse(R"({"a\tb": 1})");
  ASSERT_TRUE(r);
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_EQ(r.value().warnings[0], R"(scene.json /a\tb: unknown key, ignored)");
}

TEST(SceneFile, LoadsTheRendererIssueExampleAsWritten) {
  auto r = load_scene(PHONG_SOURCE_DIR "/examples/issue-example.json");
  ASSERT_TRUE(r) << r.error().message;
  const Scene& s = r.value();
  EXPECT_EQ(s.image.width, 1280);
  EXPECT_EQ(s.image.samples, 4);
  EXPECT_EQ(s.shading, ShadingMode::phong);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "red_plastic");                          // file order is kept
  EXPECT_EQ(s.materials[1].material.ambient, (Color{0.2f, 0.2f, 0.2f}));  // default
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::directional);
  EXPECT_NEAR(length(s.lights[0].direction), 1.0f, 1e-6f);  // normalised
  EXPECT_FLOAT_EQ(s.lights[1].attenuation.linear, 0.05f);
  EXPECT_NEAR(s.lights[2].cos_cutoff, std::cos(25 * 3.14159265 / 180), 1e-6);
  EXPECT_FLOAT_EQ(s.lights[2].spot_exponent, 8);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<MeshFileSpec>(s.objects[0].source));
  EXPECT_EQ(std::get<PrimitiveSpec>(s.objects[2].source).segments, 48);
  EXPECT_TRUE(s.warnings.empty());
  LightingOptions o = resolve(s.lighting);
  EXPECT_EQ(o.global_ambient, (Color{0.1f, 0.1f, 0.1f}));
}

TEST(SceneFile, RejectsACutoffBetweenNinetyAndOneEightyByPointer) {
  EXPECT_EQ(error_of(R"({"lights": [{"type": "point"}, {"type": "point"},
                         {"type": "spot", "cutoff_deg": 135}]})"),
            "scene.json /lights/2/cutoff_deg: 135 is outside [0,90] and is not 180");
}

TEST(SceneFile, AcceptsCutoffNinetyAndOneEighty) {
  auto r = parse(R"({"lights": [{"type": "spot", "cutoff_deg": 90},
                                {"type": "spot", "cutoff_deg": 180}]})");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().lights[0].cos_cutoff, 0.0f);
  EXPECT_EQ(r.value().lights[1].cos_cutoff, -1.0f);
}

TEST(SceneFile, RejectsAllZeroAttenuation) {
  EXPECT_EQ(
      error_of(R"({"lights": [{"type": "point", "attenuation":
                         {"constant": 0, "linear": 0, "quadratic": 0}}]})"),
      "scene.json /lights/0/attenuation: constant, linear and quadratic are all 0, so S = 1/0");
}

TEST(SceneFile, RejectsNegativeColoursAndNamesTheChannel) {
  EXPECT_EQ(error_of(R"({"materials": {"m": {"diffuse": [0.5, -0.1, 0]}}})"),
            "scene.json /materials/m/diffuse/1: -0.1 is negative");
}

TEST(SceneFile, RejectsANegativeCountThatAnUnsignedReadWouldWrap) {
  EXPECT_EQ(error_of(R"({"image": {"width": -5}})"),
            "scene.json /image/width: -5 is outside [1, 65536]");
}

TEST(SceneFile, RejectsAZeroSpotDirection) {
  EXPECT_EQ(error_of(R"({"lights": [{"type": "spot", "direction": [0, 0, 0]}]})"),
            "scene.json /lights/0/direction: is the zero vector");
}

TEST(SceneFile, RejectsDuplicateKeysInsteadOfKeepingTheLast) {
  EXPECT_EQ(error_of(R"({"lights": [{"type": "point", "diffuse": [1,1,1], "diffuse": [0,0,0]}]})"),
            "scene.json /lights/0/diffuse: duplicate key \"diffuse\"");
}

TEST(SceneFile, ReportsSyntaxErrorsWithLineAndColumn) {
  std::string e = error_of("{\n  \"shading\": \"phong\",\n  oops\n}");
  EXPECT_EQ(e.rfind("scene.json:3:3: invalid JSON", 0), 0u) << e;
}

TEST(SceneFile, RejectsNaNAndOverflowingNumbers) {
  EXPECT_NE(error_of(R"({"camera": {"near": NaN}})").find("invalid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"camera": {"near": 1e999}})").find("invalid JSON"), std::string::npos);
}

TEST(SceneFile, RejectsAnUnknownMaterialReference) {
  EXPECT_EQ(error_of(R"({"objects": [{"primitive": "cube", "material": "gold"}]})"),
            "scene.json /objects/0/material: no material named \"gold\"");
}

TEST(SceneFile, RejectsUnknownEnumValuesListingTheChoices) {
  EXPECT_EQ(error_of(R"({"shading": "toon"})"),
            "scene.json /shading: \"toon\" is not one of flat, gouraud, phong");
}

TEST(SceneFile, ReadsShininessAndOcclusionMapsWithTheOcclusionsStrength) {
  auto r = parse(R"({"materials": {"m": {"shininess": 40, "shininess_map": "gloss.png",
      "occlusion_map": {"image": "ao.png", "strength": 0.6, "filter": "bilinear"}}}})");
  ASSERT_TRUE(r) << r.error().message;
  const NamedMaterial* m = r.value().find_material("m");
  ASSERT_TRUE(m->pixel_maps.shininess && m->pixel_maps.occlusion);
  EXPECT_EQ(m->pixel_maps.shininess->image.filename(), "gloss.png");
  EXPECT_EQ(m->pixel_maps.occlusion->image.filename(), "ao.png");
  EXPECT_FLOAT_EQ(m->pixel_maps.occlusion->strength, 0.6f);
  EXPECT_EQ(m->pixel_maps.occlusion->sampler.filter, TextureFilter::bilinear);
  EXPECT_NE(error_of(R"({"materials": {"m": {"occlusion_map": {"image": "ao.png",
      "strength": 2}}}})")
                .find("/materials/m/occlusion_map/strength"),
            std::string::npos);
}

TEST(SceneFile, ReadsAMaterialsAlphaAndBlendsItWhenItSaysItIsSeeThrough) {
  auto r = parse(R"({"materials": {
      "glass": {"alpha": 0.3},
      "leaf": {"alpha_mode": "mask", "alpha_cutoff": 0.4, "alpha_map": "leaf.png"},
      "cut": {"alpha_map": "leaf.png"},
      "solid": {"alpha": 0.3, "alpha_mode": "opaque"}}})");
  ASSERT_TRUE(r) << r.error().message;
  const Scene& s = r.value();
  const NamedMaterial *glass = s.find_material("glass"), *leaf = s.find_material("leaf"),
                      *cut = s.find_material("cut"), *solid = s.find_material("solid");
  EXPECT_EQ(glass->alpha, (SurfaceAlpha{AlphaMode::blend, 0.3f, 0.5f}));
  EXPECT_EQ(leaf->alpha, (SurfaceAlpha{AlphaMode::mask, 1, 0.4f}));
  ASSERT_TRUE(leaf->alpha_map);
  EXPECT_EQ(leaf->alpha_map->image.filename(), "leaf.png");
  EXPECT_EQ(cut->alpha.mode, AlphaMode::blend);
  EXPECT_EQ(solid->alpha.mode, AlphaMode::opaque);
  EXPECT_EQ(error_of(R"({"materials": {"m": {"alpha_mode": "clip"}}})"),
            "scene.json /materials/m/alpha_mode: \"clip\" is not one of opaque, mask, blend");
  EXPECT_NE(error_of(R"({"materials": {"m": {"alpha": 1.5}}})").find("/materials/m/alpha"),
            std::string::npos);
}

TEST(SceneFile, WarnsAboutUnknownAndIgnoredKeys) {
  auto r = parse(R"({"colour": 1, "lights": [{"type": "point", "cutoff_deg": 20}]})");
  ASSERT_TRUE(r);
  const auto& w = r.value().warnings;
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "scene.json /lights/0/cutoff_deg: ignored, only a spot light has a cone");
  EXPECT_EQ(w[1], "scene.json /colour: unknown key, ignored");
}

TEST(SceneFile, RejectsAnImageOverThePixelLimit) {
  SceneLimits limits;
  limits.max_pixels = 1000;
  auto r = parse_scene(R"({"image": {"width": 100, "height": 100}})", "scene.json", ".", limits);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("--max-pixels"), std::string::npos);
}

TEST(SceneFile, RejectsADegenerateCamera) {
  EXPECT_EQ(error_of(R"({"camera": {"eye": [0,0,0], "target": [0,0,0]}})"),
            "scene.json /camera/target: is the same point as eye");
  EXPECT_EQ(error_of(R"({"camera": {"eye": [0,0,0], "target": [0,1,0], "up": [0,2,0]}})"),
            "scene.json /camera/up: is zero or parallel to the view direction");
}

TEST(SceneFile, ReadsAnOrthographicCameraWithItsExtent) {
  auto r = parse(
      R"({"camera": {"projection": "orthographic", "ortho_height": 2.5, "near": 0, "far": 9}})");
  ASSERT_TRUE(r) << r.error().message;
  const Camera& c = r.value().camera;
  EXPECT_EQ(c.projection, Projection::orthographic);
  EXPECT_EQ(c.ortho_height, 2.5f);
  EXPECT_EQ(c.near, 0);  // an orthographic view may start at the eye (glTF's znear 0)
  EXPECT_EQ(c.far, 9);
  EXPECT_TRUE(r.value().warnings.empty());
}

TEST(SceneFile, FramesTheTargetsPlaneAsThePerspectiveViewWhenNoExtentIsGiven) {
  // 3 units from the target with a 90 degree field of view: the perspective view spans 6 there.
  auto r = parse(R"({"camera": {"projection": "orthographic", "eye": [0,0,3], "target": [0,0,0],
                                "fov_y_deg": 90}})");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NEAR(r.value().camera.ortho_height, 6, 1e-5);
}

TEST(SceneFile, RefusesAPerspectiveNearOfZeroAndABadExtent) {
  EXPECT_EQ(error_of(R"({"camera": {"near": 0}})"),
            "scene.json /camera/near: 0 is outside (0, 3.4e+38]");
  EXPECT_EQ(error_of(R"({"camera": {"projection": "fisheye"}})"),
            "scene.json /camera/projection: \"fisheye\" is not one of perspective, orthographic");
  EXPECT_EQ(error_of(R"({"camera": {"projection": "orthographic", "ortho_height": 0}})"),
            "scene.json /camera/ortho_height: 0 is outside (0, 3.4e+38]");
  EXPECT_EQ(error_of(R"({"camera": {"projection": "orthographic", "ortho_height": 1e-300}})"),
            "scene.json /camera/ortho_height: must be a positive float (from 1e-38 to 3.4e38)");
}

TEST(SceneFile, WarnsThatAPerspectiveCameraIgnoresAnOrthographicExtent) {
  auto r = parse(R"({"camera": {"ortho_height": 2}})");
  ASSERT_TRUE(r);
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_EQ(r.value().warnings[0],
            "scene.json /camera/ortho_height: ignored, a perspective camera's extent is its "
            "fov_y_deg");
}

TEST(SceneFile, NamesTheDistanceWhenTheCameraAimsBeyondWhatFloatCanNormalise) {
  // The view direction is normalised in float: these were all called "up is zero or parallel
  // to the view direction", whatever up was.
  const std::string limit = " from eye; a camera aims across distances of about 1e-22 to 1e19 only";
  EXPECT_EQ(error_of(R"({"camera": {"eye": [0,0,-3e38], "target": [0,0,3e38]}})"),
            "scene.json /camera/target: is 6e+38" + limit);
  EXPECT_EQ(error_of(R"({"camera": {"eye": [0,0,0], "target": [0,0,1e20]}})"),
            "scene.json /camera/target: is 1e+20" + limit);
  EXPECT_EQ(error_of(R"({"camera": {"eye": [0,0,0], "target": [0,0,1e-30]}})"),
            "scene.json /camera/target: is 1e-30" + limit);
  // Far, but within float's reach: aims.
  auto r = parse(R"({"camera": {"eye": [0,0,1e18], "target": [0,0,0], "far": 1e19}})");
  EXPECT_TRUE(r) << r.error().message;
}

TEST(SceneFile, RefusesAnEyeWhoseViewTranslationLeavesFloatRange) {
  // Each coordinate is a float and the target is 1 away, but the eye's distance along the
  // view's up axis, 0.71 * (3e38 + 3e38), is not a float.
  EXPECT_EQ(
      error_of(R"({"camera": {"eye": [3e38,3e38,0], "target": [3e38,3e38,-1], "up": [1,1,0]}})"),
      "scene.json /camera/eye: is too far from the origin: its distance along a view axis "
      "leaves float's range");
  auto r = parse(R"({"camera": {"eye": [3e38,0,0], "target": [3e38,0,-1]}})");
  EXPECT_TRUE(r) << "one large coordinate stays in range: " << r.error().message;
}

TEST(SceneFile, TakesAnUpOfAnyFiniteLength) {
  // Up's length means nothing; [0, 3e38, 0] used to overflow the parallel test.
  auto r = parse(R"({"camera": {"eye": [0,0,5], "target": [0,0,0], "up": [0,3e38,0]}})");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().camera.up, (Vec3{0, 1, 0}));
  auto tiny = parse(R"({"camera": {"eye": [0,0,5], "target": [0,0,0], "up": [1e-30,0,0]}})");
  ASSERT_TRUE(tiny) << tiny.error().message;
  EXPECT_EQ(tiny.value().camera.up, (Vec3{1, 0, 0}));
}

TEST(SceneFile, ReportsAMissingFile) {
  auto r = load_scene("does/not/exist.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("does/not/exist.json: cannot open", 0), 0u);
}

TEST(LightingRules, ExplicitRulesOverrideTheProfile) {
  LightingRules rules;
  rules.profile = Profile::opengl;
  rules.viewer = ViewerModel::local;
  LightingOptions o = resolve(rules);
  EXPECT_EQ(o.viewer, ViewerModel::local);
  EXPECT_EQ(o.spot_on_ambient, SpotOnAmbient::yes);
}

TEST(LightingRules, OverlayKeepsTheBaseWhereTheOverlaySaysNothing) {
  LightingRules file;
  file.profile = Profile::opengl;
  file.specular = SpecularModel::phong;
  LightingRules command_line;
  command_line.profile = Profile::notes;
  LightingRules merged = overlay(file, command_line, true);
  EXPECT_EQ(merged.profile, Profile::notes);
  EXPECT_EQ(merged.specular, SpecularModel::phong);
  EXPECT_EQ(overlay(file, command_line, false).profile, Profile::opengl);
}

}  // namespace
}  // namespace phong

#include "phong/scene/builtin.hpp"

namespace phong {
namespace {

TEST(BuiltinScene, ParsesWithoutWarnings) {
  auto r = parse_scene(builtin_scene_text(), "<built-in scene>", ".");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r.value().warnings.empty());
  EXPECT_GE(r.value().lights.size(), 3u);
}

}  // namespace
}  // namespace phong

#include "phong/scene/world.hpp"

namespace phong {
namespace {

TEST(Teapot, IsBuiltFromItsBezierPatchesWithTheLidFacingUp) {
  auto scene = parse_scene(R"({"objects": [{"primitive": "teapot", "size": 2, "segments": 32}]})",
                           "scene.json", ".");
  ASSERT_TRUE(scene);
  auto world = build_world(scene.value());
  ASSERT_TRUE(world) << world.error().message;
  const TriangleMesh& m = world.value().mesh;
  EXPECT_EQ(m.triangle_count(),
            32u * 8 * 8 * 2 - 64);  // 32 patches of 8 x 8 cells, poles collapsed
  Bounds b = bounds_of(m);
  EXPECT_NEAR(b.min.y, 0.0f, 1e-4f);
  EXPECT_NEAR(b.max.y, 2.0f, 1e-4f);
  std::size_t top = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    if (m.positions[v].y > m.positions[top].y) top = v;
  EXPECT_GT(m.normals[top].y, 0.9f);  // the knob's top faces up: patches wind outwards
}

TEST(Teapot, CarriesTheWholePictureOnEachPatchAndStaysSmoothAcrossTheSeams) {
  auto scene = parse_scene(R"({"objects": [{"primitive": "teapot", "size": 2, "segments": 32}]})",
                           "scene.json", ".");
  ASSERT_TRUE(scene);
  auto world = build_world(scene.value());
  ASSERT_TRUE(world) << world.error().message;
  const TriangleMesh& m = world.value().mesh;
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  int corners = 0;  // vertices at a patch corner: s and t each 0 or 1
  for (const Vec2& uv : m.uvs) {
    EXPECT_GE(uv.x, 0.0f);
    EXPECT_LE(uv.x, 1.0f);
    EXPECT_GE(uv.y, 0.0f);
    EXPECT_LE(uv.y, 1.0f);
    corners += (uv.x == 0 || uv.x == 1) && (uv.y == 0 || uv.y == 1);
  }
  EXPECT_GE(corners, 32 * 4 - 64);  // the poles' collapsed rows share corners
  // A seam splits vertices by their uvs, not the surface: every corner gets the normal it gets
  // with the uvs taken away and the vertices welded by position alone.
  auto bare = make_teapot(PHONG_TEAPOT_PATCHES, 2, 32);
  ASSERT_TRUE(bare) << bare.error().message;
  TriangleMesh welded = std::move(bare.value());
  const std::size_t split_vertices = welded.positions.size();
  welded.uvs.clear();
  weld_identical_positions(welded);
  EXPECT_LT(welded.positions.size(), split_vertices);  // the seams had split vertices
  generate_normals(welded, scene.value().objects[0].crease_angle_deg);
  ASSERT_EQ(welded.triangles.size(), m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_LT(length(m.normals[m.triangles[t][k]] - welded.normals[welded.triangles[t][k]]),
                1e-6f)
          << "triangle " << t << " corner " << k;
}

TEST(World, KeepsEveryPerVertexArrayOfItsObjects) {
  // A triangle with every per-vertex array a file can give, then one with positions and normals
  // alone: the world has each array for both, the second's filled with the defaults.
  TriangleMesh full;
  full.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  full.normals.assign(3, Vec3{0, 0, 1});
  full.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  full.vertex_alphas = {0.25f, 0.5f, 0.75f};
  full.uvs = {{0, 0}, {1, 0}, {0, 1}};
  full.second_uvs = {{0.5f, 0.5f}, {1, 0.5f}, {0.5f, 1}};
  full.tangents.assign(3, Vec4{1, 0, 0, -1});
  full.triangles = {{0, 1, 2}};
  TriangleMesh bare;
  bare.positions = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  bare.normals.assign(3, Vec3{0, 0, 1});
  bare.triangles = {{0, 1, 2}};
  Scene scene;
  for (const TriangleMesh* mesh : {&full, &bare})
    scene.objects.push_back(
        {MeshDataSpec{std::make_shared<const TriangleMesh>(*mesh), "arrays"}, {}, {}, 60, ""});
  auto world = build_world(scene);
  ASSERT_TRUE(world) << world.error().message;
  const TriangleMesh& m = world.value().mesh;
  ASSERT_EQ(m.positions.size(), 6u);
  ASSERT_EQ(m.colors.size(), 6u);
  ASSERT_EQ(m.vertex_alphas.size(), 6u);
  ASSERT_EQ(m.uvs.size(), 6u);
  ASSERT_EQ(m.second_uvs.size(), 6u);
  ASSERT_EQ(m.tangents.size(), 6u);
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(m.colors[v], full.colors[v]);
    EXPECT_EQ(m.vertex_alphas[v], full.vertex_alphas[v]);
    EXPECT_EQ(m.uvs[v], full.uvs[v]);
    EXPECT_EQ(m.second_uvs[v], full.second_uvs[v]);
    EXPECT_EQ(m.tangents[v].w, -1.0f);
    EXPECT_EQ(m.colors[3 + v], (Color{1, 1, 1}));
    EXPECT_EQ(m.vertex_alphas[3 + v], 1.0f);  // opaque
    EXPECT_EQ(m.uvs[3 + v], Vec2{});
    EXPECT_EQ(m.second_uvs[3 + v], Vec2{});  // its first set, (0, 0)
    EXPECT_EQ(m.tangents[3 + v].w, 0.0f);    // none given: made from the uvs
  }
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{3, 4, 5}));
  EXPECT_EQ(m.triangle_materials, (std::vector<std::uint32_t>{0, 1}));
}

TEST(Teapot, SaysWhereItsPatchesComeFromWhenTheFileIsMissing) {
  auto r = make_teapot("no/such/teapot.inc", 1, 16);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("povray-examples"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace phong

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace phong {
namespace {

// Overwrites a file with as many bytes of text that is no mesh, and puts back its modification
// time: to MeshFiles it looks unchanged, so a kept copy shows that the file was not read again.
void spoil_keeping_size_and_time(const std::filesystem::path& path) {
  const auto size = std::filesystem::file_size(path);
  const auto time = std::filesystem::last_write_time(path);
  std::ofstream(path, std::ios::trunc) << std::string(size, '#');
  std::filesystem::last_write_time(path, time);
}

std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

constexpr const char* kQuadObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
constexpr const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(MeshFiles, ReadsAModelOnceForEveryWorldBuiltWithThem) {
  const std::filesystem::path dir = fresh_dir("phong_mesh_files");
  std::ofstream(dir / "quad.obj") << kQuadObj;
  auto scene = parse_scene(R"({"objects": [{"mesh": "quad.obj"}]})", "scene.json", dir);
  ASSERT_TRUE(scene) << scene.error().message;

  MeshFiles files;
  auto first = build_world(scene.value(), {}, &files);
  ASSERT_TRUE(first) << first.error().message;
  spoil_keeping_size_and_time(dir / "quad.obj");
  auto second = build_world(scene.value(), {}, &files);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_EQ(second.value().mesh.triangle_count(), 2u);
  EXPECT_EQ(second.value().mesh.positions, first.value().mesh.positions);
  // The file itself is no longer that quad: a world built without MeshFiles reads it again.
  auto reread = build_world(scene.value());
  ASSERT_FALSE(reread);
  EXPECT_NE(reread.error().message.find("quad.obj: no faces"), std::string::npos)
      << reread.error().message;
  std::filesystem::remove_all(dir);
}

TEST(MeshFiles, ReadsAModelAgainWhenTheFileChangesOrGoes) {
  const std::filesystem::path dir = fresh_dir("phong_mesh_files_edited");
  const std::filesystem::path model = dir / "model.obj";
  MeshFiles files;
  std::ofstream(model) << kTriangleObj;
  auto before = files.read(model, {});
  ASSERT_TRUE(before) << before.error().message;
  EXPECT_EQ(before.value()->mesh.triangle_count(), 1u);
  std::ofstream(model, std::ios::trunc) << kQuadObj;  // another size: edited
  auto after = files.read(model, {});
  ASSERT_TRUE(after) << after.error().message;
  EXPECT_EQ(after.value()->mesh.triangle_count(), 2u);
  std::filesystem::remove_all(dir);
  auto gone = files.read(model, {});
  ASSERT_FALSE(gone);
  EXPECT_NE(gone.error().message.find("model.obj"), std::string::npos) << gone.error().message;
  EXPECT_EQ(files.kept(), 0u);
}

TEST(MeshFiles, ReadsAModelAgainUnderOtherLimits) {
  // A copy read under the default limits must not serve a request whose limits it breaks.
  const std::filesystem::path dir = fresh_dir("phong_mesh_files_limits");
  const std::filesystem::path model = dir / "quad.obj";
  std::ofstream(model) << kQuadObj;  // 2 triangles
  MeshFiles files;
  ASSERT_TRUE(files.read(model, {}));
  auto strict = files.read(model, {.max_triangles = 1});
  ASSERT_FALSE(strict);
  EXPECT_NE(strict.error().message.find("more than 1 triangles"), std::string::npos)
      << strict.error().message;
  // Read again under the default limits, it is kept for them: the spoiled file is not read.
  ASSERT_TRUE(files.read(model, {}));
  spoil_keeping_size_and_time(model);
  auto again = files.read(model, {});
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again.value()->mesh.triangle_count(), 2u);
  std::filesystem::remove_all(dir);
}

TEST(MeshFiles, KeepsAtMostItsLimitTheLeastRecentlyUsedGoingFirst) {
  const std::filesystem::path dir = fresh_dir("phong_mesh_files_limit");
  for (const char* name : {"a.obj", "b.obj", "c.obj"}) std::ofstream(dir / name) << kTriangleObj;
  MeshFiles files(2);
  for (const char* name : {"a.obj", "b.obj", "a.obj", "c.obj"})
    ASSERT_TRUE(files.read(dir / name, {})) << name;
  EXPECT_EQ(files.kept(), 2u);
  // b was used least recently, so c took its place: a is still kept, b must be read again.
  spoil_keeping_size_and_time(dir / "a.obj");
  spoil_keeping_size_and_time(dir / "b.obj");
  auto a = files.read(dir / "a.obj", {});
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a.value()->mesh.triangle_count(), 1u);
  auto b = files.read(dir / "b.obj", {});
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("b.obj: no faces"), std::string::npos) << b.error().message;
  std::filesystem::remove_all(dir);
}

TEST(MeshFiles, KeepsNoFailedRead) {
  MeshFiles files;
  const std::filesystem::path missing = std::filesystem::temp_directory_path() /
                                        ("phong_late_model_" + std::to_string(getpid()) + ".obj");
  std::filesystem::remove(missing);
  ASSERT_FALSE(files.read(missing, {}));
  std::ofstream(missing) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  auto now = files.read(missing, {});
  std::filesystem::remove(missing);
  ASSERT_TRUE(now) << now.error().message;
  EXPECT_EQ(now.value()->mesh.triangle_count(), 1u);
}

TEST(MeshFiles, HandsAKeptModelOverToTheWorldAtItsLastUseInTheScene) {
  const std::filesystem::path dir = fresh_dir("phong_mesh_files_hand_over");
  std::ofstream(dir / "quad.obj") << kQuadObj;
  auto scene = parse_scene(
      R"({"objects": [{"mesh": "quad.obj"}, {"mesh": "quad.obj", "transform": {"translate": [2, 0, 0]}}]})",
      "scene.json", dir);
  ASSERT_TRUE(scene) << scene.error().message;
  MeshFiles files;
  ASSERT_TRUE(files.read(dir / "quad.obj", {}));  // as the command line frames the view
  spoil_keeping_size_and_time(dir / "quad.obj");
  files.hand_over();
  // Both objects from the one reading: the first a copy, the second (its last use) the mesh
  // itself, no longer kept.
  auto world = build_world(scene.value(), {}, &files);
  ASSERT_TRUE(world) << world.error().message;
  EXPECT_EQ(world.value().mesh.triangle_count(), 4u);
  EXPECT_EQ(world.value().mesh.positions[4].x, 2.0f);
  EXPECT_EQ(files.kept(), 0u);
  std::filesystem::remove_all(dir);
}

// The defaults the browser page asks for are the reader's: a scene written from them reads back,
// without a warning, as a scene that leaves everything out.
TEST(SceneDefaults, AreWhatTheReaderFallsBackOn) {
  using nlohmann::json;
  const json d = json::parse(scene_defaults_json());
  json scene = {{"image", d["image"]},       {"camera", d["camera"]},
                {"shading", d["shading"]},   {"cull", d["cull"]},
                {"lighting", d["lighting"]}, {"materials", {{"m", d["material"]}}},
                {"lights", json::array()}};
  for (const char* type : {"directional", "point", "spot"})
    scene["lights"].push_back(d["lights"][type]);
  json object = d["object"];
  object["primitive"] = "torus";
  object["material"] = "m";
  scene["objects"] = {object};
  auto r = parse(scene.dump());
  ASSERT_TRUE(r) << r.error().message;
  const Scene& s = r.value();
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  const Scene empty;
  EXPECT_EQ(s.image.width, empty.image.width);
  EXPECT_EQ(s.image.height, empty.image.height);
  EXPECT_EQ(s.image.background, empty.image.background);
  EXPECT_EQ(s.image.samples, empty.image.samples);
  EXPECT_EQ(s.camera.eye, empty.camera.eye);
  EXPECT_EQ(s.camera.target, empty.camera.target);
  EXPECT_EQ(s.camera.up, empty.camera.up);
  EXPECT_EQ(s.camera.projection, empty.camera.projection);
  EXPECT_EQ(s.camera.fov_y_deg, empty.camera.fov_y_deg);
  EXPECT_EQ(s.camera.near, empty.camera.near);
  EXPECT_EQ(s.camera.far, empty.camera.far);
  EXPECT_EQ(s.shading, empty.shading);
  EXPECT_EQ(s.cull, empty.cull);
  EXPECT_EQ(s.lighting.profile, empty.lighting.profile);
  const Material m, read = s.materials.at(0).material;
  EXPECT_EQ(read.ambient, m.ambient);
  EXPECT_EQ(read.diffuse, m.diffuse);
  EXPECT_EQ(s.materials.at(0).alpha, SurfaceAlpha{});
  EXPECT_EQ(read.specular, m.specular);
  EXPECT_EQ(read.emissive, m.emissive);
  EXPECT_EQ(read.shininess, m.shininess);
  ASSERT_EQ(s.lights.size(), 3u);
  for (const Light& l : s.lights) {
    // Each as the reader builds it from {"type": ...} alone.
    auto alone = parse(json{{"lights", {{{"type", name_of(l.type)}}}}}.dump());
    ASSERT_TRUE(alone) << alone.error().message;
    const Light& a = alone.value().lights.at(0);
    EXPECT_EQ(l.position, a.position) << name_of(l.type);
    EXPECT_EQ(l.direction, a.direction) << name_of(l.type);
    EXPECT_EQ(l.ambient, a.ambient) << name_of(l.type);
    EXPECT_EQ(l.diffuse, a.diffuse) << name_of(l.type);
    EXPECT_EQ(l.specular, a.specular) << name_of(l.type);
    EXPECT_EQ(l.attenuation.constant, a.attenuation.constant) << name_of(l.type);
    EXPECT_EQ(l.attenuation.linear, a.attenuation.linear) << name_of(l.type);
    EXPECT_EQ(l.attenuation.quadratic, a.attenuation.quadratic) << name_of(l.type);
    EXPECT_EQ(l.cos_cutoff, a.cos_cutoff) << name_of(l.type);
    EXPECT_EQ(l.spot_exponent, a.spot_exponent) << name_of(l.type);
  }
  const auto& p = std::get<PrimitiveSpec>(s.objects.at(0).source);
  const PrimitiveSpec dp;
  EXPECT_EQ(p.size, dp.size);
  EXPECT_EQ(p.radius, dp.radius);
  EXPECT_EQ(p.minor_radius, dp.minor_radius);
  EXPECT_EQ(p.segments, dp.segments);
  EXPECT_EQ(s.objects.at(0).crease_angle_deg, ObjectSpec{}.crease_angle_deg);
}

// Each light type's defaults have exactly the keys that apply to it: any other type's key is
// one the reader warns about and ignores.
TEST(SceneDefaults, ListTheKeysThatApplyToEachLightType) {
  using nlohmann::json;
  const json lights = json::parse(scene_defaults_json())["lights"];
  for (const auto& [type, light] : lights.items()) {
    for (const auto& [other_type, other] : lights.items()) {
      for (const auto& [key, value] : other.items()) {
        if (light.contains(key)) continue;
        json l = light;
        l[key] = value;
        auto r = parse(json{{"lights", {l}}}.dump());
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_EQ(r.value().warnings.size(), 1u) << type << " with " << other_type << "'s " << key;
      }
    }
  }
}

}  // namespace
}  // namespace phong
