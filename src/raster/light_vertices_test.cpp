#include "pipeline.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using namespace testing;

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

}  // namespace
}  // namespace phong
