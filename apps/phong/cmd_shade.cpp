// phong shade: the lighting equation at one surface point, every term shown.
#include "cli_support.hpp"
#include "commands.hpp"
#include "phong/frontend/prepared_scene.hpp"
#include "phong/frontend/shading_query.hpp"
#include "phong/report/report.hpp"
#include "scene_flags.hpp"

#include <cstdio>
#include <memory>

namespace phong::cli {

namespace {

struct ShadeArgs {
  SceneFlags scene;
  std::string point = "0,0,0", normal = "0,1,0", eye, material;
  bool json = false;
};

std::optional<Vec3> parse_vec3(const char* name, const std::string& text) {
  ParsedVector p = parse_vector(text);
  if (!p.error.empty()) {
    report_error(std::string(name) + ": " + p.error, kExitBadInput);
    return std::nullopt;
  }
  if (p.values.size() != 3) {
    report_error(std::string(name) + ": \"" + text + "\" needs 3 components", kExitBadInput);
    return std::nullopt;
  }
  return Vec3{float(p.values[0]), float(p.values[1]), float(p.values[2])};
}

int run_shade(const ShadeArgs& args) {
  auto scene = args.scene.load();
  if (!scene) return kExitBadInput;
  auto point = parse_vec3("--point", args.point);
  auto normal = parse_vec3("--normal", args.normal);
  auto eye = args.eye.empty() ? std::optional(scene->camera.eye) : parse_vec3("--eye", args.eye);
  if (!point || !normal || !eye) return kExitBadInput;

  auto chosen = choose_material(*scene, args.material);
  if (!chosen) return report_error("--material: " + chosen.error().message, kExitBadInput);
  const Material& material = chosen.value().material;
  const std::string& material_name = chosen.value().name;

  LightingOptions options = resolve(scene->lighting);
  SurfacePoint p = surface_point_seen_from(*point, *normal, *eye);
  LightingBreakdown b =
      explain_lighting(p, eye_at(scene->camera, *eye), material, scene->lights, options);

  if (args.json) {
    std::printf("%s\n", report::shade_json(b, scene->lights, options, material_name, 2).c_str());
    return kExitOk;
  }
  std::printf("scene: %s, material: %s, profile: %s\n",
              args.scene.scene_path.empty() ? "<built-in>" : args.scene.scene_path.c_str(),
              material_name.c_str(), name_of(scene->lighting.profile));
  std::fputs(report::options_text(options).c_str(), stdout);
  std::printf("x = %s, eye = %s\n", format(*point).c_str(), format(*eye).c_str());
  std::fputs(report::breakdown_text(b, scene->lights, material, options).c_str(), stdout);
  return kExitOk;
}

}  // namespace

void add_shade_command(CLI::App& app, std::vector<Command>& commands) {
  auto args = std::make_shared<ShadeArgs>();
  CLI::App* sub = app.add_subcommand(
      "shade", "Evaluate the lighting equation at one surface point and print every term.");
  args->scene.add_scene_argument(*sub);
  sub->add_option("--point", args->point, "surface point x, world space")->capture_default_str();
  sub->add_option("--normal", args->normal, "surface normal n (normalised here)")
      ->capture_default_str();
  sub->add_option("--eye", args->eye, "eye position (default: the scene camera's)");
  sub->add_option("--material", args->material, "material name (default: the scene's first)");
  args->scene.add_lighting_flags(*sub);
  sub->add_flag("--json", args->json, "print a JSON object instead of the table");
  commands.push_back({sub, [args] { return run_shade(*args); }});
}

}  // namespace phong::cli
