// Alpha through the renderer (SurfaceAlpha): blended surfaces over what is behind them, back to
// front and hidden by nearer opaque ones; alpha-tested surfaces cut out where their alpha fails,
// showing what is behind; opaque ones ignoring alpha. Emissive-only materials under no lights
// make every shading's colour the emission itself, so each pixel has an exact expected value.
#include "test_scene.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::TestScene;

// A material that shows `c` in every shading: emission only, no lights in the scenes below.
SurfaceMaterial glowing(Color c, SurfaceAlpha alpha = {}) {
  Material m;
  m.ambient = m.diffuse = m.specular = {0, 0, 0};
  m.emissive = c;
  return {m, VertexColors::ignored, {}, alpha};
}

// A square facing the camera (+z) at depth z, [x0, x1] x [-1, 1], with uvs over it (s along x),
// drawn with material `material`.
void add_square(TriangleMesh& mesh, float x0, float x1, float z, std::uint32_t material) {
  const auto base = std::uint32_t(mesh.positions.size());
  for (const Vec2& corner : {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}}) {
    mesh.positions.push_back({x0 + corner.x * (x1 - x0), -1 + 2 * corner.y, z});
    mesh.normals.push_back({0, 0, 1});
    mesh.uvs.push_back(corner);
  }
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
  mesh.triangle_materials.insert(mesh.triangle_materials.end(), 2, material);
}

// Looking down -z at squares near the origin: x = -2 at the image's left edge, 2 at its right.
TestScene squares_scene() {
  TestScene s;
  s.camera = {{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 2 * 21.80141f, 0.1f, 100};  // tan = 2/5
  s.settings.width = s.settings.height = 64;
  s.settings.background = {0.1f, 0.2f, 0.3f};
  return s;
}

// The pixel at x (world, on the z = 0 plane) in the middle row.
Color pixel_at(const Image& image, float x) {
  const int px = int((x + 2) / 4 * float(image.width));
  return image.at(px, image.height / 2);
}

void expect_near(const Color& got, const Color& want, const std::string& what) {
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], want[k], 2e-6f) << what << ", channel " << k;
}

// A texture whose left half has alpha 0 and right half alpha 255 (s < 0.5 and s >= 0.5), white.
std::shared_ptr<const Texture> half_transparent() {
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      rgba.insert(rgba.end(), {255, 255, 255, std::uint8_t(x < 8 ? 0 : 255)});
  return std::make_shared<const Texture>(make_texture(16, 16, rgba));
}

TEST(Alpha, ABlendedSurfaceWeighsItsColourByItsAlphaOverWhatIsBehind) {
  const Color back{0.8f, 0.4f, 0.0f}, front{0.0f, 0.5f, 1.0f};
  for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud, ShadingMode::flat}) {
    TestScene s = squares_scene();
    s.settings.shading = mode;
    s.materials = {glowing(back), glowing(front, {AlphaMode::blend, 0.25f})};
    add_square(s.mesh, -1.5f, 0.5f, -1, 0);    // opaque, behind
    add_square(s.mesh, -0.5f, 1.5f, 0.5f, 1);  // blended, in front
    const Image image = s.draw().color;
    const std::string what = "mode " + std::to_string(int(mode));
    expect_near(pixel_at(image, -1), back, what + ", the opaque square alone");
    expect_near(pixel_at(image, 0), 0.75f * back + 0.25f * front, what + ", both");
    expect_near(pixel_at(image, 1), 0.75f * s.settings.background + 0.25f * front,
                what + ", the blended square over the background");
  }
}

TEST(Alpha, TheVertexColoursAlphaScalesTheSurfacesWhereItsMaterialTakesThem) {
  // glTF's COLOR_0 alpha: the blended square's vertices at alpha 0.5 (all four), its material's
  // alpha 0.5: a = 0.25; one not taking vertex colours keeps 0.5. Its colour is emission alone,
  // so the vertex colours (rho_a, rho_d) do not change it.
  const Color back{0.8f, 0.4f, 0.0f}, front{0.0f, 0.5f, 1.0f};
  for (VertexColors takes : {VertexColors::ambient_and_diffuse, VertexColors::ignored}) {
    TestScene s = squares_scene();
    SurfaceMaterial glass = glowing(front, {AlphaMode::blend, 0.5f});
    glass.vertex_colors = takes;
    s.materials = {glowing(back), glass};
    add_square(s.mesh, -1.5f, 0.5f, -1, 0);
    add_square(s.mesh, -0.5f, 1.5f, 0.5f, 1);
    s.mesh.colors.assign(s.mesh.positions.size(), Color{1, 1, 1});
    s.mesh.vertex_alphas.assign(s.mesh.positions.size(), 0.5f);
    const float a = takes == VertexColors::ignored ? 0.5f : 0.25f;
    expect_near(pixel_at(s.draw().color, 0), (1 - a) * back + a * front,
                takes == VertexColors::ignored ? "ignored" : "taken");
    // The probe sees through blended surfaces: alpha-tested, the square is the surface there.
    s.materials[1].alpha = {AlphaMode::mask, 0.5f, 0.1f};
    const PixelProbe probe = probe_pixel(s.input(), 32, 32);
    EXPECT_GE(probe.triangle, 2u);  // the front square's
    EXPECT_FLOAT_EQ(probe.alpha, a);
  }
}

TEST(Alpha, BlendedSurfacesAreDrawnBackToFrontWhateverTheirOrderInTheMesh) {
  const Color red{1, 0, 0}, blue{0, 0, 1};
  const SurfaceAlpha half{AlphaMode::blend, 0.5f};
  for (bool near_first : {false, true}) {
    TestScene s = squares_scene();
    s.materials = {glowing(red, half), glowing(blue, half)};
    // red far (z = -1), blue near (z = 1), listed in either order
    if (near_first) {
      add_square(s.mesh, -1, 1, 1, 1);
      add_square(s.mesh, -1, 1, -1, 0);
    } else {
      add_square(s.mesh, -1, 1, -1, 0);
      add_square(s.mesh, -1, 1, 1, 1);
    }
    const Color behind_both = s.settings.background;
    const Color want = 0.5f * (0.5f * behind_both + 0.5f * red) + 0.5f * blue;
    expect_near(pixel_at(s.draw().color, 0), want, near_first ? "near first" : "far first");
  }
}

TEST(Alpha, ABlendedSurfaceBehindAnOpaqueOneIsHiddenAndWritesNoDepth) {
  const Color wall{0.3f, 0.6f, 0.9f}, glass{1, 1, 0};
  TestScene s = squares_scene();
  s.materials = {glowing(wall), glowing(glass, {AlphaMode::blend, 0.5f})};
  add_square(s.mesh, -1.5f, 0.5f, 0, 0);   // opaque, in front
  add_square(s.mesh, -0.5f, 1.5f, -1, 1);  // blended, behind it where they overlap
  // A second opaque square behind the glass: the glass wrote no depth, so it still shows there.
  add_square(s.mesh, 0.6f, 1.5f, -2, 0);
  const Image image = s.draw().color;
  expect_near(pixel_at(image, 0), wall, "glass behind the wall");
  expect_near(pixel_at(image, 1), 0.5f * wall + 0.5f * glass, "glass over the far square");
}

TEST(Alpha, AnAlphaTestedSurfaceIsCutOutWhereItsTexelAlphaFailsAndShowsWhatIsBehind) {
  const Color far{0.2f, 0.9f, 0.2f}, leaf{0.9f, 0.1f, 0.5f};
  for (int samples : {1, 4, 5}) {
    for (ShadingMode mode : {ShadingMode::phong, ShadingMode::gouraud, ShadingMode::flat}) {
      TestScene s = squares_scene();
      s.settings.samples = samples;
      s.settings.shading = mode;
      SurfaceMaterial cutout = glowing(leaf, {AlphaMode::mask, 1.0f, 0.5f});
      cutout.maps.emissive = {half_transparent(), {}, {1, 1}, {0, 0}, "half"};
      cutout.maps.diffuse = {half_transparent(), {}, {1, 1}, {0, 0}, "half"};
      s.materials = {glowing(far), cutout};
      add_square(s.mesh, -1, 1, 0.5f, 1);      // the cut-out, in front: its left half fails
      add_square(s.mesh, -1.5f, 1.5f, -1, 0);  // behind, drawn after it in the mesh
      const Image image = s.draw().color;
      const std::string what =
          "mode " + std::to_string(int(mode)) + ", " + std::to_string(samples) + " samples";
      expect_near(pixel_at(image, -0.6f), far, what + ", the cut-out half");
      expect_near(pixel_at(image, 0.6f), leaf, what + ", the kept half");
    }
  }
}

TEST(Alpha, TheProbeFindsTheSurfaceAsTheRenderCoversItAndCountsTheBlendedOnesOverIt) {
  TestScene s = squares_scene();
  SurfaceMaterial cutout = glowing({1, 1, 1}, {AlphaMode::mask, 1.0f, 0.5f});
  cutout.maps.diffuse = {half_transparent(), {}, {1, 1}, {0, 0}, "half"};
  s.materials = {glowing({0.5f, 0.5f, 0.5f}), cutout, glowing({1, 0, 0}, {AlphaMode::blend, 0.5f})};
  add_square(s.mesh, -1, 1, 0.5f, 1);      // triangles 0, 1: the cut-out, in front
  add_square(s.mesh, -1.5f, 1.5f, -1, 0);  // 2, 3: opaque, behind
  add_square(s.mesh, -1.5f, 1.5f, 1, 2);   // 4, 5: blended, nearest
  const int y = s.settings.height / 2;
  const PixelProbe cut = probe_pixel(s.input(), int((-0.6f + 2) / 4 * 64), y);
  ASSERT_TRUE(cut.covered);
  EXPECT_GE(cut.triangle, 2u);  // the square behind: the cut-out is not there
  EXPECT_LE(cut.triangle, 3u);
  EXPECT_EQ(cut.blended_in_front, 1);
  const PixelProbe kept = probe_pixel(s.input(), int((0.6f + 2) / 4 * 64), y);
  ASSERT_TRUE(kept.covered);
  EXPECT_LE(kept.triangle, 1u);
  EXPECT_EQ(kept.material.alpha.mode, AlphaMode::mask);
  EXPECT_FLOAT_EQ(kept.alpha, 1);
}

TEST(Alpha, AnOpaqueMaterialIgnoresItsAlpha) {
  TestScene s = squares_scene();
  s.materials = {glowing({0.5f, 0.5f, 0.5f})};
  add_square(s.mesh, -1, 1, 0, 0);
  const Image plain = s.draw().color;
  s.materials[0].alpha = {AlphaMode::opaque, 0.25f};
  const Image with_alpha = s.draw().color;
  EXPECT_TRUE(std::equal(plain.pixels.begin(), plain.pixels.end(), with_alpha.pixels.begin()));
}

TEST(Alpha, AFrameWithBlendedAndCutOutSurfacesIsTheSameForEveryThreadCount) {
  TestScene s = testing::varied_scene();
  s.settings.samples = 4;
  SurfaceMaterial glass = s.materials[0];
  glass.alpha = {AlphaMode::blend, 0.4f};
  SurfaceMaterial cutout = s.materials[1];
  cutout.alpha = {AlphaMode::mask, 1, 0.5f};
  cutout.maps.diffuse = {half_transparent(), {}, {4, 4}, {0, 0}, "half"};
  s.materials = {glass, cutout};
  s.settings.threads = 1;
  const Image one = s.draw().color;
  for (int threads : {2, 3, 8}) {
    s.settings.threads = threads;
    const Image many = s.draw().color;
    EXPECT_TRUE(std::equal(one.pixels.begin(), one.pixels.end(), many.pixels.begin(),
                           [](const Color& a, const Color& b) { return a == b; }))
        << threads << " threads";
  }
}

}  // namespace
}  // namespace phong
