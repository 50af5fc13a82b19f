#include "render_setup.hpp"

#include "cli_support.hpp"

#include <cstdio>

namespace phong::cli {

void RenderFlags::add(CLI::App& sub, SceneArgument scene_argument) {
  if (scene_argument == SceneArgument::positional) scene.add_scene_argument(sub);
  else scene.add_limit_flags(sub);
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


std::optional<PreparedRender> prepare_render(const RenderFlags& flags, bool float_output) {
  auto scene = flags.scene.load();
  if (!scene) return std::nullopt;
  Scene& s = *scene;
  if (!flags.size.empty()) {
    auto size = parse_image_size(flags.size);
    if (!size) {
      report_error("--size: \"" + flags.size + "\" is not WxH with 1 <= W, H <= 65536", kExitBadInput);
      return std::nullopt;
    }
    s.image.width = size->first;
    s.image.height = size->second;
  }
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

  MeshLimits limits;
  limits.max_triangles = flags.max_triangles;
  limits.max_file_bytes = flags.max_file_bytes;
  auto frame = make_frame(std::move(s), float_output ? OutputKind::floating_point : OutputKind::fixed_point, limits);
  if (!frame) {
    report_error(frame.error().message, kExitBadInput);
    return std::nullopt;
  }
  Frame p = std::move(frame).value();
  for (const std::string& w : p.world.warnings) report_warning(w);
  p.settings.threads = flags.threads;
  return p;
}

}  // namespace phong::cli
