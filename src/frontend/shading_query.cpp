#include "phong/frontend/shading_query.hpp"

#include "phong/frontend/prepared_scene.hpp"

namespace phong {

Result<ChosenMaterial> choose_material(const Scene& scene, std::string_view name) {
  if (name.empty()) {
    if (scene.materials.empty()) return ChosenMaterial{Material{}, "(default material)"};
    return ChosenMaterial{scene.materials.front().material, scene.materials.front().name};
  }
  if (const NamedMaterial* m = scene.find_material(name))
    return ChosenMaterial{m->material, std::string(name)};
  std::string known;
  for (const NamedMaterial& nm : scene.materials) known += (known.empty() ? "" : ", ") + nm.name;
  return Error{"no material named \"" + std::string(name) +
               "\" (the scene has: " + (known.empty() ? "none" : known) + ")"};
}

Eye eye_at(const Camera& camera, const Vec3& eye_position) {
  CameraView view = camera_view_of(camera);
  view.eye = eye_position;
  return eye_of(view);
}

}  // namespace phong
