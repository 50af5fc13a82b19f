// A scene made ready to draw: its world mesh and the rasterizer's settings, derived from the
// scene file in one place for the command line, the OpenGL reference and the benchmarks.
#pragma once

#include "phong/raster/render.hpp"
#include "phong/scene/world.hpp"

#include <optional>
#include <string_view>
#include <utility>

namespace phong {

// What the image becomes decides the default clamp: 8- and 16-bit images clamp to [0,1] as
// OpenGL does, float images keep what the lighting computed (a scene's explicit rule wins).
enum class OutputKind { fixed_point, floating_point };

struct Frame {
  Scene scene;
  World world;
  LightingOptions lighting;
  CameraView camera;
  RenderSettings settings;

  DrawInput input() const {
    return {world.mesh, world.materials, scene.lights, lighting, camera, settings};
  }
};

CameraView camera_view_of(const Camera& camera);
CullMode cull_mode_of(CullFaces cull);

// "1920x1080" as (width, height), each 1 to 65536; nullopt for anything else.
std::optional<std::pair<int, int>> parse_image_size(std::string_view text);

// Builds the world (loading every model, or taking it from files when given) and the settings;
// threads and AOVs stay at their defaults for the caller to set.
Result<Frame> make_frame(Scene scene, OutputKind output, const MeshLimits& limits = {},
                         MeshFiles* files = nullptr);

}  // namespace phong
