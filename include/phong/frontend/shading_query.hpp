// What `phong shade` evaluates, in one place for the command line and the Python module: the
// material chosen by name, and a surface point with its eye as seen from a given eye position.
// World space; the normal need not be unit.
#pragma once

#include "phong/lighting/evaluate.hpp"
#include "phong/result.hpp"
#include "phong/scene/scene.hpp"

#include <string>
#include <string_view>

namespace phong {

struct ChosenMaterial {
  Material material;
  std::string name;
};

// An empty name is the scene's first material, or OpenGL's default ("(default material)") in a
// scene without materials. An unknown name is an Error listing the scene's materials.
Result<ChosenMaterial> choose_material(const Scene& scene, std::string_view name);

// The side the eye is on decides facing: a normal pointing away from the eye is a back face.
// Inline, so that phong.shade's loop over its points takes faces_away_from without a call, and
// without a branch on a facing that random normals make a coin toss.
inline bool faces_away_from(const Vec3& position, const Vec3& normal, const Vec3& eye) {
  return dot(normal, eye - position) < 0;
}
inline SurfacePoint surface_point_seen_from(const Vec3& position, const Vec3& normal,
                                            const Vec3& eye) {
  return {position, normal, faces_away_from(position, normal, eye) ? Facing::back : Facing::front};
}

// The eye the lighting sees from eye_position: the scene camera moved there, so the infinite
// viewer looks from it towards the camera target (eye_of, as the renderer has it).
Eye eye_at(const Camera& camera, const Vec3& eye_position);

}  // namespace phong
