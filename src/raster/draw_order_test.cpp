#include "pipeline.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

namespace phong {
namespace {

using namespace testing;

// Many triangles, all in the plane z = 0 that faces the camera, overlapping: every corner has
// the same window depth, so every overlap is a depth tie, which GL_LESS gives to the triangle
// first in the mesh. Each triangle has corners of its own (and colours of its own), numbered
// in the order of the triangles (locality) or at random (none: the Renderer draws a copy in an
// order of its own, so the ties are met in another order).
TestScene overlapping_ties_scene(bool numbered_at_random) {
  TestScene s;
  constexpr std::uint32_t kTriangles = 20000;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> where(-1.0f, 1.0f), size(-0.25f, 0.25f), shade(0.1f, 0.9f);
  std::vector<std::uint32_t> number(3 * kTriangles);
  for (std::uint32_t v = 0; v < number.size(); ++v) number[v] = v;
  if (numbered_at_random) std::shuffle(number.begin(), number.end(), random);
  s.mesh.positions.resize(number.size());
  s.mesh.normals.assign(number.size(), Vec3{0, 0, 1});
  s.mesh.colors.resize(number.size());
  std::mt19937 same(11);  // the same triangles for both numberings
  for (std::uint32_t t = 0; t < kTriangles; ++t) {
    const Vec3 centre{where(same), where(same), 0};
    const Color color{shade(same), shade(same), shade(same)};
    std::array<std::uint32_t, 3> corners{};
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = number[3 * t + k];
      s.mesh.positions[v] = centre + Vec3{size(same), size(same), 0};
      s.mesh.colors[v] = color;
      corners[k] = v;
    }
    s.mesh.triangles.push_back(corners);
  }
  // Two materials, triangles in turn: each vertex's material (Gouraud's) is its triangle's.
  Material m;
  m.specular = {0.5f, 0.5f, 0.5f};
  m.shininess = 20;
  Material dull = m;
  dull.specular = {0.05f, 0.1f, 0.05f};
  dull.emissive = {0.1f, 0.0f, 0.2f};
  s.materials = {{m, VertexColors::ambient_and_diffuse}, {dull, VertexColors::ambient_and_diffuse}};
  for (std::uint32_t t = 0; t < kTriangles; ++t) s.mesh.triangle_materials.push_back(t % 2);
  Light light;
  light.position = {1, 1, 3};
  s.lights = {light};
  s.camera = {{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 30, 0.1f, 100};
  s.settings.width = 96, s.settings.height = 96;
  s.settings.cull = CullMode::none;  // random triangles face either way
  return s;
}

TEST(DrawOrder, TiesGoToTheTriangleFirstInTheMeshWhateverOrderItIsDrawnIn) {
  const TestScene in_order = overlapping_ties_scene(false);
  TestScene at_random = overlapping_ties_scene(true);
  // 3: groups of lanes with some left idle; 32: a pixel's samples over several groups.
  for (int samples : {1, 3, 4, 32})
    for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong, ShadingMode::flat})
      for (SimdTarget target : {SimdTarget::scalar, SimdTarget::automatic}) {
        TestScene reference = in_order;
        for (TestScene* s : {&reference, &at_random}) {
          s->settings.samples = samples;
          s->settings.shading = mode;
          s->settings.simd = target;
        }
        Renderer in_order_renderer, renderer;
        in_order_renderer.render(reference.input());
        const RenderOutput& expected = in_order_renderer.render(reference.input());
        ASSERT_FALSE(expected.stats.local_order);
        // A mesh's first frame is drawn in its own order, the next ones in the Renderer's.
        for (bool second : {false, true}) {
          const RenderOutput& drawn = renderer.render(at_random.input());
          ASSERT_EQ(drawn.stats.local_order, second);
          ASSERT_EQ(std::memcmp(drawn.color.pixels.data(), expected.color.pixels.data(),
                                expected.color.pixels.size() * sizeof(Color)),
                    0)
              << "mode " << int(mode) << ", " << samples << " samples, " << simd_target_name(target)
              << ", frame " << (second ? 2 : 1);
        }
      }
}

TEST(DrawOrder, ARendererDrawsTheMeshAsItIsNowNotAsTheOrderFoundIt) {
  // Gouraud too: its table of each vertex's material is kept for the mesh it draws, here the copy.
  for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud}) {
    TestScene s = overlapping_ties_scene(true);
    s.settings.color_format = ColorFormat::unorm8;
    s.settings.shading = mode;
    Renderer renderer;
    renderer.render(s.input());
    ASSERT_TRUE(renderer.render(s.input()).stats.local_order);
    // The same arrays, changed in place: positions moved, colours changed.
    for (Vec3& p : s.mesh.positions) p = Vec3{p.y * 0.8f, p.x * 0.8f, 0};
    for (Color& c : s.mesh.colors) c = Color{c.b, c.r, c.g};
    const Image8 expected = s.draw().color8;
    const RenderOutput& again = renderer.render(s.input());
    ASSERT_TRUE(again.stats.local_order);
    EXPECT_TRUE(again.color8.bytes == expected.bytes) << int(mode);
    // The triangles changed in place, without forget_meshes(): each takes its neighbour's first
    // corner. Drawn as they are now (as a new mesh: in its own order first).
    for (std::size_t t = 0; t + 1 < s.mesh.triangles.size(); t += 2)
      std::swap(s.mesh.triangles[t][0], s.mesh.triangles[t + 1][0]);
    const Image8 rewired = s.draw().color8;
    ASSERT_FALSE(rewired.bytes == expected.bytes);
    const RenderOutput& after = renderer.render(s.input());
    EXPECT_FALSE(after.stats.local_order);
    EXPECT_TRUE(after.color8.bytes == rewired.bytes) << int(mode);
    EXPECT_TRUE(renderer.render(s.input()).stats.local_order);
    EXPECT_TRUE(renderer.render(s.input()).color8.bytes == rewired.bytes) << int(mode);
  }
}

}  // namespace
}  // namespace phong
