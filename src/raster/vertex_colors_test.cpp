#include "vertex_colors.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using namespace testing;

// A plane seen from above under one light that has only an ambient colour: every pixel is
// rho_a I_a, whatever the shading, so each shading's choice of rho_a shows in the image.
TestScene ambient_lit_plane(const Material& m) {
  TestScene s;
  s.mesh = make_plane(4, 2);
  s.materials = {{m, VertexColors::ambient_and_diffuse}};
  Light ambient_only = directional_light({0, -1, 0});
  ambient_only.ambient = {1, 1, 1};
  ambient_only.diffuse = ambient_only.specular = {0, 0, 0};
  s.lights = {ambient_only};
  s.camera = looking_down(3, 40);
  s.settings.width = 16, s.settings.height = 12;
  return s;
}

Material distinct_ambient_and_diffuse() {
  Material m;
  m.ambient = {0.2f, 0.4f, 0.6f};
  m.diffuse = {0.9f, 0.1f, 0.3f};
  return m;
}

TEST(VertexColors, AMeshWithoutColoursIsLitWithTheMaterialsOwnAmbientInEveryShading) {
  // The material takes vertex colours, the mesh has none: OpenGL draws it with the colour
  // material off, so rho_a is the material's ambient, not its diffuse.
  const Material m = distinct_ambient_and_diffuse();
  TestScene s = ambient_lit_plane(m);
  for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
    s.settings.shading = mode;
    for (const Color& c : s.draw().color.pixels) {
      ASSERT_FLOAT_EQ(c.r, m.ambient.r) << int(mode);
      ASSERT_FLOAT_EQ(c.g, m.ambient.g) << int(mode);
      ASSERT_FLOAT_EQ(c.b, m.ambient.b) << int(mode);
    }
  }
}

TEST(VertexColors, AMeshWithColoursIsLitWithTheColourAsAmbientInEveryShading) {
  TestScene s = ambient_lit_plane(distinct_ambient_and_diffuse());
  const Color vertex_color{0.5f, 0.25f, 0.75f};
  s.mesh.colors.assign(s.mesh.positions.size(), vertex_color);
  for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
    s.settings.shading = mode;
    for (const Color& c : s.draw().color.pixels) {
      ASSERT_FLOAT_EQ(c.r, vertex_color.r) << int(mode);
      ASSERT_FLOAT_EQ(c.g, vertex_color.g) << int(mode);
      ASSERT_FLOAT_EQ(c.b, vertex_color.b) << int(mode);
    }
  }
}

TEST(VertexColors, AMaterialThatIgnoresThemKeepsItsOwnReflectances) {
  TriangleMesh mesh = make_plane(1, 1);
  mesh.colors.assign(mesh.positions.size(), Color{1, 0, 0});
  const Material m = distinct_ambient_and_diffuse();
  const Material lit = raster::material_at({m, VertexColors::ignored}, mesh, Color{1, 0, 0});
  EXPECT_EQ(lit.ambient, m.ambient);
  EXPECT_EQ(lit.diffuse, m.diffuse);
  const Material taken =
      raster::material_at({m, VertexColors::ambient_and_diffuse}, mesh, Color{1, 0, 0});
  EXPECT_EQ(taken.ambient, (Color{1, 0, 0}));
  EXPECT_EQ(taken.diffuse, (Color{1, 0, 0}));
}

}  // namespace
}  // namespace phong
