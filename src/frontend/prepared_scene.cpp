#include "phong/frontend/prepared_scene.hpp"

#include "phong/frontend/scene_source.hpp"

namespace phong {

CameraView camera_view_of(const Camera& c) {
  return {c.eye, c.target, c.up, c.fov_y_deg, c.near, c.far, c.projection, c.ortho_height};
}

CullMode cull_mode_of(CullFaces cull) {
  switch (cull) {
    case CullFaces::none: return CullMode::none;
    case CullFaces::back: return CullMode::back;
    case CullFaces::front: return CullMode::front;
  }
  return CullMode::none;
}

Result<PreparedScene> prepare_scene(Scene scene, OutputKind output, const MeshLimits& limits,
                                    MeshFiles* files, TextureCache* textures) {
  if (auto refused = find_unconfined_scene_path(scene, limits.paths)) return *refused;
  auto world = build_world(scene, limits, files, textures);
  if (!world) return world.error();
  PreparedScene f;
  f.world = std::move(world).value();
  LightingRules rules = scene.lighting;
  if (!rules.clamp)
    rules.clamp = output == OutputKind::floating_point ? ColorClamp::none : ColorClamp::unit;
  f.lighting = resolve(rules);
  f.camera = camera_view_of(scene.camera);
  f.settings.width = scene.image.width;
  f.settings.height = scene.image.height;
  f.settings.samples = scene.image.samples;
  f.settings.background = scene.image.background;
  f.settings.transparent_background = scene.image.transparent_background;
  f.settings.shading = scene.shading;
  f.settings.cull = cull_mode_of(scene.cull);
  f.scene = std::move(scene);
  return f;
}

}  // namespace phong
