#include "render_setup.hpp"

#include "cli_support.hpp"
#include "phong/frontend/model_scene.hpp"

#include <cstdio>

namespace phong::cli {

void RenderFlags::add(CLI::App& sub, SceneArgument scene_argument) {
  if (scene_argument == SceneArgument::positional) scene.add_scene_argument(sub);
  else scene.add_limit_flags(sub);
  scene.add_model_flags(sub);
  sub.add_option("--size", size, "image size WxH, e.g. 1920x1080 (default: the scene's)");
  sub.add_option("--shading", shading, "flat, gouraud or phong (default: the scene's)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  scene.add_lighting_flags(sub);
  sub.add_option("--samples", samples, "samples per pixel, 1 to 64 (default: the scene's)")
      ->check(CLI::Range(1, 64));
  sub.add_option("--threads", threads, "worker threads (default: one per core)")
      ->check(CLI::Range(1, 1024));
  sub.add_option("--cull", cull, "cull none, back or front faces (default: the scene's)")
      ->check(CLI::IsMember({"none", "back", "front"}));
  sub.add_option("--max-triangles", max_triangles, "refuse scenes with more triangles")
      ->check(CLI::PositiveNumber);
  sub.add_option("--max-file-bytes", max_file_bytes, "refuse model files larger than this")
      ->check(CLI::PositiveNumber);
}

MeshLimits RenderFlags::mesh_limits() const {
  MeshLimits limits;
  limits.max_triangles = max_triangles;
  limits.max_file_bytes = max_file_bytes;
  return limits;
}

namespace {

std::optional<std::pair<int, int>> size_flag(const RenderFlags& flags) {
  if (flags.size.empty()) return std::pair{0, 0};
  auto size = parse_image_size(flags.size);
  if (!size) {
    report_error("--size: \"" + flags.size + "\" is not WxH with 1 <= W, H <= 65536", kExitBadInput);
    return std::nullopt;
  }
  return size;
}

}  // namespace

std::optional<SceneSource> open_scene(const RenderFlags& flags) {
  auto size = size_flag(flags);
  if (!size) return std::nullopt;
  ModelSceneOptions defaults;
  if (size->first == 0) *size = {defaults.width, defaults.height};
  return flags.scene.open(*size, flags.mesh_limits());
}

std::optional<PreparedRender> prepare_render(const RenderFlags& flags, const SceneSource& source,
                                             bool float_output, const std::vector<SceneEdit>& extra,
                                             SceneFlags::Warnings warnings) {
  auto size = size_flag(flags);
  if (!size) return std::nullopt;
  auto scene = flags.scene.parse(source, extra, warnings);
  if (!scene) return std::nullopt;
  Scene& s = *scene;
  if (size->first != 0) std::tie(s.image.width, s.image.height) = *size;
  if (std::int64_t(s.image.width) * s.image.height > flags.scene.max_pixels) {
    report_error(std::to_string(s.image.width) + "x" + std::to_string(s.image.height) +
                     " is more than the limit of " + std::to_string(flags.scene.max_pixels) +
                     " pixels (raise it with --max-pixels)",
                 kExitBadInput);
    return std::nullopt;
  }
  if (!flags.shading.empty()) s.shading = *parse_shading(flags.shading);
  if (flags.samples > 0) s.image.samples = flags.samples;
  if (!flags.cull.empty()) s.cull = *parse_cull(flags.cull);  // CLI11 checked the choice

  auto frame = make_frame(std::move(s), float_output ? OutputKind::floating_point : OutputKind::fixed_point,
                          flags.mesh_limits(), source.models.get());
  if (!frame) {
    report_error(frame.error().message, kExitBadInput);
    return std::nullopt;
  }
  Frame p = std::move(frame).value();
  if (warnings == SceneFlags::Warnings::print)
    for (const std::string& w : p.world.warnings) report_warning(w);
  if (p.world.mesh.triangle_count() == 0) {
    report_error(source.name + ": nothing to render: its objects have no triangles", kExitBadInput);
    return std::nullopt;
  }
  p.settings.threads = flags.threads;
  return p;
}

std::optional<PreparedRender> prepare_render(const RenderFlags& flags, bool float_output) {
  auto source = open_scene(flags);
  if (!source) return std::nullopt;
  return prepare_render(flags, *source, float_output);
}

}  // namespace phong::cli
