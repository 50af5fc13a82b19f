// phong explain: the pixel probe. What the renderer drew at one pixel centre, and every term of
// the lighting there; under Gouraud also the vertex colours and what per-pixel lighting gives.
#include "breakdown_output.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "phong/report/report.hpp"
#include "render_setup.hpp"

#include <cstdio>
#include <memory>

namespace phong::cli {

namespace {

struct ExplainArgs {
  RenderFlags flags;
  std::vector<std::string> positionals;  // [SCENE] X Y
  bool json = false;
};

std::optional<int> parse_pixel(const std::string& text, const char* name, int size) {
  try {
    std::size_t used = 0;
    int v = std::stoi(text, &used);
    if (used == text.size() && v >= 0 && v < size) return v;
  } catch (const std::exception&) {
  }
  report_error(std::string(name) + ": \"" + text + "\" is not a pixel in [0, " +
                   std::to_string(size - 1) + "]",
               kExitBadInput);
  return std::nullopt;
}

int run_explain(ExplainArgs args) {
  if (args.positionals.size() == 3) {
    args.flags.scene.scene_path = args.positionals[0];
    args.positionals.erase(args.positionals.begin());
  } else if (args.positionals.size() != 2) {
    return report_error("explain takes [SCENE] X Y", kExitBadInput);
  }
  auto prepared = prepare_render(args.flags, false);
  if (!prepared) return kExitBadInput;
  const RenderSettings& s = prepared->settings;
  auto x = parse_pixel(args.positionals[0], "X", s.width);
  auto y = parse_pixel(args.positionals[1], "Y", s.height);
  if (!x || !y) return kExitBadInput;

  report::PixelExplanation e = report::explain_pixel(*prepared, *x, *y);
  if (args.json) {
    std::printf("%s\n", report::explain_json(*prepared, e, 2).c_str());
    return kExitOk;
  }
  const PixelProbe& probe = e.probe;
  if (!probe.covered) {
    std::printf("pixel (%d, %d): background %s: no triangle covers its centre\n", *x, *y,
                format(s.background).c_str());
    return kExitOk;
  }
  std::printf("pixel (%d, %d), %s shading\n", *x, *y, name_of(s.shading));
  std::printf("object %zu (%s), triangle %u (%u of the object), %s face, material \"%s\"\n",
              e.object, e.object_source.c_str(), probe.triangle, e.triangle_in_object,
              probe.facing == Facing::front ? "front" : "back", e.material_name.c_str());
  std::printf(
      "barycentric (perspective-correct) %s, window depth %s\n",
      format(std::vector<double>(probe.barycentric.begin(), probe.barycentric.end())).c_str(),
      format(probe.depth).c_str());
  std::printf("interpolated position x = %s, normal n = %s\n", format(probe.position).c_str(),
              format(probe.normal).c_str());
  if (!prepared->world.mesh.uvs.empty())
    std::printf("interpolated uv %s\n", format(probe.uv).c_str());
  bool any_map = false;
  for (MapSlot slot : kMapSlots)
    if (const auto& map = probe.maps[slot]) {
      std::printf("%s map %s: st %s, level of detail %s, texel %s = %s (alpha %s)\n",
                  map_slot_name(slot), map->source.c_str(), format(map->st).c_str(),
                  format(map->lod).c_str(), slot == MapSlot::diffuse ? "T" : "T'",
                  format(map->texel.color).c_str(), format(map->texel.alpha).c_str());
      std::printf("  %s\n", report::map_rule_text(slot, prepared->lighting).c_str());
      any_map = true;
    }
  if (any_map) std::printf("  drawn %s\n", format(e.drawn).c_str());
  const LightingBreakdown& b = e.lighting;
  if (s.shading == ShadingMode::gouraud) {
    std::printf("\nGouraud: lit colours at the three vertices %s %s %s\n",
                format(probe.vertex_colors[0]).c_str(), format(probe.vertex_colors[1]).c_str(),
                format(probe.vertex_colors[2]).c_str());
    std::printf("interpolated here: %s; per-pixel lighting gives %s; Gouraud error %s\n",
                format(probe.gouraud).c_str(), format(b.color).c_str(),
                format(probe.gouraud - b.color).c_str());
  } else if (s.shading == ShadingMode::flat) {
    std::printf("\nflat: the triangle's colour (lit once at its centroid) is %s\n",
                format(probe.flat).c_str());
  }
  std::printf("\nper-pixel lighting at this point:\n");
  print_options(prepared->lighting);
  print_breakdown(b, prepared->scene.lights, probe.material.material, prepared->lighting);
  return kExitOk;
}

}  // namespace

void add_explain_command(CLI::App& app, std::vector<Command>& commands) {
  auto args = std::make_shared<ExplainArgs>();
  CLI::App* sub = app.add_subcommand(
      "explain", "The pixel probe: what is drawn at pixel X Y (from the top left) and why.");
  sub->add_option("[SCENE] X Y", args->positionals, "scene file (optional), then the pixel")
      ->required()
      ->expected(2, 3);
  args->flags.add(*sub, RenderFlags::SceneArgument::taken_by_command);
  sub->add_flag("--json", args->json, "print a JSON object");
  commands.push_back({sub, [args] { return run_explain(*args); }});
}

}  // namespace phong::cli
