#include "phong/frontend/frame.hpp"

#include <charconv>

namespace phong {

CameraView camera_view_of(const Camera& c) {
  return {c.eye, c.target, c.up, c.fov_y_deg, c.near, c.far};
}

CullMode cull_mode_of(CullFaces cull) {
  switch (cull) {
    case CullFaces::none: return CullMode::none;
    case CullFaces::back: return CullMode::back;
    case CullFaces::front: return CullMode::front;
  }
  return CullMode::none;
}

std::optional<std::pair<int, int>> parse_image_size(std::string_view text) {
  auto x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  auto number = [](std::string_view digits) -> std::optional<int> {
    int v = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || v < 1 || v > 65536)
      return std::nullopt;
    return v;
  };
  auto w = number(text.substr(0, x)), h = number(text.substr(x + 1));
  if (!w || !h) return std::nullopt;
  return std::pair{*w, *h};
}

Result<Frame> make_frame(Scene scene, OutputKind output, const MeshLimits& limits,
                         MeshFiles* files) {
  auto world = build_world(scene, limits, files);
  if (!world) return world.error();
  Frame f;
  f.world = std::move(world).value();
  LightingRules rules = scene.lighting;
  if (!rules.clamp) rules.clamp = output == OutputKind::floating_point ? ColorClamp::none : ColorClamp::unit;
  f.lighting = resolve(rules);
  f.camera = camera_view_of(scene.camera);
  f.settings.width = scene.image.width;
  f.settings.height = scene.image.height;
  f.settings.samples = scene.image.samples;
  f.settings.background = scene.image.background;
  f.settings.shading = scene.shading;
  f.settings.cull = cull_mode_of(scene.cull);
  f.scene = std::move(scene);
  return f;
}

}  // namespace phong
