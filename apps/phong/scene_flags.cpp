#include "scene_flags.hpp"

#include "cli_support.hpp"
#include "phong/scene/builtin.hpp"

namespace phong::cli {

void SceneFlags::add_scene_argument(CLI::App& sub) {
  sub.add_option("SCENE", scene_path, "scene file (JSON); the built-in scene if omitted");
  add_limit_flags(sub);
}

void SceneFlags::add_limit_flags(CLI::App& sub) {
  sub.add_option("--max-pixels", max_pixels, "refuse images larger than this many pixels")
      ->check(CLI::PositiveNumber);
}

void SceneFlags::add_lighting_flags(CLI::App& sub) {
  sub.add_option("--profile", profile, "lighting profile: notes, opengl or mesa")
      ->check(CLI::IsMember({"notes", "opengl", "mesa"}));
  sub.add_option("--specular", specular, "specular term: blinn (h.n) or phong (r.v)")
      ->check(CLI::IsMember({"blinn", "phong"}));
  sub.add_option("--fresnel", fresnel, "Fresnel: none, schlick (l.n) or schlick-view (v.n)")
      ->check(CLI::IsMember({"none", "schlick", "schlick-view"}));
  sub.add_option("--viewer", viewer, "viewer: local or infinite")
      ->check(CLI::IsMember({"local", "infinite"}));
  sub.add_flag("--two-sided", two_sided, "light back faces with the flipped normal");
}

std::optional<Scene> SceneFlags::load() const {
  SceneLimits limits;
  limits.max_pixels = max_pixels;
  Scene scene;
  if (scene_path.empty()) {
    scene = builtin_scene();
  } else {
    auto loaded = load_scene(scene_path, limits);
    if (!loaded) {
      report_error(loaded.error().message, kExitBadInput);
      return std::nullopt;
    }
    scene = std::move(loaded).value();
  }
  for (const std::string& w : scene.warnings) report_warning(w);

  // The choices were checked by CLI11, so the parses below cannot fail.
  LightingRules over;
  if (!profile.empty()) over.profile = *parse_profile(profile);
  if (!specular.empty()) over.specular = parse_specular(specular);
  if (!fresnel.empty()) over.fresnel = parse_fresnel(fresnel);
  if (!viewer.empty()) over.viewer = parse_viewer(viewer);
  if (two_sided) over.sides = Sides::two;
  scene.lighting = overlay(scene.lighting, over, !profile.empty());
  return scene;
}

}  // namespace phong::cli
