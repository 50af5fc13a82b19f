// phong explain: the pixel probe. What the renderer drew at one pixel centre, and every term of
// the lighting there; under Gouraud also the vertex colours and what per-pixel lighting gives.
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
  std::fputs(report::explain_text(*prepared, e).c_str(), stdout);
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
