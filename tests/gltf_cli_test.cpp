// glTF assets through the command line: KHR_lights_punctual against the extension's formulas,
// and every glTF 2.0 file of assimp-testmodels, rendered or refused.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "support/base64.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

namespace phong::test {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

// A 10 x 10 floor at y = 0 facing up, a camera 6 above looking down, and one light.
fs::path write_lit_floor(const std::string& name, const Json& light, const Json& light_node) {
  const float positions[] = {-5, 0, -5, 5, 0, -5, 5, 0, 5, -5, 0, 5};
  const float normals[] = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  const std::uint16_t indices[] = {0, 2, 1, 0, 3, 2, 0};
  std::vector<std::uint8_t> bin(48 + 48 + 14);
  std::memcpy(bin.data(), positions, 48);
  std::memcpy(bin.data() + 48, normals, 48);
  std::memcpy(bin.data() + 96, indices, 14);
  const float down = -std::sqrt(0.5f), w = std::sqrt(0.5f);  // -90 degrees about x
  Json nodes = Json::array(
      {{{"mesh", 0}}, {{"camera", 0}, {"translation", {0, 6, 0}}, {"rotation", {down, 0, 0, w}}}});
  Json node = light_node;
  node["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  nodes.push_back(node);
  Json asset = {
      {"asset", {{"version", "2.0"}}},
      {"buffers",
       {{{"byteLength", bin.size()},
         {"uri", "data:application/octet-stream;base64," + base64(bin)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
        {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
        {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 12}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
      {"materials",
       {{{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.8, 0.6, 0.4, 1}},
           {"metallicFactor", 0},
           {"roughnessFactor", 0.5}}}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"material", 0}}}}}}},
      {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 1.2}, {"znear", 0.1}}}}}},
      {"extensionsUsed", {"KHR_lights_punctual"}},
      {"extensions", {{"KHR_lights_punctual", {{"lights", {light}}}}}},
      {"nodes", nodes},
      {"scenes", {{{"nodes", {0, 1, 2}}}}}};
  fs::path path = fs::path(::testing::TempDir()) / name;
  std::ofstream(path) << asset.dump();
  return path;
}

struct LightCase {
  const char* name;
  Json light, node;
};

// KHR_lights_punctual's formulas (its README, "Range Property" and "Inner and Outer Cone
// Angles"), with the intensity over pi as the equation's I (docs/lighting.md).
TEST(GltfLights, ExplainEqualsTheExtensionsFormulas) {
  const float down = -std::sqrt(0.5f), w = std::sqrt(0.5f);
  const LightCase cases[] = {
      {"directional",
       {{"type", "directional"}, {"color", {1, 0.9, 0.8}}, {"intensity", 2}},
       {{"rotation", {-0.5, 0, 0, 0.8660254}}}},
      {"point",
       {{"type", "point"}, {"color", {0.7, 1, 0.9}}, {"intensity", 15}, {"range", 5}},
       {{"translation", {1, 2, -0.5}}}},
      {"spot",
       {{"type", "spot"},
        {"intensity", 30},
        {"range", 7},
        {"spot", {{"innerConeAngle", 0.25}, {"outerConeAngle", 0.6}}}},
       {{"translation", {0.5, 3, 0}}, {"rotation", {down, 0, 0, w}}}},
  };
  const double base[3] = {0.8, 0.6, 0.4};
  for (const LightCase& c : cases) {
    const fs::path file =
        write_lit_floor(std::string("lights_") + c.name + ".gltf", c.light, c.node);
    const double intensity = c.light.value("intensity", 1.0);
    const Json color = c.light.value("color", Json{1, 1, 1});
    for (auto [x, y] : {std::pair{100, 100}, {130, 90}, {60, 150}, {170, 40}}) {
      auto r = run_phong("explain " + file.string() + " " + std::to_string(x) + " " +
                         std::to_string(y) + " --size 200x200 --json");
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const Json j = Json::parse(r.out);
      ASSERT_TRUE(j["covered"].get<bool>()) << c.name;
      const Json& l = j["lighting"]["lights"][0];
      const double d = l["d"].is_null() ? INFINITY : l["d"].get<double>();
      double S = 1, SP = 1;
      if (std::string(c.name) != "directional") {
        const double range = c.light["range"].get<double>();
        S = std::clamp(1 - std::pow(d / range, 4), 0.0, 1.0) / (d * d);
      }
      if (std::string(c.name) == "spot") {
        // The spot points down (-y): -l.s is l's y.
        const double cos_phi = l["l"][1].get<double>();
        const double cos_outer = std::cos(0.6), cos_inner = std::cos(0.25);
        const double t = std::clamp((cos_phi - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
        SP = t * t;
      }
      const std::string at =
          std::string(c.name) + " at " + std::to_string(x) + "," + std::to_string(y);
      EXPECT_NEAR(l["S"].get<double>(), S, 1e-5 * std::max(1.0, S)) << at;
      EXPECT_NEAR(l["SP"].get<double>(), SP, 1e-5) << at;
      const double n_dot_l = l["n_dot_l"].get<double>();
      for (int k = 0; k < 3; ++k) {
        const double I = color[k].get<double>() * intensity / std::numbers::pi;
        const double expected = base[k] * std::max(n_dot_l, 0.0) * I * S * SP;
        EXPECT_NEAR(l["diffuse"][k].get<double>(), expected, 1e-5 * std::max(1.0, expected)) << at;
      }
    }
  }
}

const std::string kGltf = std::string(PHONG_ASSIMP_MODELS) + "/glTF2";

// Every glTF 2.0 file of assimp-testmodels: the ones the spec calls invalid (or that need an
// extension phong does not read) exit 2 naming the file; the rest render.
// Drawn with other models, a glTF file's lights light them all, in place of the rig; with
// none placing lights, the rig.
TEST(GltfLights, ASeveralModelSceneHasTheLightsItsModelsPlace) {
  const fs::path lit = write_lit_floor(
      "lights_several.gltf", {{"type", "point"}, {"intensity", 10}}, {{"translation", {0, 2, 0}}});
  auto lights_of = [](const std::string& models) {
    auto r = run_phong("validate " + models + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return Json::parse(r.out, nullptr, false)["lights"];
  };
  const std::string box = std::string(PHONG_ASSIMP_MODELS) + "/OBJ/box.obj";
  const Json with = lights_of(box + " " + lit.string());
  EXPECT_EQ(with["point"], 1) << with;
  EXPECT_EQ(with["directional"], 0) << with;
  const Json without = lights_of(box + " " + box);
  EXPECT_EQ(without["directional"], 3) << without;
}

TEST(GltfFiles, EveryTestModelRendersOrIsRefusedNamingItself) {
  const std::vector<std::string> refused = {
      "BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf",  // requires KHR_technique_webgl
      "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
      "IncorrectVertexArrays/Cube.gltf",
      "IndexOutOfRange/AllIndicesOutOfRange.gltf",
      "IndexOutOfRange/IndexOutOfRange.gltf",
      "MissingBin/BoxTextured.gltf",
      "RecursiveNodes/RecursiveNodes.gltf",
      "SchemaFailures/sceneWrongType.gltf",
      "TestNoRootNode/NoScene.gltf",
      "TestNoRootNode/SceneWithoutNodes.gltf",  // nothing to draw
      "draco/2CylinderEngine.gltf",             // requires KHR_draco_mesh_compression
      "wrongTypes/badArray.gltf",
      "wrongTypes/badExtension.gltf",
      "wrongTypes/badNumber.gltf",
      "wrongTypes/badObject.gltf",
      "wrongTypes/badUint.gltf",
  };
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(kGltf)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".gltf" || ext == ".glb")
      files.push_back(fs::relative(entry.path(), kGltf).string());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 40u);
  const std::string out = ::testing::TempDir() + "gltf_each.png";
  int rendered = 0;
  for (const std::string& file : files) {
    // The asset generator's modes 0 to 3 (points, lines, loops, strips) drawn with and without
    // indices: nothing to draw (a warning says they are skipped).
    static const std::set<std::string> only_points_or_lines = {"00", "01", "02", "03",
                                                               "07", "08", "09", "10"};
    const std::string mode_prefix = "Mesh_PrimitiveMode/Mesh_PrimitiveMode_";
    const std::size_t at = file.find(mode_prefix);
    const bool refuse = (at != std::string::npos && only_points_or_lines.count(file.substr(
                                                        at + mode_prefix.size(), 2)) == 1) ||
                        std::find(refused.begin(), refused.end(), file) != refused.end();
    auto r = run_phong("render '" + kGltf + "/" + file + "' -o " + out + " --size 64x48");
    if (refuse) {
      EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
      EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    } else {
      EXPECT_EQ(r.exit_code, 0) << file << ": " << r.err;
      ++rendered;
    }
  }
  EXPECT_GT(rendered, 20);
}

TEST(GltfFiles, BinaryAndEmbeddedBoxesDrawTheSameImage) {
  const std::string a = ::testing::TempDir() + "box_glb.png",
                    b = ::testing::TempDir() + "box_embedded.png";
  ASSERT_EQ(run_phong("render " + kGltf + "/BoxTextured-glTF-Binary/BoxTextured.glb -o " + a +
                      " --size 160x120")
                .exit_code,
            0);
  ASSERT_EQ(run_phong("render " + kGltf + "/BoxTextured-glTF-Embedded/BoxTextured.gltf -o " + b +
                      " --size 160x120")
                .exit_code,
            0);
  EXPECT_EQ(read_all(a), read_all(b));
}

TEST(GltfFiles, LooksThroughTheFilesCameraUnlessAViewIsGiven) {
  const std::string file = kGltf + "/cameras/Cameras.gltf";
  const std::string out = ::testing::TempDir() + "cameras.png";
  auto first = run_phong("render " + file + " -o " + out + " --size 64x64 --save-scene " +
                         ::testing::TempDir() + "cameras.json");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const Json scene = Json::parse(read_all(::testing::TempDir() + "cameras.json"));
  EXPECT_EQ(scene["camera"]["eye"], (Json{0.5, 0.5, 3}));
  EXPECT_NEAR(scene["camera"]["fov_y_deg"].get<double>(), 0.7 * 180 / std::numbers::pi, 1e-4);
  auto ortho =
      run_phong("render " + file + " -o " + out + " --size 64x64 --camera 1 --save-scene " +
                ::testing::TempDir() + "cameras_ortho.json");
  ASSERT_EQ(ortho.exit_code, 0) << ortho.err;
  const Json ortho_scene = Json::parse(read_all(::testing::TempDir() + "cameras_ortho.json"));
  EXPECT_EQ(ortho_scene["camera"]["projection"], "orthographic");
  EXPECT_EQ(ortho_scene["camera"]["ortho_height"], 2);  // 2 ymag
  auto missing = run_phong("render " + file + " -o " + out + " --camera nope");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("has no camera \"nope\" (it has camera 0, camera 1)"),
            std::string::npos)
      << missing.err;
  auto both = run_phong("render " + file + " -o " + out + " --camera 0 --view front");
  EXPECT_EQ(both.exit_code, 2);
}

// --ortho frames a model with an orthographic camera: what the perspective one spans at the
// model's centre, from the same eye.
TEST(ModelCamera, OrthoFramesTheModelOrthographically) {
  const std::string model = std::string(PHONG_EXAMPLES_DIR) + "/two-materials.obj";
  const std::string dir = ::testing::TempDir();
  ASSERT_EQ(run_phong("validate " + model + " --save-scene " + dir + "persp.json").exit_code, 0);
  auto r = run_phong("render " + model + " --ortho --size 96x72 -o " + dir + "ortho.png" +
                     " --save-scene " + dir + "ortho.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json persp = Json::parse(read_all(dir + "persp.json"))["camera"];
  const Json ortho = Json::parse(read_all(dir + "ortho.json"))["camera"];
  EXPECT_EQ(ortho["projection"], "orthographic");
  EXPECT_EQ(ortho["eye"], persp["eye"]);
  double distance = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = persp["target"][k].get<double>() - persp["eye"][k].get<double>();
    distance += d * d;
  }
  const double height =
      2 * std::sqrt(distance) * std::tan(persp["fov_y_deg"].get<double>() * std::numbers::pi / 360);
  EXPECT_NEAR(ortho["ortho_height"].get<double>(), height, 1e-4 * height);
  EXPECT_EQ(
      run_phong("render " + kGltf + "/cameras/Cameras.gltf --ortho --camera 0 -o " + dir + "x.png")
          .exit_code,
      2);
  EXPECT_EQ(run_phong("render --ortho -o " + dir + "x.png").exit_code, 2);  // not a model
}

// A model's own materials are in the scene made for it, by name: --set reaches them (here the
// ambient reflectance, which the global ambient term shows directly).
TEST(ModelMaterials, SetReachesAModelsOwnMaterialsByName) {
  struct Case {
    std::string model, material;
    int x, y;
  };
  const Case cases[] = {
      {kGltf + "/BoxTextured-glTF-Binary/BoxTextured.glb", "Texture", 80, 60},
      {std::string(PHONG_EXAMPLES_DIR) + "/two-materials.obj", "brick", 80, 60},
  };
  for (const Case& c : cases) {
    auto before = run_phong("explain " + c.model + " " + std::to_string(c.x) + " " +
                            std::to_string(c.y) + " --size 160x120 --json");
    ASSERT_EQ(before.exit_code, 0) << before.err;
    const Json b = Json::parse(before.out);
    ASSERT_EQ(b["material"], c.material) << c.model;
    auto after = run_phong("explain " + c.model + " " + std::to_string(c.x) + " " +
                           std::to_string(c.y) + " --size 160x120 --json --set '/materials/" +
                           c.material + "/ambient=[0.5,0.25,0.125]'");
    ASSERT_EQ(after.exit_code, 0) << after.err;
    const Json a = Json::parse(after.out);
    const Json save = Json::parse(run_phong("validate " + c.model + " --save-scene " +
                                            ::testing::TempDir() + "model_materials.json")
                                              .exit_code == 0
                                      ? read_all(::testing::TempDir() + "model_materials.json")
                                      : std::string("{}"));
    const Json& original = save["materials"][c.material]["ambient"];
    ASSERT_TRUE(original.is_array()) << save.dump();
    const double wanted[3] = {0.5, 0.25, 0.125};
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(
          a["lighting"]["global_ambient"][k].get<double>(),
          b["lighting"]["global_ambient"][k].get<double>() * wanted[k] / original[k].get<double>(),
          1e-6)
          << c.model << " channel " << k;
  }
}

}  // namespace
}  // namespace phong::test
