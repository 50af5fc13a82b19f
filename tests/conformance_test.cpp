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
#include <optional>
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
  // uvs where both have them (every primitive has; the bunny has none, and is never textured)
  if (into.uvs.size() + part.uvs.size() == into.positions.size())
    into.uvs.insert(into.uvs.end(), part.uvs.begin(), part.uvs.end());
  else
    into.uvs.clear();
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
// GL_NEAREST has a switch too: the texel changes where s w (or t h) passes a whole number. The
// two renderers interpolate uv with different roundings: on the textured floor, whose far end
// is 768 texels from its near one, they are up to 0.011 texel apart (1.5e-5 of the span; the
// test TexelChoicesDifferOnlyAtTexelEdges measures it). A pixel within kTexelTieWidth of a texel
// edge is a tie of the texel chosen.
constexpr float kTexelTieWidth = 0.02f;

// st: the probe's texture coordinates (the map's transform applied), as the render sampled.
float distance_to_texel_edge(const TextureMap& map, const Vec2& st) {
  const TextureLevel& level = map.texture->levels[0];
  auto to_edge = [](float texels) { return std::abs(texels - std::round(texels)); };
  return std::min(to_edge(st.x * float(level.width)), to_edge(st.y * float(level.height)));
}

bool is_texel_tie(const PixelProbe& probe, const DrawInput& input) {
  const std::uint32_t m =
      input.mesh.triangle_materials.empty() ? 0 : input.mesh.triangle_materials[probe.triangle];
  const TextureMap& map = input.materials[m].maps.diffuse;
  if (!map || map.sampler.filter != TextureFilter::nearest || !probe.maps.diffuse) return false;
  return distance_to_texel_edge(map, probe.maps.diffuse->st) < kTexelTieWidth;
}

// lighting: per-pixel lighting, whose switches are ties too.
std::size_t hide_ties(const DrawInput& input, Image& ours, Image& theirs, const Image& surfaces,
                      bool lighting) {
  std::size_t ties = 0;
  for (std::size_t i = 0; i < ours.pixels.size(); ++i) {
    int d = 0;
    for (std::size_t k = 0; k < 3; ++k)
      d = std::max(
          d, std::abs(int(to_unorm8(ours.pixels[i][k])) - int(to_unorm8(theirs.pixels[i][k]))));
    if (d <= 1 || surfaces.pixels[i] == Color{}) continue;
    PixelProbe probe = probe_pixel(input, int(i % kSize), int(i / kSize));
    if (!probe.covered) continue;
    if (is_texel_tie(probe, input)) {
      theirs.pixels[i] = ours.pixels[i];
      ++ties;
      continue;
    }
    if (!lighting) continue;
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

// thresholds: the shading's own (above) unless given.
void check(const ConformanceScene& s, ShadingMode mode, gl::GlRenderer& gl,
           std::optional<Thresholds> thresholds = std::nullopt) {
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
  ties = hide_ties(input, ours, theirs, our_surfaces, mode == ShadingMode::phong);
  ImageComparison c = compare_images_by_surface(ours, theirs, our_surfaces, their_surfaces);
  Thresholds t =
      thresholds.value_or(mode == ShadingMode::phong ? Thresholds{0.995, 4} : Thresholds{0.999, 3});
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

// A picture with sharp and smooth detail: a checker of 8-texel squares over a smooth colour
// wave, every channel in [0.25, 1] (a texel of 0 would hide the lighting it multiplies).
std::shared_ptr<const Texture> test_picture(int size) {
  std::vector<std::uint8_t> rgba(std::size_t(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool dark = ((x / 8) + (y / 8)) % 2 == 1;
      const float wave_x = 0.5f + 0.5f * std::sin(float(x) * 0.21f);
      const float wave_y = 0.5f + 0.5f * std::cos(float(y) * 0.13f);
      const float channel[3] = {0.35f + 0.65f * wave_x, 0.35f + 0.65f * wave_y,
                                dark ? 0.3f : 0.95f};
      std::uint8_t* p = &rgba[(std::size_t(y) * size + x) * 4];
      for (int k = 0; k < 3; ++k)
        p[k] = std::uint8_t(std::lround((dark ? 0.7f : 1.0f) * channel[k] * 255));
      p[3] = 255;
    }
  return std::make_shared<const Texture>(make_texture(size, size, rgba));
}

// A textured floor seen at a low angle (magnified in front, minified far off: every mip level)
// and a textured sphere, lit by a point light, a spot and a directional light.
ConformanceScene textured_scene(const SamplerSettings& sampler, SpecularColor specular_color) {
  ConformanceScene s;
  s.name = std::string("textured_") +
           (sampler.filter == TextureFilter::nearest    ? "nearest"
            : sampler.filter == TextureFilter::bilinear ? "bilinear"
                                                        : "trilinear") +
           (sampler.wrap_s == TextureWrap::repeat ? "_repeat" : "_clamp") +
           (specular_color == SpecularColor::separate ? "_separate" : "_single");
  static const std::shared_ptr<const Texture> picture = test_picture(128);
  Material ball;
  ball.ambient = {0.2f, 0.2f, 0.25f};
  ball.diffuse = {0.9f, 0.8f, 0.7f};
  ball.specular = {0.6f, 0.6f, 0.6f};
  ball.shininess = 24;
  Material floor;
  floor.diffuse = {0.8f, 0.8f, 0.8f};
  floor.specular = {0.3f, 0.3f, 0.3f};
  floor.shininess = 10;
  TextureMap on_floor{picture, sampler, {6, 6}, {0, 0}, "picture"};
  TextureMap on_ball{picture, sampler, {2, 1}, {0, 0}, "picture"};
  if (sampler.wrap_s == TextureWrap::clamp_to_edge)
    on_floor.scale = {1.5f, 1.5f}, on_floor.offset = {-0.25f, -0.25f};
  s.materials.push_back({ball, VertexColors::ignored, {on_ball}});
  s.materials.push_back({floor, VertexColors::ignored, {on_floor}});
  TriangleMesh sphere = make_sphere(0.8f, 32);
  transform_mesh(sphere, translation({0.6f, -0.2f, 0.5f}));
  append(s.mesh, sphere, 0);
  TriangleMesh plane = make_plane(12, 24);
  transform_mesh(plane, translation({0, -1.0f, -3}));
  append(s.mesh, plane, 1);
  Light point;
  point.position = {-1.5f, 2, 2};
  point.diffuse = {0.7f, 0.7f, 0.6f};
  point.specular = {0.6f, 0.6f, 0.6f};
  point.attenuation = {1, 0.05f, 0.02f};
  Light spot;
  spot.type = LightType::spot;
  spot.position = {1.5f, 3, -1};
  spot.direction = normalize_or_zero(Vec3{-0.3f, -1, -0.4f});
  spot.cos_cutoff = cos_deg(35);
  spot.spot_exponent = 4;
  spot.diffuse = {0.4f, 0.4f, 0.5f};
  Light sun;
  sun.type = LightType::directional;
  sun.direction = normalize_or_zero(Vec3{0.4f, -1, -0.3f});
  sun.diffuse = {0.3f, 0.3f, 0.3f};
  sun.specular = {0.3f, 0.3f, 0.3f};
  s.lights = {point, spot, sun};
  s.lighting.specular_color = specular_color;
  s.lighting.global_ambient = {0.15f, 0.15f, 0.15f};
  s.camera = {{0, 0.6f, 3.2f}, {0, -0.6f, -2}, {0, 1, 0}, 50, 0.1f, 50};
  return s;
}

// Alpha (docs/textures.md): a textured floor, a lit sphere blended over it (OpenGL: GL_BLEND
// with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, no depth writes, drawn after the opaque triangles,
// back to front) and a quad cut out by its texture's alpha (OpenGL: glAlphaFunc(GL_GEQUAL)),
// its texels taken GL_NEAREST so that each fragment's alpha is 0 or its material's.
ConformanceScene alpha_scene() {
  ConformanceScene s = textured_scene(
      {TextureWrap::repeat, TextureWrap::repeat, TextureFilter::trilinear}, SpecularColor::single);
  s.name = "alpha";
  s.materials[0].alpha = {AlphaMode::blend, 0.5f};  // the ball
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const bool hole = (x / 4 + y / 4) % 2 == 0;
      rgba.insert(rgba.end(), {std::uint8_t(40 + 12 * x), std::uint8_t(200 - 8 * y), 120,
                               std::uint8_t(hole ? 0 : 255)});
    }
  static const auto holes = std::make_shared<const Texture>(make_texture(16, 16, rgba));
  Material leaf;
  leaf.diffuse = {0.9f, 0.9f, 0.9f};
  leaf.specular = {0.2f, 0.2f, 0.2f};
  leaf.shininess = 8;
  TextureMap map{holes,
                 {TextureWrap::clamp_to_edge, TextureWrap::clamp_to_edge, TextureFilter::nearest},
                 {1, 1},
                 {0, 0},
                 "holes"};
  s.materials.push_back({leaf, VertexColors::ignored, {map}, {AlphaMode::mask, 0.8f, 0.5f}});
  TriangleMesh quad = make_plane(1.6f, 1);
  transform_mesh(
      quad, translation({-0.7f, 0.1f, -0.2f}) * rotation_x(80 * std::numbers::pi_v<float> / 180));
  append(s.mesh, quad, 2);
  return s;
}

TEST_F(OpenGLConformance, BlendedAndCutOutSurfacesMatchOpenGL) {
  ASSERT_TRUE(gl.ok()) << gl.error();
  const ConformanceScene s = alpha_scene();
  for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong})
    check(s, mode, gl, Thresholds{0.999, 3});
}

TEST_F(OpenGLConformance, TexturedScenesMatchOpenGLsModulate) {
  ASSERT_TRUE(gl.ok()) << gl.error();
  for (TextureFilter filter :
       {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear})
    for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp_to_edge})
      for (SpecularColor specular : {SpecularColor::single, SpecularColor::separate}) {
        const ConformanceScene s = textured_scene({wrap, wrap, filter}, specular);
        // The textures issue's thresholds in every shading: 99.9% within 1/255, and every pixel
        // beyond it a tie (none is more than 3/255 off).
        for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong})
          check(s, mode, gl, Thresholds{0.999, 3});
      }
}

// The texel GL_NEAREST picks, seen directly: the floor and ball unlit, emitting white, with a
// ramp texture whose red and green are the texel's column and row, so each pixel's colour names
// the texel each renderer chose. Where they differ, the pixel is within kTexelTieWidth of a
// texel edge (what the tie rule above assumes), on at most 0.1% of the pixels.
TEST_F(OpenGLConformance, TexelChoicesDifferOnlyAtTexelEdges) {
  ASSERT_TRUE(gl.ok()) << gl.error();
  ConformanceScene s = textured_scene(
      {TextureWrap::repeat, TextureWrap::repeat, TextureFilter::nearest}, SpecularColor::single);
  std::vector<std::uint8_t> rgba(128 * 128 * 4);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      std::uint8_t* p = &rgba[std::size_t(y * 128 + x) * 4];
      p[0] = std::uint8_t(2 * x), p[1] = std::uint8_t(2 * y), p[2] = 0, p[3] = 255;
    }
  const auto ramp = std::make_shared<const Texture>(make_texture(128, 128, rgba));
  for (SurfaceMaterial& m : s.materials) {
    m.maps.diffuse.texture = ramp;
    m.material.ambient = m.material.diffuse = m.material.specular = {};
    m.material.emissive = {1, 1, 1};
  }
  s.lights.clear();
  RenderSettings settings;
  settings.width = settings.height = kSize;
  DrawInput input{s.mesh, s.materials, s.lights, s.lighting, s.camera, settings};
  const Image ours = render(input).color, theirs = gl.render(input);
  int differing = 0;
  float farthest = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Color a = ours.at(x, y), b = theirs.at(x, y);
      if (to_unorm8(a.r) == to_unorm8(b.r) && to_unorm8(a.g) == to_unorm8(b.g)) continue;
      const PixelProbe probe = probe_pixel(input, x, y);
      ASSERT_TRUE(probe.covered) << "(" << x << ", " << y << ")";
      ++differing;
      const SurfaceMaterial& m = s.materials[s.mesh.triangle_materials[probe.triangle]];
      ASSERT_TRUE(probe.maps.diffuse) << "(" << x << ", " << y << ")";
      const float d = distance_to_texel_edge(m.maps.diffuse, probe.maps.diffuse->st);
      farthest = std::max(farthest, d);
      EXPECT_LT(d, kTexelTieWidth) << "(" << x << ", " << y << ")";
    }
  std::printf("texel choices: %d of %d pixels differ, each within %.4f texel of an edge\n",
              differing, kSize * kSize, farthest);
  EXPECT_LE(differing, kSize * kSize / 1000);
}

}  // namespace
}  // namespace phong
