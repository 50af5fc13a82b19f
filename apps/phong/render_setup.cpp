#include "render_setup.hpp"

#include "argument_checks.hpp"
#include "cli_support.hpp"
#include "phong/frontend/model_scene.hpp"

#include <cstdio>

namespace phong::cli {

void RenderFlags::add(CLI::App& sub, SceneArgument scene_argument) {
  if (scene_argument == SceneArgument::positional)
    scene.add_scene_argument(sub);
  else
    scene.add_limit_flags(sub);
  scene.add_model_flags(sub);
  // The library checks --size, --shading, --samples, --encoding and --background
  // (frame_overrides), as
  // Python's and the page's.
  sub.add_option("--size", size,
                 "image size WxH, e.g. 1920x1080, each side 1 to " + std::to_string(kMaxImageSide) +
                     " (default: the scene's)");
  sub.add_option("--shading", shading, shading_names() + " (default: the scene's)");
  scene.add_lighting_flags(sub);
  sub.add_option("--samples", samples,
                 "samples per pixel, 1 to " + std::to_string(SceneLimits{}.max_samples) +
                     " (default: the scene's)");
  sub.add_option("--encoding", encoding,
                 "how PNG and JPEG files hold the colour: linear (the equation's values, as "
                 "OpenGL's framebuffer) or srgb (sRGB-encoded, with the PNG's sRGB chunk); "
                 "default: the scene's, srgb for a glTF model, else linear; EXR is linear");
  sub.add_option("--background", background,
                 "r,g,b (linear, 0 and up), or transparent: no background, an RGBA PNG with "
                 "straight alpha or an EXR with an A channel (default: the scene's)");
  sub.add_option("--threads", threads,
                 "worker threads (default: one per core, one below 1048576 samples a frame)")
      ->check(CLI::Range(1, 1024));
  sub.add_option("--cull", cull, "cull none, back or front faces (default: the scene's)")
      ->check(CLI::IsMember({"none", "back", "front"}));
  sub.add_flag("--strict", strict,
               "treat warnings about the scene, its models and their texture images as errors "
               "(exit 2)");
  sub.add_option("--max-triangles", max_triangles, "refuse scenes with more triangles")
      ->check(positive_whole_number());
  sub.add_option("--max-file-bytes", max_file_bytes, "refuse model files larger than this")
      ->check(positive_whole_number());
  sub.add_option("--confine", confine,
                 "for a model or scene file from an untrusted source: refuse it, and every file "
                 "it names, unless it resolves (through symlinks too) inside this folder")
      ->check(CLI::ExistingDirectory);
}

MeshLimits RenderFlags::mesh_limits() const {
  MeshLimits limits;
  limits.max_triangles = max_triangles;
  limits.max_file_bytes = max_file_bytes;
  if (!confine.empty()) limits.paths.confine = std::filesystem::path(confine);
  return limits;
}

std::optional<RenderOverrides> RenderFlags::frame_overrides() const {
  RenderOverrides o;
  if (!size.empty()) {
    auto wh = parse_size_text(size);
    if (!wh) {
      report_error("--size: \"" + size + "\" is not WxH, e.g. 1920x1080", kExitBadInput);
      return std::nullopt;
    }
    std::tie(o.width, o.height) = *wh;
  }
  if (!shading.empty()) o.shading = shading;
  if (!encoding.empty()) o.encoding = encoding;
  if (!background.empty()) o.background = background;
  o.samples = samples;
  if (auto e = check_render_overrides(o, scene.scene_limits())) {
    report_error(e->message, kExitBadInput);
    return std::nullopt;
  }
  return o;
}

std::optional<SceneSource> open_scene(const RenderFlags& flags) {
  auto overrides = flags.frame_overrides();
  if (!overrides) return std::nullopt;
  ModelSceneOptions defaults;
  // A model is framed for the image's aspect ratio (the sides are checked: they fit an int).
  return flags.scene.open({int(overrides->width.value_or(defaults.width)),
                           int(overrides->height.value_or(defaults.height))},
                          flags.mesh_limits());
}

std::optional<PreparedScene> prepare_render(const RenderFlags& flags, const SceneSource& source,
                                            bool float_output, const std::vector<SceneEdit>& extra,
                                            SceneFlags::Warnings warnings) {
  auto overrides = flags.frame_overrides();
  if (!overrides) return std::nullopt;
  auto scene = flags.scene.parse(source, extra, warnings);
  if (!scene) return std::nullopt;
  Scene& s = *scene;
  if (auto e = apply_render_overrides(*overrides, s, flags.scene.scene_limits())) {
    report_error(e->message, kExitBadInput);
    return std::nullopt;
  }
  if (!flags.cull.empty()) s.cull = *parse_cull(flags.cull);  // CLI11 checked the choice

  auto frame = prepare_scene(std::move(s),
                             float_output ? OutputKind::floating_point : OutputKind::fixed_point,
                             flags.mesh_limits(), source.models.get());
  if (!frame) {
    report_error(frame.error().message, kExitBadInput);
    return std::nullopt;
  }
  PreparedScene p = std::move(frame).value();
  if (warnings == SceneFlags::Warnings::print)
    for (const std::string& w : p.world.warnings) report_warning(w);
  if (flags.strict && (!p.scene.warnings.empty() || !p.world.warnings.empty())) {
    const std::size_t n = p.scene.warnings.size() + p.world.warnings.size();
    report_error(source.name + ": --strict: " + std::to_string(n) +
                     (n == 1 ? " warning" : " warnings") + " (above)",
                 kExitBadInput);
    return std::nullopt;
  }
  if (p.world.mesh.triangle_count() == 0) {
    report_error(source.name + ": nothing to render: its objects have no triangles", kExitBadInput);
    return std::nullopt;
  }
  if (!flags.scene.fit.empty()) {
    auto fitted = flags.scene.fitted_camera(p.scene, p.world);
    if (!fitted) return std::nullopt;
    p.scene.camera = *fitted;
    p.camera = camera_view_of(p.scene.camera);
  }
  p.settings.threads = flags.threads;
  return p;
}

std::optional<PreparedScene> prepare_render(const RenderFlags& flags, bool float_output) {
  auto source = open_scene(flags);
  if (!source) return std::nullopt;
  return prepare_render(flags, *source, float_output);
}

}  // namespace phong::cli
