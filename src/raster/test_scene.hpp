// What the raster module's tests draw: a scene as plain structs, a frame run through geometry
// alone, and the materials, lights and cameras whose images have analytic values.
#pragma once

#include "parallel.hpp"
#include "phong/raster/render.hpp"
#include "pipeline.hpp"

#include <numbers>

namespace phong::testing {

inline constexpr float kPi = std::numbers::pi_v<float>;

struct TestScene {
  TriangleMesh mesh;
  std::vector<SurfaceMaterial> materials{SurfaceMaterial{}};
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
  explicit SetUpScene(const TestScene& s) : input(s.input()), frame(raster::make_draw_context(input)) {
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

}  // namespace phong::testing
