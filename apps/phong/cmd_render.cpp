// phong render: the main job. Scene in, PNG or EXR out, optionally one image per term.
#include "cli_support.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "render_setup.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace phong::cli {

namespace {

struct RenderArgs {
  RenderFlags flags;
  std::string output;
  std::string aovs;
  bool sixteen_bit = false, quiet = false;
};

std::optional<AovSelection> parse_aovs(const std::string& list) {
  AovSelection a;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "emissive") a.emissive = true;
    else if (name == "ambient") a.ambient = true;
    else if (name == "diffuse") a.diffuse = true;
    else if (name == "specular") a.specular = true;
    else if (name == "normal") a.normal = true;
    else if (name == "depth") a.depth = true;
    else {
      report_error("--aov: \"" + name + "\" is not one of emissive, ambient, diffuse, specular, normal, depth",
                   kExitBadInput);
      return std::nullopt;
    }
  }
  return a;
}

// out.png -> out.diffuse.png
std::filesystem::path aov_path(const std::filesystem::path& main, const std::string& name) {
  std::filesystem::path p = main;
  p.replace_extension();
  p += "." + name;
  p += main.extension();
  return p;
}

// For an 8- or 16-bit image the normal is remapped from [-1,1] to [0,1] and the depth scaled
// from the nearest to the farthest drawn pixel; EXR keeps the raw values.
Image displayable(const Image& image, const std::string& name, bool float_output) {
  if (float_output) return image;
  Image out = image;
  if (name == "normal") {
    for (Color& c : out.pixels) c = 0.5f * c + splat<Color>(0.5f);
  } else if (name == "depth") {
    float lo = INFINITY, hi = 0;
    for (const Color& c : image.pixels)
      if (c.r > 0) lo = std::min(lo, c.r), hi = std::max(hi, c.r);
    for (Color& c : out.pixels)
      c = c.r > 0 && hi > lo ? splat<Color>(1 - (c.r - lo) / (hi - lo)) : Color{};
  }
  return out;
}

int run_render(const RenderArgs& args) {
  std::filesystem::path output(args.output);
  if (!is_supported_image_path(output))
    return report_error("-o: \"" + args.output + "\" must end in .png or .exr", kExitBadInput);
  AovSelection aovs;
  if (!args.aovs.empty()) {
    auto parsed = parse_aovs(args.aovs);
    if (!parsed) return kExitBadInput;
    aovs = *parsed;
  }
  bool float_output = is_float_format(output);
  auto start = std::chrono::steady_clock::now();
  auto prepared = prepare_render(args.flags, float_output);
  if (!prepared) return kExitBadInput;
  prepared->settings.aovs = aovs;
  double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  ProgressBar bar(!args.quiet);
  RenderOutput out = render(prepared->input(), [&](int done, int total) { bar.update(done, total); });
  bar.finish();

  // The encoders use as many workers as the renderer did; the bytes do not depend on it.
  WriteOptions write_options{.depth = args.sixteen_bit ? PngDepth::sixteen : PngDepth::eight,
                             .threads = prepared->settings.threads};
  auto written = write_image(output, out.color, write_options);
  if (!written) return report_error(written.error().message, kExitFailure);
  const std::pair<const char*, const std::optional<Image>*> extras[] = {
      {"emissive", &out.emissive}, {"ambient", &out.ambient}, {"diffuse", &out.diffuse},
      {"specular", &out.specular}, {"normal", &out.normal},   {"depth", &out.depth}};
  for (const auto& [name, image] : extras) {
    if (!image->has_value()) continue;
    auto w = write_image(aov_path(output, name), displayable(**image, name, float_output), write_options);
    if (!w) return report_error(w.error().message, kExitFailure);
  }
  if (!args.quiet) {
    double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const RenderSettings& s = prepared->settings;
    std::fprintf(stderr,
                 "phong: wrote %s: %dx%d, %d sample%s, %s shading, %zu triangles (%zu drawn), "
                 "%.3f s (load %.3f, vertices %.3f, setup %.3f, raster %.3f)\n",
                 args.output.c_str(), s.width, s.height, s.samples, s.samples == 1 ? "" : "s",
                 name_of(s.shading), out.stats.triangles_in, out.stats.triangles_drawn, total,
                 load_seconds, out.stats.seconds_vertices, out.stats.seconds_setup,
                 out.stats.seconds_raster);
  }
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, std::vector<Command>& commands) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Render a scene (or the built-in one) to PNG or EXR.");
  args->flags.add(*sub);
  sub->add_option("-o,--output", args->output, "output image, .png (8-bit) or .exr (float)")->required();
  sub->add_option("--aov", args->aovs,
                  "also write these beside the image: emissive,ambient,diffuse,specular,normal,depth");
  sub->add_flag("--16bit", args->sixteen_bit, "write 16-bit PNG");
  sub->add_flag("-q,--quiet", args->quiet, "no progress bar and no summary line");
  commands.push_back({sub, [args] { return run_render(*args); }});
}

}  // namespace phong::cli
