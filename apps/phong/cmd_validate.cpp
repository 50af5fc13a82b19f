// phong validate: load everything a render would, report what is there, render nothing.
#include "cli_support.hpp"
#include "commands.hpp"
#include "render_setup.hpp"

#include <cstdio>
#include <memory>

namespace phong::cli {

namespace {

int run_validate(const RenderFlags& flags) {
  auto source = open_scene(flags);
  if (!source) return kExitBadInput;
  auto prepared = prepare_render(flags, *source, false);
  if (!prepared) return kExitBadInput;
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
    Bounds b;
    for (std::uint32_t t = first; t < last; ++t)
      for (std::uint32_t v : w.mesh.triangles[t]) b.add(w.mesh.positions[v]);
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
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Load a scene and its models, print counts, bounds and warnings; render nothing.");
  flags->add(*sub);
  commands.push_back({sub, [flags] { return run_validate(*flags); }});
}

}  // namespace phong::cli
