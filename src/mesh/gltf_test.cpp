#include "phong/lighting/pbr.hpp"
#include "phong/mesh/load.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "support/base64.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>

namespace phong {
namespace {

using Json = nlohmann::ordered_json;
using test::base64;

const std::string kModels = PHONG_ASSIMP_MODELS "/glTF2/";

// An asset written by a test: accessors over one buffer held as a data: URI.
struct Asset {
  Json root = {{"asset", {{"version", "2.0"}}}};
  std::vector<std::uint8_t> bin;

  template <class T>
  std::size_t add_view(const std::vector<T>& values) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + values.size() * sizeof(T));
    std::memcpy(bin.data() + offset, values.data(), values.size() * sizeof(T));
    root["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    return root["bufferViews"].size() - 1;
  }
  template <class T>
  std::size_t add_accessor(const std::vector<T>& values, int component_type, const char* type,
                           std::size_t count) {
    std::size_t view = add_view(values);
    root["accessors"].push_back({{"bufferView", view},
                                 {"componentType", component_type},
                                 {"type", type},
                                 {"count", count}});
    return root["accessors"].size() - 1;
  }
  std::size_t positions(const std::vector<float>& xyz) {
    return add_accessor(xyz, 5126, "VEC3", xyz.size() / 3);
  }
  std::size_t indices(const std::vector<std::uint16_t>& i) {
    return add_accessor(i, 5123, "SCALAR", i.size());
  }
  std::string text() {
    Json r = root;
    r["buffers"] = Json::array({{{"byteLength", bin.size()},
                                 {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    return r.dump();
  }
};

Result<LoadedMesh> parse(Asset& a) { return parse_gltf(a.text(), "t.gltf", std::nullopt); }

std::string error_of(Asset& a) {
  auto r = parse(a);
  return r ? "(no error)" : r.error().message;
}

// One triangle in z = 0, counter-clockwise seen from +z, drawn by one node.
Asset one_triangle() {
  Asset a;
  std::size_t p = a.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  a.root["meshes"] =
      Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", p}}}}})}}});
  a.root["nodes"] = Json::array({{{"mesh", 0}}});
  a.root["scenes"] = Json::array({{{"nodes", {0}}}});
  return a;
}

TEST(GltfBase64, EncodesAsTheTestsNeed) {
  EXPECT_EQ(base64({'M', 'a', 'n'}), "TWFu");
  EXPECT_EQ(base64({'M', 'a'}), "TWE=");
  EXPECT_EQ(base64({'M'}), "TQ==");
}

TEST(Gltf, ReadsATriangleWithFlatNormalsWhenItHasNone) {
  Asset a = one_triangle();
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  ASSERT_EQ(m.triangle_count(), 1u);
  ASSERT_EQ(m.normals.size(), 3u);
  for (const Vec3& n : m.normals) EXPECT_EQ(n, (Vec3{0, 0, 1}));
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].name, "model");  // no material: phong's default
}

TEST(Gltf, DrawsAMeshOncePerNodeThatNamesIt) {
  Asset a = one_triangle();
  a.root["nodes"] =
      Json::array({{{"children", {1, 2}}},
                   {{"mesh", 0}, {"translation", {5, 0, 0}}},
                   {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 7, 0, 1}}}});
  a.root["scenes"] = Json::array({{{"nodes", {0}}}});
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.positions[m.triangles[0][0]], (Vec3{5, 0, 0}));
  EXPECT_EQ(m.positions[m.triangles[1][0]], (Vec3{0, 7, 0}));
}

TEST(Gltf, NumbersEachNodesPlacementOfAMeshAsAnInstance) {
  Asset a = one_triangle();
  const Json primitive = a.root["meshes"][0]["primitives"][0];
  a.root["meshes"][0]["primitives"].push_back(primitive);  // two primitives: one instance
  a.root["nodes"] = Json::array({{{"children", {1, 2, 3}}},
                                 {{"mesh", 0}, {"translation", {5, 0, 0}}},
                                 {{"mesh", 0}, {"scale", {0, 1, 1}}},  // flat: not drawn
                                 {{"mesh", 0}, {"translation", {0, 7, 0}}}});
  a.root["scenes"] = Json::array({{{"nodes", {0}}}});
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r.value().mesh.triangle_count(), 4u);
  // Nodes 1, 2 and 3 place mesh 0: instances 0 (triangles 0, 1), 1 (none), 2 (2, 3).
  EXPECT_EQ(r.value().instance_first_triangle, (std::vector<std::uint32_t>{0, 2, 2, 4}));
  EXPECT_EQ(r.value().instance_nodes,
            (std::vector<std::string>{"/nodes/1", "/nodes/2", "/nodes/3"}));
  const TriangleMesh& m = r.value().mesh;
  EXPECT_EQ(m.positions[m.triangles[2][0]], (Vec3{0, 7, 0}));
}

TEST(Gltf, RotatesByTheNodesQuaternion) {
  Asset a = one_triangle();
  // 90 degrees about +z: x goes to y.
  const float h = std::sqrt(0.5f);
  a.root["nodes"][0]["rotation"] = {0, 0, h, h};
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  const Vec3 x = m.positions[m.triangles[0][1]];
  EXPECT_NEAR(x.x, 0, 1e-6);
  EXPECT_NEAR(x.y, 1, 1e-6);
}

TEST(Gltf, StripsAndFansFaceOneWay) {
  for (int mode : {5, 6}) {
    Asset a;
    // A quad as a strip (0 1 2 3 zig-zag) or a fan (around 0), all counter-clockwise from +z.
    std::vector<float> p = mode == 5 ? std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}
                                     : std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    std::size_t pos = a.positions(p);
    a.root["meshes"] = Json::array(
        {{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}, {"mode", mode}}})}}});
    a.root["nodes"] = Json::array({{{"mesh", 0}}});
    a.root["scenes"] = Json::array({{{"nodes", {0}}}});
    auto r = parse(a);
    ASSERT_TRUE(r) << r.error().message;
    const TriangleMesh& m = r.value().mesh;
    ASSERT_EQ(m.triangle_count(), 2u) << "mode " << mode;
    for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(m.normals[3 * t].z, 0.99f) << "mode " << mode;
  }
}

TEST(Gltf, ReadsNormalizedTexcoordsAndFlipsTToOpenGLs) {
  Asset a = one_triangle();
  std::size_t uv =
      a.add_accessor(std::vector<std::uint8_t>{0, 0, 255, 0, 0, 255, 0, 0}, 5121, "VEC2", 3);
  a.root["accessors"][uv]["normalized"] = true;
  a.root["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  ASSERT_EQ(m.uvs.size(), 3u);
  EXPECT_EQ(m.uvs[m.triangles[0][0]], (Vec2{0, 1}));  // glTF's top-left is t = 1
  EXPECT_EQ(m.uvs[m.triangles[0][1]], (Vec2{1, 1}));
  EXPECT_EQ(m.uvs[m.triangles[0][2]], (Vec2{0, 0}));
}

TEST(Gltf, ReadsTangentsAndIgnoresThemWithoutNormals) {
  Asset a = one_triangle();
  std::size_t n = a.add_accessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, 5126, "VEC3", 3);
  std::size_t t =
      a.add_accessor(std::vector<float>{1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, 1}, 5126, "VEC4", 3);
  auto& attributes = a.root["meshes"][0]["primitives"][0]["attributes"];
  attributes["TANGENT"] = t;
  attributes["NORMAL"] = n;
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r.value().warnings.empty()) << r.value().warnings.front();
  const TriangleMesh& m = r.value().mesh;
  ASSERT_EQ(m.tangents.size(), 3u);
  EXPECT_EQ(m.tangents[1].w, -1);
  EXPECT_EQ(m.tangents[0].x, 1);
  // Section 3.7.2.1: with flat normals made, the file's tangents are ignored.
  attributes.erase("NORMAL");
  auto flat = parse(a);
  ASSERT_TRUE(flat) << flat.error().message;
  EXPECT_TRUE(flat.value().mesh.tangents.empty());
  // A TANGENT of three components is refused, naming the attribute.
  attributes["TANGENT"] = n;
  EXPECT_NE(error_of(a).find("attributes/TANGENT"), std::string::npos) << error_of(a);
}

TEST(Gltf, ReadsASecondUvSetForTheMapsThatNameIt) {
  Asset a = one_triangle();
  std::size_t uv0 = a.add_accessor(std::vector<float>{0, 0, 1, 0, 0, 1}, 5126, "VEC2", 3);
  std::size_t uv1 = a.add_accessor(std::vector<float>{0.5f, 0, 1, 0.25f, 0, 1}, 5126, "VEC2", 3);
  auto& attributes = a.root["meshes"][0]["primitives"][0]["attributes"];
  attributes["TEXCOORD_0"] = uv0;
  attributes["TEXCOORD_1"] = uv1;
  a.root["images"] = Json::array({{{"uri", "data:image/png;base64,AAAA"}}});
  a.root["textures"] = Json::array({{{"source", 0}}});
  a.root["materials"] = Json::array({{{"occlusionTexture", {{"index", 0}, {"texCoord", 1}}},
                                      {"emissiveTexture", {{"index", 0}, {"texCoord", 2}}}}});
  a.root["meshes"][0]["primitives"][0]["material"] = 0;
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  ASSERT_EQ(m.second_uvs.size(), 3u);
  EXPECT_EQ(m.second_uvs[m.triangles[0][0]], (Vec2{0.5f, 1}));  // t = 1 - v, as TEXCOORD_0
  EXPECT_EQ(m.second_uvs[m.triangles[0][1]], (Vec2{1, 0.75f}));
  ASSERT_TRUE(m.materials.at(0).pixel_maps.occlusion.has_value());
  EXPECT_EQ(m.materials[0].pixel_maps.occlusion->uv_set, 1);
  // A third set is not drawn, and said.
  EXPECT_FALSE(m.materials[0].maps.emissive.has_value());
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_NE(r.value().warnings[0].find("TEXCOORD_2"), std::string::npos) << r.value().warnings[0];
}

TEST(Gltf, ReadsTheAlphaOfFourComponentColours) {
  Asset a = one_triangle();
  std::size_t c = a.add_accessor(std::vector<float>{1, 0, 0, 0.5f, 0, 1, 0, 1, 0, 0, 1, 0.25f},
                                 5126, "VEC4", 3);
  a.root["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = c;
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  ASSERT_EQ(m.vertex_alphas.size(), m.positions.size());
  EXPECT_EQ(m.vertex_alphas[m.triangles[0][0]], 0.5f);
  EXPECT_EQ(m.vertex_alphas[m.triangles[0][2]], 0.25f);
  a.root["accessors"][c]["count"] = 3;
  std::size_t bad =
      a.add_accessor(std::vector<float>{1, 0, 0, 1.5f, 0, 1, 0, 1, 0, 0, 1, 1}, 5126, "VEC4", 3);
  a.root["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = bad;
  EXPECT_NE(error_of(a).find("alpha outside [0, 1]"), std::string::npos) << error_of(a);
}

TEST(Gltf, AppliesSparseSubstitutions) {
  Asset a = one_triangle();
  std::size_t idx = a.add_view(std::vector<std::uint16_t>{2, 0});
  std::size_t val = a.add_view(std::vector<float>{0, 3, 0});
  a.root["accessors"][0]["sparse"] = {{"count", 1},
                                      {"indices", {{"bufferView", idx}, {"componentType", 5123}}},
                                      {"values", {{"bufferView", val}}}};
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  EXPECT_EQ(m.positions[m.triangles[0][2]], (Vec3{0, 3, 0}));
}

TEST(Gltf, RefusesAnAccessorReachingPastItsBufferView) {
  Asset a = one_triangle();
  a.root["accessors"][0]["count"] = 4;
  EXPECT_NE(error_of(a).find("t.gltf /accessors/0: 4 elements from byte 0 reach byte 48, past the "
                             "end of its buffer view (36 bytes)"),
            std::string::npos)
      << error_of(a);
}

TEST(Gltf, RefusesABufferViewReachingPastItsBuffer) {
  Asset a = one_triangle();
  a.root["bufferViews"][0]["byteLength"] = 400;
  EXPECT_NE(error_of(a).find("/bufferViews/0: bytes 0 to 400 reach past the end of /buffers/0"),
            std::string::npos)
      << error_of(a);
}

TEST(Gltf, RefusesACountOverTheLimitsBeforeAllocating) {
  Asset a = one_triangle();
  a.root["accessors"][0].erase("bufferView");  // all zeros: would allocate count x 12 bytes
  a.root["accessors"][0]["count"] = 4'000'000'000ull;
  EXPECT_NE(error_of(a).find("/accessors/0/count: 4000000000 is more than"), std::string::npos)
      << error_of(a);
}

TEST(Gltf, RefusesANodeCycleAndASecondParent) {
  Asset a = one_triangle();
  a.root["nodes"] = Json::array({{{"children", {1}}}, {{"children", {0}}, {"mesh", 0}}});
  EXPECT_NE(error_of(a).find("is its own ancestor"), std::string::npos) << error_of(a);
  a.root["nodes"] = Json::array({{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}});
  a.root["scenes"][0]["nodes"] = {0, 1};
  EXPECT_NE(error_of(a).find("/nodes/1/children/0: node 2 is a child twice"), std::string::npos)
      << error_of(a);
}

TEST(Gltf, RefusesOutOfRangeIndicesNamingThem) {
  Asset a = one_triangle();
  a.root["meshes"][0]["primitives"][0]["indices"] = a.indices({0, 1, 3});
  EXPECT_NE(error_of(a).find("/meshes/0/primitives/0/indices: index 3 (element 2 of accessor 1) is "
                             "out of range (3 vertices)"),
            std::string::npos)
      << error_of(a);
}

TEST(Glb, RefusesAChunkLongerThanTheFile) {
  std::string json = R"({"asset":{"version":"2.0"}})";
  while (json.size() % 4) json += ' ';
  auto u32 = [](std::uint32_t v) {
    return std::string{char(v & 255), char(v >> 8 & 255), char(v >> 16 & 255), char(v >> 24)};
  };
  std::string glb = "glTF" + u32(2) + u32(std::uint32_t(20 + json.size())) +
                    u32(std::uint32_t(json.size() + 100)) + "JSON" + json;
  auto r = parse_gltf(glb, "t.glb", std::nullopt);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("t.glb: byte 12: a chunk of"), std::string::npos)
      << r.error().message;
}

// Buffer URIs follow the rule of every path inside a model file (model_paths.hpp): a sibling
// folder's file is read; under a confine folder it is refused, naming the URI's place.
TEST(Gltf, ReadsABufferBesideItsFolderUnlessConfined) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / "gltf_paths";
  fs::remove_all(root);
  fs::create_directories(root / "asset");
  fs::create_directories(root / "data");
  Asset a = one_triangle();
  std::ofstream(root / "data" / "triangle.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(a.bin.data()), std::streamsize(a.bin.size()));
  Json r = a.root;
  r["buffers"] = Json::array({{{"byteLength", a.bin.size()}, {"uri", "..%2Fdata/triangle.bin"}}});
  std::ofstream(root / "asset" / "t.gltf") << r.dump();
  auto loaded = load_mesh(root / "asset" / "t.gltf");
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded.value().mesh.triangle_count(), 1u);
  MeshLimits confined;
  confined.paths.confine = root / "asset";
  auto refused = load_mesh(root / "asset" / "t.gltf", confined);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("t.gltf /buffers/0/uri: "), std::string::npos)
      << refused.error().message;
  EXPECT_NE(refused.error().message.find("triangle.bin"), std::string::npos)
      << refused.error().message;
}

TEST(GltfLights, BecomeTheEquationsLightsAtTheirNodes) {
  Asset a = one_triangle();
  a.root["extensions"]["KHR_lights_punctual"]["lights"] =
      Json::array({{{"type", "spot"},
                    {"color", {1, 0.5, 0.25}},
                    {"intensity", 10},
                    {"range", 4},
                    {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}}});
  a.root["nodes"].push_back(
      {{"translation", {0, 2, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  a.root["scenes"][0]["nodes"] = {0, 1};
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r.value().lights.size(), 1u);
  const Light& l = r.value().lights[0].light;
  EXPECT_EQ(l.type, LightType::spot);
  EXPECT_EQ(l.position, (Vec3{0, 2, 0}));
  EXPECT_EQ(l.direction, (Vec3{0, 0, -1}));
  EXPECT_NEAR(l.diffuse.r, 10 / std::numbers::pi, 1e-6);
  EXPECT_NEAR(l.diffuse.g, 5 / std::numbers::pi, 1e-6);
  EXPECT_EQ(l.attenuation.quadratic, 1);
  EXPECT_EQ(l.attenuation.constant, 0);
  EXPECT_EQ(l.attenuation.range, 4);
  EXPECT_EQ(l.spot_falloff, SpotFalloff::blend);
  EXPECT_FLOAT_EQ(l.cos_cutoff, std::cos(0.5f));
  EXPECT_FLOAT_EQ(l.cos_inner, std::cos(0.2f));
}

TEST(GltfMaterials, MapMetallicRoughnessToThePhongTerms) {
  PbrMaterial dielectric;
  dielectric.base_color = {0.5f, 0.25f, 1};
  dielectric.metallic = 0;
  dielectric.roughness = 0.5f;  // alpha 0.25: n = 2 / 0.0625 - 2 = 30
  Material m = phong_material_from_pbr(dielectric);
  EXPECT_EQ(m.diffuse, dielectric.base_color);
  EXPECT_EQ(m.ambient, m.diffuse);
  EXPECT_FLOAT_EQ(m.shininess, 30);
  EXPECT_FLOAT_EQ(m.specular.r, 0.04f * 38 / 8);
  PbrMaterial metal = dielectric;
  metal.metallic = 1;
  m = phong_material_from_pbr(metal);
  EXPECT_EQ(m.diffuse, (Color{0, 0, 0}));
  EXPECT_FLOAT_EQ(m.specular.g, 0.25f * 38 / 8);
  EXPECT_EQ(shininess_from_roughness(0), kMaxPbrShininess);
  EXPECT_EQ(shininess_from_roughness(1), kMinPbrShininess);  // 2 / 1 - 2 = 0, floored
}

// The asset's triangle drawn once with each of its materials, one primitive each.
void draw_with_each_material(Asset& a) {
  a.root["meshes"][0]["primitives"] = Json::array();
  for (std::size_t m = 0; m < a.root["materials"].size(); ++m)
    a.root["meshes"][0]["primitives"].push_back(
        {{"attributes", {{"POSITION", 0}}}, {"material", m}});
}

TEST(GltfMaterials, ReadTheirExtensionsIntoThePhongTerms) {
  Asset a = one_triangle();
  a.root["materials"] = Json::array(
      {{{"name", "glow"},
        {"emissiveFactor", {1, 0.5, 0}},
        {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}},
       {{"name", "flat"},
        {"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 1}}}},
        {"extensions", {{"KHR_materials_unlit", Json::object()}}}},
       {{"name", "tinted"},
        {"pbrMetallicRoughness", {{"metallicFactor", 0}, {"roughnessFactor", 1}}},
        {"extensions",
         {{"KHR_materials_specular",
           {{"specularFactor", 0.5}, {"specularColorFactor", {2, 1, 0}}}}}}}});
  draw_with_each_material(a);
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const auto& materials = r.value().mesh.materials;
  ASSERT_EQ(materials.size(), 3u);
  EXPECT_EQ(materials[0].material.emissive, (Color{4, 2, 0}));
  EXPECT_EQ(materials[1].material.emissive, (Color{0.2f, 0.4f, 0.6f}));  // unlit: the base colour
  EXPECT_EQ(materials[1].material.diffuse, (Color{0, 0, 0}));
  EXPECT_EQ(materials[1].material.specular, (Color{0, 0, 0}));
  // F0 = min(0.04 specularColorFactor, 1) specularFactor, times (f + 8) / 8 at the floor f = 8.
  EXPECT_FLOAT_EQ(materials[2].material.specular.r, 0.08f * 0.5f * 2);
  EXPECT_FLOAT_EQ(materials[2].material.specular.g, 0.04f * 0.5f * 2);
  EXPECT_EQ(materials[2].material.specular.b, 0);
}

TEST(GltfMaterials, AFullMetalsBaseTextureScalesItsSpecularToo) {
  Asset a = one_triangle();
  a.root["images"] = Json::array({{{"uri", "data:image/png;base64,AAAA"}}});
  a.root["textures"] = Json::array({{{"source", 0}}});
  a.root["materials"] = Json::array(
      {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 1}}}},
       {{"pbrMetallicRoughness",
         {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.5}}}}});
  a.root["meshes"][0]["primitives"] =
      Json::array({{{"attributes", {{"POSITION", 0}}}, {"material", 0}},
                   {{"attributes", {{"POSITION", 0}}}, {"material", 1}}});
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const auto& materials = r.value().mesh.materials;
  ASSERT_EQ(materials.size(), 2u);
  EXPECT_TRUE(materials[0].maps.specular);
  EXPECT_TRUE(materials[0].maps.diffuse);
  EXPECT_FALSE(materials[1].maps.specular);
}

TEST(GltfMaterials, ReadTheirMetallicRoughnessAndOcclusionTexturesAsPixelMaps) {
  // The metallic-roughness texture keeps the factors for the mapping at each pixel (and the
  // full metal's base texture is then not its specular map: the mapping takes it); the occlusion
  // texture keeps its strength. Both are data, read linear; neither is warned about.
  Asset a = one_triangle();
  a.root["images"] = Json::array({{{"uri", "data:image/png;base64,AAAA"}}});
  a.root["textures"] = Json::array({{{"source", 0}}});
  a.root["materials"] = Json::array(
      {{{"pbrMetallicRoughness",
         {{"baseColorTexture", {{"index", 0}}},
          {"metallicFactor", 1},
          {"roughnessFactor", 0.25},
          {"metallicRoughnessTexture", {{"index", 0}}}}},
        {"occlusionTexture", {{"index", 0}, {"strength", 0.75}}},
        {"extensions",
         {{"KHR_materials_specular",
           {{"specularTexture", {{"index", 0}}}, {"specularColorTexture", {{"index", 0}}}}}}}}});
  a.root["meshes"][0]["primitives"][0]["material"] = 0;
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r.value().warnings.empty()) << r.value().warnings.front();
  const MeshMaterial& m = r.value().mesh.materials.at(0);
  ASSERT_TRUE(m.pbr.has_value());
  EXPECT_EQ(m.pbr->metallic, 1);
  EXPECT_EQ(m.pbr->roughness, 0.25f);
  ASSERT_TRUE(m.pixel_maps.metallic_roughness.has_value());
  EXPECT_EQ(m.pixel_maps.metallic_roughness->encoding, ColorEncoding::linear);
  EXPECT_FALSE(m.maps.specular);
  ASSERT_TRUE(m.pixel_maps.occlusion.has_value());
  EXPECT_EQ(m.pixel_maps.occlusion->strength, 0.75f);
  EXPECT_EQ(m.pixel_maps.occlusion->encoding, ColorEncoding::linear);
  // KHR_materials_specular: the factor from the alpha (linear), the colour sRGB-encoded.
  ASSERT_TRUE(m.pixel_maps.specular && m.pixel_maps.specular_color);
  EXPECT_TRUE(m.pixel_maps.specular->reads_alpha);
  EXPECT_EQ(m.pixel_maps.specular->encoding, ColorEncoding::linear);
  EXPECT_FALSE(m.pixel_maps.specular_color->reads_alpha);
  EXPECT_EQ(m.pixel_maps.specular_color->encoding, ColorEncoding::srgb);
  a.root["materials"][0]["occlusionTexture"]["strength"] = 1.5;
  auto refused = parse(a);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("/materials/0/occlusionTexture/strength"),
            std::string::npos)
      << refused.error().message;
}

TEST(GltfMaterials, KeepTheirAlphaModeCutoffAndBaseAlpha) {
  Asset a = one_triangle();
  a.root["materials"] = Json::array(
      {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.3}}}}, {"alphaMode", "BLEND"}},
       {{"alphaMode", "MASK"}, {"alphaCutoff", 0.25}},
       {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.3}}}}}});
  draw_with_each_material(a);
  auto r = parse(a);
  ASSERT_TRUE(r) << r.error().message;
  const auto& materials = r.value().mesh.materials;
  ASSERT_EQ(materials.size(), 3u);
  EXPECT_EQ(materials[0].alpha, (SurfaceAlpha{AlphaMode::blend, 0.3f, 0.5f}));
  EXPECT_EQ(materials[1].alpha, (SurfaceAlpha{AlphaMode::mask, 1, 0.25f}));
  EXPECT_EQ(materials[2].alpha.mode, AlphaMode::opaque);  // the default mode: alpha is not used
  EXPECT_TRUE(r.value().warnings.empty()) << r.value().warnings.front();
  a.root["materials"][1]["alphaMode"] = "CLIP";
  EXPECT_NE(error_of(a).find("/materials/1/alphaMode: \"CLIP\" is not OPAQUE, MASK or BLEND"),
            std::string::npos)
      << error_of(a);
}

TEST(GltfMaterials, RefuseFactorsOutsideTheSpecsRanges) {
  Asset a = one_triangle();
  a.root["materials"] = Json::array({{{"pbrMetallicRoughness", {{"metallicFactor", 1.5}}}}});
  a.root["meshes"][0]["primitives"][0]["material"] = 0;
  EXPECT_NE(
      error_of(a).find("/materials/0/pbrMetallicRoughness/metallicFactor: 1.5 is outside [0, 1]"),
      std::string::npos)
      << error_of(a);
}

TEST(GltfFiles, BinaryAndEmbeddedBoxesLoadTheSame) {
  auto glb = load_mesh(kModels + "BoxTextured-glTF-Binary/BoxTextured.glb");
  auto embedded = load_mesh(kModels + "BoxTextured-glTF-Embedded/BoxTextured.gltf");
  ASSERT_TRUE(glb) << glb.error().message;
  ASSERT_TRUE(embedded) << embedded.error().message;
  const TriangleMesh &a = glb.value().mesh, &b = embedded.value().mesh;
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.uvs, b.uvs);
  EXPECT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.materials.size(), 1u);
  ASSERT_TRUE(a.materials[0].maps.diffuse);
  ASSERT_TRUE(b.materials[0].maps.diffuse);
  ASSERT_TRUE(a.materials[0].maps.diffuse->embedded);
  EXPECT_EQ(*a.materials[0].maps.diffuse->embedded, *b.materials[0].maps.diffuse->embedded);
}

// Every malformed asset of assimp-testmodels' glTF2 folder, with the place its message names.
TEST(GltfFiles, MalformedAssetsAreRefusedNamingThePlace) {
  const std::pair<const char*, const char*> cases[] = {
      {"IndexOutOfRange/IndexOutOfRange.gltf", "/meshes/0/primitives/0/indices: index 255"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "/meshes/0/primitives/0/indices: index 65535"},
      {"MissingBin/BoxTextured.gltf", "/buffers/0/uri: "},
      {"RecursiveNodes/RecursiveNodes.gltf", "/nodes/0: is its own ancestor"},
      {"SchemaFailures/sceneWrongType.gltf", "/scene: expected an index of /scenes"},
      {"TestNoRootNode/NoScene.gltf", "/scene: 0 is not an index of /scenes (0 elements)"},
      {"wrongTypes/badArray.gltf", "/meshes/0/primitives: expected a non-empty array"},
      {"wrongTypes/badExtension.gltf", "KHR_texture_transform: expected an object"},
      {"wrongTypes/badNumber.gltf", "/materials/0/normalTexture"},
      {"wrongTypes/badObject.gltf", "/materials/0/pbrMetallicRoughness: expected an object"},
      {"wrongTypes/badUint.gltf",
       "baseColorTexture/index: expected an index of /textures, found -1"},
      {"IncorrectVertexArrays/Cube.gltf",
       "/meshes/1/primitives/0: 35 vertices for a triangle list"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
       "/accessors/2: element 0 is not finite"},
      {"draco/2CylinderEngine.gltf", "requires KHR_draco_mesh_compression"},
  };
  for (const auto& [file, place] : cases) {
    auto r = load_mesh(kModels + file);
    ASSERT_FALSE(r) << file;
    EXPECT_NE(r.error().message.find(kModels + file), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(place), std::string::npos) << r.error().message;
  }
}

TEST(GltfFiles, AWrongTypedNameIsAWarning) {
  auto r = load_mesh(kModels + "wrongTypes/badString.gltf");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_FALSE(r.value().warnings.empty());
  EXPECT_NE(r.value().warnings[0].find("/scenes/0/name: expected a string"), std::string::npos)
      << r.value().warnings[0];
}

}  // namespace
}  // namespace phong
