// From command-line flags to what the rasterizer draws: the scene, its world mesh, and the
// settings, with flags overriding the scene file.
#pragma once

#include "phong/raster/render.hpp"
#include "phong/scene/world.hpp"
#include "scene_flags.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace phong::cli {

struct RenderFlags {
  SceneFlags scene;
  std::string size, shading, cull;
  int samples = 0, threads = 0;
  std::size_t max_triangles = MeshLimits{}.max_triangles;
  std::uint64_t max_file_bytes = MeshLimits{}.max_file_bytes;

  void add(CLI::App& sub);
};

struct PreparedRender {
  Scene scene;
  World world;
  LightingOptions lighting;
  CameraView camera;
  RenderSettings settings;

  DrawInput input() const {
    return {world.mesh, world.materials, scene.lights, lighting, camera, settings};
  }
};

// Loads and prepares; reports the error and returns nullopt on bad input. float_output says
// the main image is floating point, which keeps colours unclamped unless the scene says clamp.
std::optional<PreparedRender> prepare_render(const RenderFlags& flags, bool float_output);

}  // namespace phong::cli
