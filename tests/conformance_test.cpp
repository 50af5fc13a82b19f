// phong under the opengl profile against OpenGL itself (Mesa through OSMesa): seeded random
// scenes and hand-made edge scenes, each in flat, Gouraud and Phong shading. Thresholds are
// the OpenGL-reference issue's: coverage differs on at most 0.1% of pixels; of the pixels both
// cover at least 99.9% are within 1/255 and none is more than 3/255 off (flat, Gouraud), or
// 99.5% and 4/255 (Phong). A failure leaves both images and their difference in the test's
// temporary folder and names them.
#include "gl_renderer.hpp"
#include "phong/image/compare.hpp"
#include "phong/mesh/load.hpp"
#include "phong/raster/render.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

namespace phong {
namespace {

constexpr int kSize = 256;
const Color kBackground{0.1f, 0.0f, 0.2f};

struct ConformanceScene {
  std::string name;
  TriangleMesh mesh;
  std::vector<SurfaceMaterial> materials;
  std::vector<Light> lights;
  LightingOptions lighting = profile_options(Profile::opengl);
  CameraView camera;
  CullMode cull = CullMode::none;
};

void append(TriangleMesh& into, TriangleMesh part, std::uint32_t material) {
  std::uint32_t base = std::uint32_t(into.positions.size());
  into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
  into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
  for (auto t : part.triangles) {
    into.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    into.triangle_materials.push_back(material);
  }
}

TriangleMesh bunny() {
  static TriangleMesh cached = [] {
    auto loaded = load_mesh(PHONG_BUNNY_OBJ);
    TriangleMesh m = loaded ? loaded.value().mesh : TriangleMesh{};
    generate_normals(m, 60);
    return m;
  }();
  return cached;
}

Color random_color(std::mt19937& r, float lo, float hi) {
  std::uniform_real_distribution<float> u(lo, hi);
  return {u(r), u(r), u(r)};
}

ConformanceScene random_scene(unsigned seed) {
  std::mt19937 r(seed);
  std::uniform_real_distribution<float> unit(0, 1);
  ConformanceScene s;
  s.name = "seed" + std::to_string(seed);
  int shape = int(seed % 3);
  Material m;
  m.ambient = random_color(r, 0, 0.4f);
  m.diffuse = random_color(r, 0.2f, 1);
  m.specular = random_color(r, 0, 1);
  m.emissive = unit(r) < 0.3f ? random_color(r, 0, 0.2f) : Color{};
  // Shininess from 1 to 128; 0 is a documented Mesa departure (docs/lighting.md).
  m.shininess = std::floor(1 + 127 * unit(r) * unit(r));
  s.materials.push_back({m});
  Material floor;
  floor.diffuse = random_color(r, 0.3f, 0.8f);
  floor.specular = random_color(r, 0, 0.3f);
  floor.shininess = 8;
  s.materials.push_back({floor});
  if (shape == 0) append(s.mesh, make_sphere(1, 24 + int(seed % 25)), 0);
  if (shape == 1) {
    TriangleMesh cube = make_cube(1.4f);
    transform_mesh(cube, rotation_y(unit(r) * 3) * rotation_x(unit(r)));
    append(s.mesh, cube, 0);
  }
  if (shape == 2) append(s.mesh, bunny(), 0);
  TriangleMesh plane = make_plane(6, 12);
  transform_mesh(plane, translation({0, -1.05f, 0}));
  append(s.mesh, plane, 1);

  int light_count = 1 + int(unit(r) * 8);
  for (int i = 0; i < light_count && i < 8; ++i) {
    Light light;
    int type = int(unit(r) * 3);
    light.type = type == 0   ? LightType::directional
                 : type == 1 ? LightType::point
                             : LightType::spot;
    light.ambient = random_color(r, 0, 0.15f);
    light.diffuse = random_color(r, 0.1f, 0.8f);
    light.specular = random_color(r, 0.1f, 0.8f);
    light.position = {6 * unit(r) - 3, 1 + 3 * unit(r), 6 * unit(r) - 3};
    light.direction = normalize_or_zero(Vec3{unit(r) - 0.5f, -0.2f - unit(r), unit(r) - 0.5f});
    if (unit(r) < 0.6f) light.attenuation = {1, 0.2f * unit(r), 0.1f * unit(r)};
    if (light.type == LightType::spot) {
      light.direction = normalize_or_zero(Vec3{0, 0, 0} - light.position +
                                          Vec3{unit(r) - 0.5f, 0, unit(r) - 0.5f});
      light.cos_cutoff = cos_deg(10 + 70 * unit(r));
      light.spot_exponent = std::floor(32 * unit(r));
    }
    s.lights.push_back(light);
  }
  s.lighting.global_ambient = random_color(r, 0, 0.3f);
  s.lighting.viewer = unit(r) < 0.5f ? ViewerModel::local : ViewerModel::infinite;
  s.lighting.sides = unit(r) < 0.4f ? Sides::two : Sides::one;
  s.cull = unit(r) < 0.3f ? CullMode::back : CullMode::none;
  float azimuth = 6.28f * unit(r), height = 0.3f + 2.5f * unit(r);
  s.camera = {
      {4 * std::sin(azimuth), height, 4 * std::cos(azimuth)}, {0, 0, 0}, {0, 1, 0}, 50, 0.1f, 50};
  return s;
}

// Hand-made edges: a light behind the surface, grazing light, a spot edge across triangles.
std::vector<ConformanceScene> edge_scenes() {
  std::vector<ConformanceScene> out;
  auto base = [](const std::string& name) {
    ConformanceScene s;
    s.name = name;
    Material m;
    m.diffuse = {0.8f, 0.8f, 0.8f};
    m.specular = {0.5f, 0.5f, 0.5f};
    m.shininess = 20;
    s.materials.push_back({m});
    append(s.mesh, make_plane(4, 8), 0);
    s.camera = {{0, 3, 3}, {0, 0, 0}, {0, 1, 0}, 50, 0.1f, 50};
    s.lighting.global_ambient = {0.05f, 0.05f, 0.05f};
    return s;
  };
  ConformanceScene behind = base("light_behind_the_surface");
  Light under;
  under.position = {0, -1, 0};
  under.ambient = {0.2f, 0.2f, 0.2f};
  behind.lights = {under};
  out.push_back(behind);
  ConformanceScene grazing = base("grazing_light");
  Light low;
  low.type = LightType::directional;
  low.direction = normalize_or_zero(Vec3{-1, -0.02f, 0});
  grazing.lights = {low};
  out.push_back(grazing);
  ConformanceScene spot_edge = base("spot_edge_across_triangles");
  Light spot;
  spot.type = LightType::spot;
  spot.position = {0.3f, 2, 0.1f};
  spot.direction = {0, -1, 0};
  spot.cos_cutoff = cos_deg(33);
  spot.spot_exponent = 2;
  spot_edge.lights = {spot};
  out.push_back(spot_edge);
  ConformanceScene two_sided = base("two_sided_back_faces");
  two_sided.lighting.sides = Sides::two;
  two_sided.camera = {{0, -3, 3}, {0, 0, 0}, {0, 1, 0}, 50, 0.1f, 50};
  Light below;
  below.position = {1, -2, 1};
  two_sided.lights = {below};
  out.push_back(two_sided);
  return out;
}

struct Thresholds {
  double min_within_one;
  int max_difference;
};

// Which triangle each pixel shows: every triangle gets a material that only emits a colour
// encoding its index, with no lights, so both renderers write exact bytes. Pixels where the two
// differ are coverage differences (an edge or a depth near-tie rasterized the other way), not
// lighting differences.
std::pair<Image, Image> surface_images(const ConformanceScene& s, RenderSettings settings,
                                       gl::GlRenderer& gl) {
  TriangleMesh ids = s.mesh;
  std::vector<SurfaceMaterial> materials(ids.triangles.size());
  for (std::size_t t = 0; t < ids.triangles.size(); ++t) {
    std::uint32_t code = std::uint32_t(t + 1);
    Material m;
    m.ambient = m.diffuse = m.specular = {};
    m.emissive = {float(code & 255) / 255, float((code >> 8) & 255) / 255,
                  float((code >> 16) & 255) / 255};
    materials[t] = {m};
    ids.triangle_materials[t] = std::uint32_t(t);
  }
  LightingOptions lighting = s.lighting;
  lighting.global_ambient = {};
  settings.background = {};
  settings.shading = ShadingMode::phong;  // per-pixel: each pixel takes its own triangle's colour
  DrawInput input{ids, materials, {}, lighting, s.camera, settings};
  return {render(input).color, gl.render(input)};
}

// Per-pixel lighting has two switches: the specular term turns on where l.n passes 0, and a
// spot's light stops at its cone edge. A pixel whose l.n or -l.s lies within kTieWidth of the
// switch is a tie that float rounding decides either way (Mesa interpolates and normalises in
// eye space, phong in world space), with a jump of up to the whole term. Such pixels are
// excluded from the colour comparison and counted: each differing pixel is probed, and hidden
// (set equal in both images) only when the probe shows the tie.
constexpr float kTieWidth = 1e-3f;

std::size_t hide_ties(const DrawInput& input, Image& ours, Image& theirs, const Image& surfaces) {
  std::size_t ties = 0;
  for (std::size_t i = 0; i < ours.pixels.size(); ++i) {
    int d = 0;
    for (std::size_t k = 0; k < 3; ++k)
      d = std::max(
          d, std::abs(int(to_unorm8(ours.pixels[i][k])) - int(to_unorm8(theirs.pixels[i][k]))));
    if (d <= 1 || surfaces.pixels[i] == Color{}) continue;
    PixelProbe probe = probe_pixel(input, int(i % kSize), int(i / kSize));
    if (!probe.covered) continue;
    LightingBreakdown b =
        explain_lighting({probe.position, probe.normal, probe.facing}, eye_of(input.camera),
                         probe.material.material, input.lights, input.lighting);
    bool tie = false;
    for (std::size_t l = 0; l < b.lights.size(); ++l) {
      const Light& light = input.lights[l];
      tie = tie || std::abs(b.lights[l].n_dot_l) < kTieWidth;
      if (light.type == LightType::spot && light.cos_cutoff > -1)
        tie = tie || std::abs(-dot(b.lights[l].l, light.direction) - light.cos_cutoff) < kTieWidth;
    }
    if (tie) {
      theirs.pixels[i] = ours.pixels[i];
      ++ties;
    }
  }
  return ties;
}

bool same_surface(const Image& a, const Image& b, std::size_t i) {
  for (std::size_t k = 0; k < 3; ++k)
    if (to_unorm8(a.pixels[i][k]) != to_unorm8(b.pixels[i][k])) return false;
  return true;
}

void check(const ConformanceScene& s, ShadingMode mode, gl::GlRenderer& gl) {
  RenderSettings settings;
  settings.width = settings.height = kSize;
  settings.background = kBackground;
  settings.shading = mode;
  settings.cull = s.cull;
  DrawInput input{s.mesh, s.materials, s.lights, s.lighting, s.camera, settings};
  Image ours = render(input).color;
  Image theirs = gl.render(input);
  auto [our_surfaces, their_surfaces] = surface_images(s, settings, gl);
  std::size_t ties = 0;
  if (mode == ShadingMode::phong) ties = hide_ties(input, ours, theirs, our_surfaces);
  ImageComparison c = compare_images_by_surface(ours, theirs, our_surfaces, their_surfaces);
  Thresholds t = mode == ShadingMode::phong ? Thresholds{0.995, 4} : Thresholds{0.999, 3};
  const char* mode_name = mode == ShadingMode::flat      ? "flat"
                          : mode == ShadingMode::gouraud ? "gouraud"
                                                         : "phong";
  std::printf(
      "conformance %-28s %-8s coverage mismatch %.4f%%, within 1/255 %.4f%%, largest %d/255, ties "
      "%zu\n",
      s.name.c_str(), mode_name, 100 * c.coverage_mismatch_share(), 100 * c.within_one_share(),
      c.largest_difference, ties);
  bool pass = c.coverage_mismatch_share() <= 0.001 && c.within_one_share() >= t.min_within_one &&
              c.largest_difference <= t.max_difference;
  if (!pass) {
    // The worst pixel, with the lighting there, to tell a tie (n.l or the cone edge at 0) from
    // an error.
    std::size_t worst = 0;
    int worst_d = -1;
    for (std::size_t i = 0; i < ours.pixels.size(); ++i) {
      int d = 0;
      for (std::size_t k = 0; k < 3; ++k)
        d = std::max(
            d, std::abs(int(to_unorm8(ours.pixels[i][k])) - int(to_unorm8(theirs.pixels[i][k]))));
      if (d > worst_d && same_surface(our_surfaces, their_surfaces, i)) worst_d = d, worst = i;
    }
    int x = int(worst % kSize), y = int(worst / kSize);
    PixelProbe probe = probe_pixel(input, x, y);
    LightingBreakdown b =
        explain_lighting({probe.position, probe.normal, probe.facing}, eye_of(s.camera),
                         probe.material.material, s.lights, s.lighting);
    std::printf("  worst pixel (%d, %d) off by %d:", x, y, worst_d);
    for (const auto& l : b.lights) std::printf(" [l.n %.5f SP %.4f]", l.n_dot_l, l.SP);
    std::printf("\n");
    std::filesystem::path dir(::testing::TempDir());
    std::string stem = (dir / ("conformance_" + s.name + "_" + mode_name)).string();
    (void)write_png(stem + "_phong.png", ours);
    (void)write_png(stem + "_opengl.png", theirs);
    (void)write_png(stem + "_difference.png", c.difference);
    (void)write_png(stem + "_phong_surfaces.png", our_surfaces);
    (void)write_png(stem + "_opengl_surfaces.png", their_surfaces);
    ADD_FAILURE() << s.name << " " << mode_name << ": images in " << stem << "_*.png";
  }
}

class OpenGLConformance : public ::testing::Test {
 protected:
  gl::GlRenderer gl{kSize, kSize};
};

constexpr unsigned kSeeds = 30;

TEST_F(OpenGLConformance, SeededRandomScenesMatchOpenGL) {
  ASSERT_TRUE(gl.ok()) << gl.error();
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    ConformanceScene s = random_scene(seed);
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong})
      check(s, mode, gl);
  }
}

TEST_F(OpenGLConformance, EdgeScenesMatchOpenGL) {
  ASSERT_TRUE(gl.ok()) << gl.error();
  for (const ConformanceScene& s : edge_scenes())
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong})
      check(s, mode, gl);
}

}  // namespace
}  // namespace phong
