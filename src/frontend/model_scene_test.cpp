#include "phong/frontend/model_scene.hpp"
#include "phong/frontend/prepared_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

namespace phong {
namespace {

// A long thin box, off the origin: framing must follow its bounds, not assume a unit model.
TriangleMesh off_centre_box() {
  TriangleMesh m = make_cube(1);
  transform_mesh(m, translation({40, -3, 7}) * scaling({6, 1, 0.5f}));
  return m;
}

// Where the vertex lands in normalised device coordinates.
Vec3 ndc_of(const Camera& c, float aspect, const Vec3& p) {
  Mat4 clip_from_world = perspective(c.fov_y_deg * 3.14159265f / 180, aspect, c.near, c.far) *
                         look_at(c.eye, c.target, c.up);
  Vec4 clip = transform_point(clip_from_world, p);
  return {clip.x / clip.w, clip.y / clip.w, clip.z / clip.w};
}

TEST(FrameCamera, KeepsEveryVertexInsideTheMarginFromEveryView) {
  TriangleMesh box = off_centre_box();
  for (ViewPreset view :
       {ViewPreset::three_quarter, ViewPreset::front, ViewPreset::back, ViewPreset::left,
        ViewPreset::right, ViewPreset::top, ViewPreset::bottom, ViewPreset::iso}) {
    for (float aspect : {0.5f, 4.0f / 3, 2.5f}) {
      Camera c = frame_camera(box, view, aspect);
      float widest = 0;
      for (const Vec3& p : box.positions) {
        Vec3 ndc = ndc_of(c, aspect, p);
        EXPECT_LE(std::abs(ndc.x), 0.851f) << name_of(view) << " aspect " << aspect;
        EXPECT_LE(std::abs(ndc.y), 0.851f) << name_of(view) << " aspect " << aspect;
        EXPECT_GT(ndc.z, -1) << name_of(view);
        EXPECT_LT(ndc.z, 1) << name_of(view);
        widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
      }
      // Framed tightly: some vertex reaches the margin.
      EXPECT_GT(widest, 0.8f) << name_of(view) << " aspect " << aspect;
    }
  }
}

TEST(FrameCamera, LooksAtTheModelFromTheNamedSide) {
  TriangleMesh box = off_centre_box();
  Camera front = frame_camera(box, ViewPreset::front, 1);
  EXPECT_GT(front.eye.z, front.target.z);
  EXPECT_FLOAT_EQ(front.eye.x, front.target.x);
  Camera top = frame_camera(box, ViewPreset::top, 1);
  EXPECT_GT(top.eye.y, top.target.y);
  Camera left = frame_camera(box, ViewPreset::left, 1);
  EXPECT_LT(left.eye.x, left.target.x);
}

TEST(FrameCamera, TurnsTheGenericViewsTowardsAFlatModelsFace) {
  // A square containing the documented three-quarter direction (35 degrees right, 25 up): seen
  // from there it is exactly edge-on.
  float a = 35 * 3.14159265f / 180, e = 25 * 3.14159265f / 180;
  Vec3 along{std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
  Vec3 across = normalize_or_zero(cross(along, Vec3{0, 1, 0}));
  TriangleMesh square;
  for (float s : {-1.0f, 1.0f})
    for (float t : {-1.0f, 1.0f})
      square.positions.push_back(Vec3{3, 1, 2} + s * along + t * across);
  square.triangles = {{0, 1, 3}, {0, 3, 2}};
  Vec3 normal = normalize_or_zero(cross(along, across));
  for (ViewPreset view : {ViewPreset::three_quarter, ViewPreset::iso}) {
    Camera c = frame_camera(square, view, 4.0f / 3);
    Vec3 toward_eye = normalize_or_zero(c.eye - c.target);
    EXPECT_GE(std::abs(dot(toward_eye, normal)), 0.5f - 1e-5f) << name_of(view);
  }
  // An axis view is what it says, even edge-on.
  Camera top = frame_camera(make_plane(1, 1), ViewPreset::front, 1);
  EXPECT_FLOAT_EQ(top.eye.y, top.target.y);
}

Vec3 toward_eye_of(const Camera& c) { return normalize_or_zero(c.eye - c.target); }

void expect_near(const Vec3& a, const Vec3& b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-6f) << what;
  EXPECT_NEAR(a.y, b.y, 1e-6f) << what;
  EXPECT_NEAR(a.z, b.z, 1e-6f) << what;
}

TEST(FrameCamera, AnOrbitFromTheFrontReachesTheOtherAxisViews) {
  // A cube frames alike from every axis: the orbits land on the named views' directions.
  TriangleMesh cube = make_cube(1);
  auto from_front = [&](float azimuth, float elevation) {
    return frame_camera(cube, ViewPreset::front, 1, 30, {azimuth, elevation, 1});
  };
  const Camera right = frame_camera(cube, ViewPreset::right, 1);
  const Camera top = frame_camera(cube, ViewPreset::top, 1);
  const Camera back = frame_camera(cube, ViewPreset::back, 1);
  expect_near(toward_eye_of(from_front(90, 0)), toward_eye_of(right), "azimuth 90: right");
  expect_near(toward_eye_of(from_front(180, 0)), toward_eye_of(back), "azimuth 180: back");
  expect_near(toward_eye_of(from_front(0, 90)), toward_eye_of(top), "elevation 90: top");
  // Over the top the up axis turns with the eye: the top view's up, not a degenerate one.
  expect_near(from_front(0, 90).up, top.up, "elevation 90: top's up");
  // The documented three-quarter view is 35 degrees right of the front and 25 above.
  expect_near(toward_eye_of(from_front(35, 25)),
              toward_eye_of(frame_camera(cube, ViewPreset::three_quarter, 1)), "35, 25");
}

TEST(FrameCamera, AnOrbitKeepsEveryVertexInsideTheMargin) {
  TriangleMesh box = off_centre_box();
  for (float azimuth : {-170.0f, -30.0f, 45.0f, 400.0f})
    for (float elevation : {-80.0f, 10.0f, 89.0f, 135.0f}) {
      Camera c = frame_camera(box, ViewPreset::three_quarter, 1.5f, 30, {azimuth, elevation, 1});
      for (const Vec3& p : box.positions) {
        Vec3 ndc = ndc_of(c, 1.5f, p);
        EXPECT_LE(std::abs(ndc.x), 0.851f) << azimuth << " " << elevation;
        EXPECT_LE(std::abs(ndc.y), 0.851f) << azimuth << " " << elevation;
      }
    }
}

TEST(FrameCamera, ZoomDividesTheFramedDistance) {
  // At the origin, so the eye's coordinates hold the distance exactly (at the off-centre box's
  // x = 40 a float position is only good to 4e-6).
  TriangleMesh box = make_cube(1);
  const Camera framed = frame_camera(box, ViewPreset::left, 1);
  const Camera zoomed = frame_camera(box, ViewPreset::left, 1, 30, {0, 0, 2});
  EXPECT_FLOAT_EQ(length(zoomed.eye - zoomed.target), length(framed.eye - framed.target) / 2);
  EXPECT_GT(zoomed.near, 0);
  // Closer than the model's own depth (zoom 100 puts the eye inside it): a near plane still.
  const Camera inside = frame_camera(box, ViewPreset::left, 1, 30, {0, 0, 100});
  EXPECT_GT(inside.near, 0);
  EXPECT_GT(inside.far, inside.near);
}

TEST(ViewOrbit, NamesTheFieldThatCannotFrameAView) {
  EXPECT_FALSE(find_view_orbit_problem({}));
  EXPECT_EQ(find_view_orbit_problem({0, 0, 0}), "zoom: 0 is not in [0.01, 100]");
  EXPECT_EQ(find_view_orbit_problem({0, 0, 101}), "zoom: 101 is not in [0.01, 100]");
  EXPECT_EQ(find_view_orbit_problem({NAN, 0, 1}), "azimuth: nan is not a finite angle");
  EXPECT_EQ(find_view_orbit_problem({0, INFINITY, 1}), "elevation: inf is not a finite angle");
}

TEST(SceneForMesh, UsesTheDefaultMaterialAndThreeLights) {
  auto scene = scene_for_mesh(off_centre_box(), "box.obj");
  ASSERT_TRUE(scene) << scene.error().message;
  EXPECT_TRUE(scene.value().warnings.empty());
  ASSERT_EQ(scene.value().materials.size(), 1u);
  EXPECT_EQ(scene.value().materials[0].name, "model");
  ASSERT_EQ(scene.value().objects.size(), 1u);
  EXPECT_EQ(scene.value().objects[0].material, "model");
  EXPECT_EQ(scene.value().lights.size(), 3u);
  // Named, so that --set /lights/key/diffuse reaches one.
  EXPECT_EQ(scene.value().light_names, (std::vector<std::string>{"key", "fill", "rim"}));
}

TEST(SceneForMesh, KeepsTheModelsOwnMaterials) {
  TriangleMesh box = off_centre_box();
  box.materials.push_back({"red", Material{}, std::nullopt});
  auto scene = scene_for_mesh(box, "box.obj");
  ASSERT_TRUE(scene);
  // Listed by name, as read, so that --set reaches them; the object still draws the file's.
  ASSERT_EQ(scene.value().materials.size(), 1u);
  EXPECT_EQ(scene.value().materials[0].name, "red");
  EXPECT_EQ(scene.value().materials[0].material.diffuse, Material{}.diffuse);
  EXPECT_EQ(scene.value().materials[0].material.ambient, Material{}.ambient);
  EXPECT_FALSE(scene.value().objects[0].material.has_value());
}

TEST(SceneForMesh, RefusesAMeshWithoutTriangles) {
  TriangleMesh points;
  points.positions = {{0, 0, 0}, {1, 0, 0}};
  auto scene = scene_for_mesh(points, "cloud.obj");
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().message.find("cloud.obj: has no triangles"), std::string::npos);
}

TEST(SceneForMesh, RefusesAMeshAtOnePoint) {
  TriangleMesh dot;
  dot.positions = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  dot.triangles = {{0, 1, 2}};
  EXPECT_FALSE(scene_for_mesh(dot, "dot.obj"));
}

TEST(SceneTextForMesh, WritesTheMeshPathRelativeToTheSceneFolder) {
  ModelSceneOptions options;
  options.scene_dir = "/data/scenes";
  auto text = scene_text_for_mesh(off_centre_box(), "/data/models/box.obj", options);
  ASSERT_TRUE(text);
  EXPECT_NE(text.value().find("\"../models/box.obj\""), std::string::npos) << text.value();
}

// Bytes this process has read from files and pipes so far (Linux's /proc/self/io, rchar).
std::uint64_t bytes_read_so_far() {
  std::ifstream io("/proc/self/io");
  std::string key;
  std::uint64_t value = 0;
  while (io >> key >> value)
    if (key == "rchar:") return value;
  return 0;
}

// What `phong render model.stl` does (apps/phong/scene_flags.cpp, render_setup.cpp): the model
// is read into MeshFiles to frame it, and the world is built from the same MeshFiles.
TEST(SceneForMesh, FramesAndDrawsAModelFromOneReadingOfItsFile) {
  constexpr std::uint32_t kTriangles = 80'000;  // 4 MB
  std::string stl(84 + 50 * std::size_t(kTriangles), '\0');
  std::memcpy(stl.data() + 80, &kTriangles, 4);
  for (std::uint32_t t = 0; t < kTriangles; ++t) {
    const float x = float(t % 400), y = float(t / 400);
    const float corners[9] = {x, y, 0, x + 1, y, 0, x, y + 1, 0.5f};
    std::memcpy(stl.data() + 84 + 50 * std::size_t(t) + 12, corners, sizeof corners);
  }
  const auto path = std::filesystem::path(::testing::TempDir()) / "read_once.stl";
  std::ofstream(path, std::ios::binary) << stl;

  const std::uint64_t before = bytes_read_so_far();
  MeshFiles files;
  auto model = files.read(path, {});
  ASSERT_TRUE(model) << model.error().message;
  auto scene = scene_for_mesh(model.value()->mesh, path, ModelSceneOptions{});
  ASSERT_TRUE(scene) << scene.error().message;
  auto prepared = prepare_scene(std::move(scene).value(), OutputKind::fixed_point, {}, &files);
  const std::uint64_t read = bytes_read_so_far() - before;
  ASSERT_TRUE(prepared) << prepared.error().message;
  EXPECT_EQ(prepared.value().world.mesh.triangle_count(), kTriangles);
  EXPECT_GE(read, stl.size());
  EXPECT_LT(read, stl.size() + stl.size() / 2) << "the model was read more than once";
}

TEST(SceneForModel, NamesTheFormatsItReads) {
  auto scene = scene_for_model("car.fbx");
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().message.find(".obj, .ply, .stl"), std::string::npos);
}

TEST(ViewPreset, NamesRoundTrip) {
  for (ViewPreset v :
       {ViewPreset::three_quarter, ViewPreset::front, ViewPreset::back, ViewPreset::left,
        ViewPreset::right, ViewPreset::top, ViewPreset::bottom, ViewPreset::iso})
    EXPECT_EQ(parse_view_preset(name_of(v)), v);
  EXPECT_FALSE(parse_view_preset("side"));
}

}  // namespace
}  // namespace phong
