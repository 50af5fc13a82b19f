// What the raster module's tests draw: a scene as plain structs, a frame run through geometry
// alone, and the materials, lights and cameras whose images have analytic values.
#pragma once

#include "parallel.hpp"
#include "phong/raster/render.hpp"
#include "pipeline.hpp"

#include <initializer_list>
#include <numbers>
#include <string>

namespace phong::testing {

inline constexpr float kPi = std::numbers::pi_v<float>;

struct TestScene {
  TriangleMesh mesh;
  std::vector<SurfaceMaterial> materials = std::vector<SurfaceMaterial>(1);  // one default material
  std::vector<Light> lights;
  LightingOptions lighting = profile_options(Profile::notes);
  CameraView camera;
  RenderSettings settings;

  TestScene() {
    lighting.global_ambient = {0, 0, 0};
    lighting.clamp = ColorClamp::none;
  }
  DrawInput input() const { return {mesh, materials, lights, lighting, camera, settings}; }
  RenderOutput draw() const { return render(input()); }
};

// A scene's frame through the vertex stage and setup on one thread, for the tests that look at
// the setups themselves.
struct SetUpScene {
  explicit SetUpScene(const TestScene& s)
      : input(s.input()), frame(raster::make_draw_context(input)) {
    raster::run_geometry(frame, vertices, setups, pool);
  }
  const DrawInput input;  // the frame refers to it
  const raster::DrawContext frame;
  raster::WorkerPool pool{1};
  raster::VertexStage vertices;
  raster::SetupStage setups;
};

inline Material white_diffuse() {
  Material m;
  m.ambient = {0, 0, 0};
  m.diffuse = {1, 1, 1};
  m.specular = {0, 0, 0};
  return m;
}

inline Light directional_light(Vec3 direction) {
  Light light;
  light.type = LightType::directional;
  light.direction = direction;
  return light;
}

// A camera straight above the origin looking down, +x to the right and -z up in the image.
inline CameraView looking_down(float height, float fov_y_deg) {
  return {{0, height, 0}, {0, 0, 0}, {0, 0, -1}, fov_y_deg, 0.1f, 100};
}

// A unit sphere of `segments` resting on a 6 x 6 floor of `cells` cells a side, at y = -1: the
// floor's triangles follow the sphere's in the mesh.
inline TriangleMesh sphere_on_floor(int segments, int cells) {
  TriangleMesh mesh = make_sphere(1, segments);
  TriangleMesh floor = make_plane(6, cells);
  transform_mesh(floor, translation({0, -1, 0}));
  const auto base = std::uint32_t(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), floor.positions.begin(), floor.positions.end());
  mesh.normals.insert(mesh.normals.end(), floor.normals.begin(), floor.normals.end());
  mesh.uvs.insert(mesh.uvs.end(), floor.uvs.begin(), floor.uvs.end());
  for (auto t : floor.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return mesh;
}

// A lit sphere on a floor with vertex colours, point, spot and directional lights: every term of
// the equation and every interpolated attribute shows somewhere in the image.
inline TestScene varied_scene() {
  TestScene s;
  s.mesh = sphere_on_floor(40, 12);
  for (const Vec3& p : s.mesh.positions)
    s.mesh.colors.push_back({0.5f + 0.4f * p.x / 3, 0.6f, 0.5f - 0.4f * p.z / 3});
  // Material 1 (vertex colours, a fractional exponent) from a third of the sphere's vertex count
  // on: most of the sphere and the floor, so both materials meet on the sphere too.
  const std::size_t sphere_vertices = make_sphere(1, 40).positions.size();
  s.mesh.triangle_materials.assign(s.mesh.triangles.size(), 0);
  for (std::size_t t = sphere_vertices / 3; t < s.mesh.triangles.size(); ++t)
    s.mesh.triangle_materials[t] = 1;
  Material shiny;
  shiny.specular = {0.8f, 0.8f, 0.8f};
  shiny.shininess = 40;
  Material floor = shiny;
  floor.shininess = 7.5f;  // fractional: pow
  s.materials = {{shiny}, {floor, VertexColors::ambient_and_diffuse}};
  Light a, b, c;
  a.position = {2, 3, 2};
  a.attenuation = {1, 0.05f, 0.01f};
  b.type = LightType::spot, b.position = {0, 4, 0}, b.direction = {0, -1, 0};
  b.cos_cutoff = cos_deg(25), b.spot_exponent = 8;
  c.type = LightType::directional, c.direction = normalize_or_zero(Vec3{-1, -1, -1});
  c.diffuse = c.specular = {0.3f, 0.3f, 0.3f};
  s.lights = {a, b, c};
  s.lighting = profile_options(Profile::notes);
  s.camera = {{0, 1, 4}, {0, 0, 0}, {0, 1, 0}, 45, 0.1f, 100};
  s.settings.width = 240, s.settings.height = 160;
  return s;
}

// Every shading mode at each of the sample counts, flat shading with either source of its
// colour: check() after they are set in s, with what to report if it fails.
template <class Check>
inline void for_each_resolve_case(TestScene& s, std::initializer_list<int> sample_counts,
                                  Check&& check) {
  for (int samples : sample_counts)
    for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong, ShadingMode::flat})
      for (FlatSource flat : {FlatSource::centroid, FlatSource::last_vertex}) {
        if (mode != ShadingMode::flat && flat != FlatSource::centroid) continue;
        s.settings.samples = samples;
        s.settings.shading = mode;
        s.lighting.flat = flat;
        s.settings.aovs = {};
        check("mode " + std::to_string(int(mode)) + ", flat source " + std::to_string(int(flat)) +
              ", " + std::to_string(samples) + " samples");
      }
}

}  // namespace phong::testing
