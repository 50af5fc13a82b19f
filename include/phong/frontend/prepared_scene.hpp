// A scene made ready to draw: its world mesh and the rasterizer's settings, derived from the
// scene file in one place for the command line, the OpenGL reference and the benchmarks.
#pragma once

#include "phong/raster/render.hpp"
#include "phong/scene/world.hpp"

namespace phong {

// What the image becomes decides the default clamp: 8- and 16-bit images clamp to [0,1] as
// OpenGL does, float images keep what the lighting computed (a scene's explicit rule wins).
enum class OutputKind { fixed_point, floating_point };

struct PreparedScene {
  Scene scene;
  World world;
  LightingOptions lighting;
  CameraView camera;
  RenderSettings settings;

  DrawInput input() const {
    return {world.mesh,
            world.materials,
            scene.lights,
            lighting,
            camera,
            settings,
            world.object_first_triangle,
            world.instance_first_triangle};
  }
};

CameraView camera_view_of(const Camera& camera);
CullMode cull_mode_of(CullFaces cull);

// Builds the world (loading every model and texture image, or taking them from files and
// textures when given: build_world) and the settings; threads and AOVs stay at their defaults
// for the caller to set.
Result<PreparedScene> prepare_scene(Scene scene, OutputKind output, const MeshLimits& limits = {},
                                    MeshFiles* files = nullptr, TextureCache* textures = nullptr);

}  // namespace phong
