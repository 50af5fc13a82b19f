// phong validate: load everything a render would, report what is there, render nothing.
#include "cli_support.hpp"
#include "commands.hpp"
#include "json_summary.hpp"
#include "render_setup.hpp"

#include <cstdio>
#include <memory>

namespace phong::cli {

namespace {

struct ValidateArgs {
  RenderFlags flags;
  bool json = false;
};

int run_validate(const ValidateArgs& args) {
  const RenderFlags& flags = args.flags;
  auto source = open_scene(flags);
  if (!source) return kExitBadInput;
  auto prepared = prepare_render(flags, *source, false);
  if (!prepared) return kExitBadInput;
  if (args.json) {
    std::printf("%s\n",
                scene_summary_json(describe(*source, flags.scene.view), *prepared).dump(2).c_str());
    return kExitOk;
  }
  const Scene& s = prepared->scene;
  const World& w = prepared->world;
  std::printf("scene: %s\n", describe(*source, flags.scene.view).c_str());
  std::printf("image: %dx%d, %d samples; shading %s; profile %s\n", s.image.width, s.image.height,
              s.image.samples, name_of(s.shading), name_of(s.lighting.profile));
  std::printf("materials: %zu; lights: %zu", s.materials.size(), s.lights.size());
  int counts[3] = {0, 0, 0};
  for (const Light& l : s.lights) ++counts[int(l.type)];
  std::printf(" (%d directional, %d point, %d spot)\n", counts[0], counts[1], counts[2]);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    std::uint32_t first = w.object_first_triangle[i], last = w.object_first_triangle[i + 1];
    const Bounds b = object_bounds(w, i);
    std::printf("object %zu: %u triangles, bounds %s to %s\n", i, last - first,
                format(b.min).c_str(), format(b.max).c_str());
  }
  Bounds all = bounds_of(w.mesh);
  std::printf("total: %zu triangles, %zu vertices, bounds %s to %s\n", w.mesh.triangle_count(),
              w.mesh.vertex_count(), format(all.min).c_str(), format(all.max).c_str());
  std::printf("warnings: %zu\n", s.warnings.size() + w.warnings.size());
  return kExitOk;
}

}  // namespace

void add_validate_command(CLI::App& app, std::vector<Command>& commands) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Load a scene and its models, print counts, bounds and warnings; render nothing.");
  args->flags.add(*sub);
  sub->add_flag("--json", args->json,
                "print one JSON object: counts, bounds, the camera, the warnings");
  commands.push_back({sub, [args] { return run_validate(*args); }});
}

}  // namespace phong::cli
