// The data-set images (RenderOutput): depth and window depth, coverage, object, instance and
// material ids, camera-space normals, on scenes whose values are known.
#include "phong/raster/render.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using namespace testing;

// Appends the quad [x0, x1] x [-4, 4] at depth z (facing +z) in material m.
void add_quad(TriangleMesh& mesh, float x0, float x1, float z, std::uint32_t m) {
  const auto v = std::uint32_t(mesh.positions.size());
  for (Vec3 p : {Vec3{x0, -4, z}, Vec3{x1, -4, z}, Vec3{x1, 4, z}, Vec3{x0, 4, z}}) {
    mesh.positions.push_back(p);
    mesh.normals.push_back({0, 0, 1});
  }
  mesh.triangles.push_back({v, v + 1, v + 2});
  mesh.triangles.push_back({v, v + 2, v + 3});
  mesh.triangle_materials.push_back(m);
  mesh.triangle_materials.push_back(m);
}

// 8 x 8 pixels of one world unit each, x from -4 to 4, seen from z = 5 along -z.
TestScene pixel_grid(Projection projection) {
  TestScene s;
  s.camera = {{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 60, 1, 11, projection, 8};
  s.settings.width = s.settings.height = 8;
  s.lights = {directional_light({0, 0, -1})};
  s.materials.resize(2);
  return s;
}

TEST(DataAovs, APlaneAtAKnownDistanceHasThatDepthAndItsWindowDepth) {
  for (Projection projection : {Projection::perspective, Projection::orthographic}) {
    TestScene s = pixel_grid(projection);
    add_quad(s.mesh, -40, 40, -1, 0);  // 6 from the eye, filling the view
    s.settings.aovs.depth = s.settings.aovs.window_depth = true;
    s.settings.samples = 4;
    const RenderOutput out = s.draw();
    // glOrtho's depth is linear in the distance d; gluPerspective's is (f + n - 2 f n / d) /
    // (f - n), from [-1, 1] to [0, 1].
    const double n = 1, f = 11, d = 6;
    const double window = projection == Projection::orthographic
                              ? (d - n) / (f - n)
                              : ((f + n - 2 * f * n / d) / (f - n) + 1) / 2;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        EXPECT_NEAR(out.depth->at(x, y).r, d, 2e-5) << x << "," << y;
        EXPECT_NEAR(out.window_depth->at(x, y).r, window, 1e-6) << x << "," << y;
        EXPECT_EQ(out.window_depth->at(x, y).g, out.window_depth->at(x, y).r);
      }
  }
}

TEST(DataAovs, AHalfCoveredEdgePixelHasHalfCoverageAndNothingIsTheClearDepth) {
  TestScene s = pixel_grid(Projection::orthographic);
  add_quad(s.mesh, -4, 0.5f, 0, 0);  // to the middle of column 4
  s.settings.samples = 4;            // the rotated grid: two samples each side of a pixel's middle
  s.settings.aovs.coverage = s.settings.aovs.window_depth = s.settings.aovs.depth = true;
  const RenderOutput out = s.draw();
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(out.coverage->at(x, y).r, 1);
    EXPECT_EQ(out.coverage->at(4, y).r, 0.5f);
    for (int x = 5; x < 8; ++x) {
      EXPECT_EQ(out.coverage->at(x, y).r, 0);
      EXPECT_EQ(out.window_depth->at(x, y).r, 1);  // glClearDepth's
      EXPECT_EQ(out.depth->at(x, y).r, 0);
    }
    // The covered samples' depth, not half of it.
    EXPECT_NEAR(out.depth->at(4, y).r, 5, 2e-5);
  }
}

TEST(DataAovs, TwoObjectsHaveTheirIdsAndMaterialsAndTheBackgroundZero) {
  for (int samples : {1, 4, 5}) {
    TestScene s = pixel_grid(Projection::orthographic);
    add_quad(s.mesh, -4, -0.5f, 0, 1);  // object 1, material 2
    add_quad(s.mesh, 0.5f, 2, -1, 0);   // object 2, material 1
    add_quad(s.mesh, 2, 3, -1, 1);      // object 3, material 2
    const std::uint32_t first[] = {0, 2, 4, 6};
    s.settings.samples = samples;
    s.settings.aovs.object_id = s.settings.aovs.material_id = true;
    DrawInput input = s.input();
    input.object_first_triangle = first;
    const RenderOutput out = render(input);
    // Columns 3 and 4 are half covered (checked below), 7 is background.
    const std::uint32_t objects[8] = {1, 1, 1, 0, 0, 2, 3, 0};
    const std::uint32_t materials[8] = {2, 2, 2, 0, 0, 1, 2, 0};
    for (int y = 0; y < 8; ++y)
      for (int x : {0, 1, 2, 5, 6, 7}) {
        EXPECT_EQ(out.object_id->at(x, y), objects[x]) << x << "," << y << " at " << samples;
        EXPECT_EQ(out.material_id->at(x, y), materials[x]) << x << "," << y;
      }
    // Column 3 is half object 1 (x < -0.5), half background, and column 4 half background,
    // half object 2: the object has each.
    if (samples == 4)
      for (int y = 0; y < 8; ++y) {
        EXPECT_EQ(out.object_id->at(3, y), 1) << y;
        EXPECT_EQ(out.object_id->at(4, y), 2) << y;
      }
  }
}

TEST(DataAovs, WithoutObjectsTheWholeMeshIsObjectOne) {
  TestScene s = pixel_grid(Projection::orthographic);
  add_quad(s.mesh, -40, 40, 0, 0);
  s.settings.aovs.object_id = true;
  const RenderOutput out = s.draw();
  EXPECT_EQ(out.object_id->at(3, 3), 1);
  s.settings.aovs.instance_id = true;
  EXPECT_EQ(s.draw().instance_id->at(3, 3), 1);  // and instance 1
}

TEST(DataAovs, InstancesAreNumberedApartFromObjects) {
  TestScene s = pixel_grid(Projection::orthographic);
  add_quad(s.mesh, -4, -2, 0, 0);  // object 1: instances 1 and 2
  add_quad(s.mesh, -2, 0, 0, 0);
  add_quad(s.mesh, 0, 4, 0, 1);  // object 2: instance 3
  const std::uint32_t objects[] = {0, 4, 6}, instances[] = {0, 2, 4, 6};
  s.settings.aovs.object_id = s.settings.aovs.instance_id = true;
  DrawInput input = s.input();
  input.object_first_triangle = objects;
  input.instance_first_triangle = instances;
  const RenderOutput out = render(input);
  const std::uint32_t object_of[8] = {1, 1, 1, 1, 2, 2, 2, 2},
                      instance_of[8] = {1, 1, 2, 2, 3, 3, 3, 3};
  for (int x = 0; x < 8; ++x) {
    EXPECT_EQ(out.object_id->at(x, 5), object_of[x]) << x;
    EXPECT_EQ(out.instance_id->at(x, 5), instance_of[x]) << x;
  }
  EXPECT_FALSE(out.material_id);  // not asked for
}

// A float holds whole numbers exactly only up to 2^24: 2^24 + 1 would come out as 2^24.
TEST(DataAovs, IdsAbove2To24AreExact) {
  TestScene s = pixel_grid(Projection::orthographic);
  add_quad(s.mesh, -4, 0, 0, 0);
  add_quad(s.mesh, 0, 4, 0, 0);
  // 2^24 + 1 objects (instances) own no triangle, then the quads are the next two.
  const std::uint32_t big = (1u << 24) + 1;
  std::vector<std::uint32_t> first(big, 0);
  first.push_back(2);
  first.push_back(4);
  s.settings.aovs.object_id = s.settings.aovs.instance_id = true;
  DrawInput input = s.input();
  input.object_first_triangle = first;
  input.instance_first_triangle = first;
  const RenderOutput out = render(input);
  EXPECT_EQ(out.object_id->at(1, 1), big);
  EXPECT_EQ(out.object_id->at(6, 1), big + 1);
  EXPECT_EQ(out.instance_id->at(1, 1), big);
  EXPECT_EQ(out.instance_id->at(6, 1), big + 1);
}

TEST(DataAovs, CameraNormalsAreTheNormalsInEyeSpace) {
  TestScene s = pixel_grid(Projection::perspective);
  // Seen from +x: the quad's +z normal points to the image's left, eye space's -x.
  s.camera.eye = {5, 0, 0};
  s.camera.target = {0, 0, 0};
  TriangleMesh& mesh = s.mesh;
  add_quad(mesh, -40, 40, 0, 0);
  for (Vec3& p : mesh.positions) p = {p.z, p.y, p.x};  // the quad in the plane x = 0 ...
  for (Vec3& n : mesh.normals) n = {1, 0, 0};          // ... facing the eye
  s.settings.aovs.camera_normal = true;
  const RenderOutput out = s.draw();
  EXPECT_FALSE(out.normal);  // made for camera_normal, not asked for
  const Color n = out.camera_normal->at(4, 4);
  EXPECT_NEAR(n.r, 0, 1e-6);
  EXPECT_NEAR(n.g, 0, 1e-6);
  EXPECT_NEAR(n.b, 1, 1e-6);  // towards the viewer
  s.camera.eye = {5, 0, 0.001f};
  s.settings.aovs.normal = true;
  const RenderOutput both = s.draw();
  EXPECT_TRUE(both.normal);
  EXPECT_NEAR(both.normal->at(4, 4).r, 1, 1e-6);
}

}  // namespace
}  // namespace phong
