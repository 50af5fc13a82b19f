#include "lab.hpp"

#include "lighting_curves.hpp"
#include "phong/overlay/overlay.hpp"

#include "phong/frontend/model_scene.hpp"
#include "phong/report/report.hpp"
#include "phong/scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace phong::web {

namespace {

// The command line's 8-bit conversion (to_unorm8) for every pixel; with normal_remap the world
// normal is shown as 0.5 n + 0.5, as `phong render --aov normal` writes it.
void to_rgba(const Image& image, bool normal_remap, std::vector<std::uint8_t>& out) {
  out.resize(image.pixels.size() * 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    Color c = image.pixels[i];
    if (normal_remap) c = 0.5f * c + splat<Color>(0.5f);
    out[4 * i + 0] = to_unorm8(c.r);
    out[4 * i + 1] = to_unorm8(c.g);
    out[4 * i + 2] = to_unorm8(c.b);
    out[4 * i + 3] = 255;
  }
}

// The renderer's 8-bit colours (ColorFormat::unorm8 or srgb8: the bytes the command line's PNG
// holds) with an opaque alpha: the frame's colours never exist in float, a quarter of the
// memory traffic, and no conversion a pixel after the frame.
void to_rgba(const Image8& image, std::vector<std::uint8_t>& out) {
  const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
  out.resize(pixels * 4);
  const std::uint8_t* in = image.bytes.data();
  std::uint8_t* o = out.data();
  for (std::size_t i = 0; i < pixels; ++i, in += 3, o += 4) {
    o[0] = in[0];
    o[1] = in[1];
    o[2] = in[2];
    o[3] = 255;
  }
}

// The part of a scene file that build_world reads: equal keys give equal worlds.
std::string world_key_of(const std::string& scene_json) {
  auto j = nlohmann::json::parse(scene_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return {};
  nlohmann::json key = {{"objects", j.value("objects", nlohmann::json())},
                        {"materials", j.value("materials", nlohmann::json())}};
  return key.dump();
}

// The command line's limits, lowered to what fits in the module's 2 GiB: about 250 bytes a
// triangle through the renderer, and the model file itself also lives in memory.
const MeshLimits kPageLimits{.max_file_bytes = std::uint64_t(256) << 20,
                             .max_triangles = 2'000'000};

}  // namespace

std::optional<View> parse_view(std::string_view name) {
  static constexpr std::pair<std::string_view, View> kNames[] = {
      {"image", View::image},     {"emissive", View::emissive}, {"ambient", View::ambient},
      {"diffuse", View::diffuse}, {"specular", View::specular}, {"normal", View::normal},
      {"gouraud", View::gouraud}, {"phong", View::phong},       {"difference", View::difference}};
  for (auto [n, v] : kNames)
    if (n == name) return v;
  return std::nullopt;
}

Lab::Lab() = default;

Result<std::vector<std::string>> Lab::set_scene(const std::string& scene_json,
                                                const std::string& name) {
  auto scene = parse_scene(scene_json, name, model_dir());
  if (!scene) return scene.error();
  std::vector<std::string> warnings = scene.value().warnings;
  std::string key = world_key_of(scene_json);
  if (frame_ && !key.empty() && key == world_key_) {
    // Same objects and materials: a frame of the new scene without objects, and the old world.
    Scene s = std::move(scene).value();
    auto objects = std::move(s.objects);
    s.objects.clear();
    auto frame = prepare_scene(std::move(s), OutputKind::fixed_point, kPageLimits);
    if (!frame) return frame.error();
    frame.value().world = std::move(frame_->world);
    frame.value().scene.objects = std::move(objects);
    frame_ = std::move(frame).value();
    // The world's warnings hold for as long as it is drawn (a map without its image).
    for (const std::string& w : frame_->world.warnings) warnings.push_back(w);
    return warnings;
  }
  TextureCache textures = images_.texture_cache();
  auto frame = prepare_scene(std::move(scene).value(), OutputKind::fixed_point, kPageLimits,
                             nullptr, &textures);
  if (!frame) return frame.error();
  for (const std::string& w : frame.value().world.warnings) warnings.push_back(w);
  frame_ = std::move(frame).value();
  world_key_ = key;
  return warnings;
}

std::optional<Error> Lab::add_image(const std::string& file_name, int width, int height,
                                    std::span<const std::uint8_t> rgba_top_first) {
  if (auto e = images_.add(file_name, width, height, rgba_top_first)) return e;
  forget_world();
  return std::nullopt;
}

void Lab::clear_images() {
  images_.clear();
  forget_world();
}

const RenderOutput& Lab::draw(const ImageSettings& image, ShadingMode shading, AovSelection aovs,
                              ColorFormat color_format) {
  RenderSettings& s = frame_->settings;
  s.width = image.width;
  s.height = image.height;
  s.shading = shading;
  s.samples = image.samples;
  s.aovs = aovs;
  s.color_format = color_format;
  s.threads = 1;  // the page's module is built without threads
  const RenderOutput& out = renderer_.render(frame_->input());
  stats_ = out.stats;
  return out;
}

Result<Lab::Drawn> Lab::drawn_with(const RenderOverrides& overrides) const {
  if (!frame_) return Error{"no scene"};
  // A copy: the scene's own image and shading stay, for the next frame's overrides.
  Drawn d{frame_->scene.image, frame_->scene.shading};
  if (auto e = apply_render_overrides(overrides, d.image, d.shading, kPageSceneLimits)) return *e;
  return d;
}

std::optional<Error> Lab::check(const RenderOverrides& overrides) const {
  auto d = drawn_with(overrides);
  if (!d) return d.error();
  return std::nullopt;
}

Result<const std::vector<std::uint8_t>*> Lab::render(const RenderRequest& r) {
  auto drawn = drawn_with(r.overrides);
  if (!drawn) return drawn.error();
  const ImageSettings& image = drawn.value().image;
  const ShadingMode shading = drawn.value().shading;

  // The colour frames encoded as the command line writes the scene's PNG (sRGB for a dropped
  // glTF model); the difference and the terms stay linear, as data.
  const ColorFormat colors =
      image.encoding == ColorEncoding::srgb ? ColorFormat::srgb8 : ColorFormat::unorm8;
  AovSelection aovs;
  aovs.depth = r.overlay == Overlay::wireframe;
  // The overlay goes on a copy of the view's bytes: color_rgba() stays the image.
  auto overlaid = [&](const std::vector<std::uint8_t>* bytes,
                      const RenderOutput& out) -> const std::vector<std::uint8_t>* {
    if (r.overlay == Overlay::none) return bytes;
    if (bytes != &view_rgba_) view_rgba_ = *bytes;
    draw_wireframe(frame_->world.mesh, frame_->camera, *out.depth,
                   {view_rgba_.data(), out.depth->width, out.depth->height, 4});
    return &view_rgba_;
  };

  if (r.view == View::gouraud || r.view == View::phong) {
    to_rgba(draw(image, ShadingMode::gouraud, {}, colors).color8, view_rgba_);
    const RenderOutput& phong = draw(image, ShadingMode::phong, aovs, colors);
    to_rgba(phong.color8, color_rgba_);
    if (r.view == View::phong) view_rgba_ = color_rgba_;
    // The probe explains the Phong frame, the last one drawn.
    return overlaid(&view_rgba_, phong);
  }
  if (r.view == View::difference) {  // of the float colours
    Image gouraud = draw(image, ShadingMode::gouraud, {}, ColorFormat::linear_float).color;
    const RenderOutput& phong = draw(image, ShadingMode::phong, aovs, ColorFormat::linear_float);
    to_rgba(phong.color, false, color_rgba_);
    for (std::size_t i = 0; i < gouraud.pixels.size(); ++i) {
      Color g = gouraud.pixels[i], p = phong.color.pixels[i];
      Color d{std::abs(g.r - p.r), std::abs(g.g - p.g), std::abs(g.b - p.b)};
      gouraud.pixels[i] = r.difference_scale * d;
    }
    to_rgba(gouraud, false, view_rgba_);
    return overlaid(&view_rgba_, phong);
  }

  aovs.emissive = r.view == View::emissive;
  aovs.ambient = r.view == View::ambient;
  aovs.diffuse = r.view == View::diffuse;
  aovs.specular = r.view == View::specular;
  aovs.normal = r.view == View::normal;
  const RenderOutput& out = draw(image, shading, aovs, colors);
  to_rgba(out.color8, color_rgba_);
  const std::optional<Image>* aov = nullptr;
  switch (r.view) {
    case View::emissive: aov = &out.emissive; break;
    case View::ambient: aov = &out.ambient; break;
    case View::diffuse: aov = &out.diffuse; break;
    case View::specular: aov = &out.specular; break;
    case View::normal: aov = &out.normal; break;
    default: break;
  }
  if (!aov) return overlaid(&color_rgba_, out);
  to_rgba(**aov, r.view == View::normal, view_rgba_);
  return overlaid(&view_rgba_, out);
}

Result<std::string> Lab::scene_for_model(const std::string& file_name, int width,
                                         int height) const {
  ModelSceneOptions options;
  options.width = width;
  options.height = height;
  options.scene_dir = model_dir();
  return scene_text_for_model(std::filesystem::path(model_dir()) / file_name, options, kPageLimits);
}

std::string Lab::rules_json() const {
  return frame_ ? report::options_json(frame_->lighting) : "null";
}

Result<report::PixelExplanation> Lab::explanation(int x, int y,
                                                  std::optional<ShadingMode> shading) {
  if (!frame_) return Error{"no scene"};
  RenderSettings& s = frame_->settings;
  if (shading) s.shading = *shading;
  if (x < 0 || y < 0 || x >= s.width || y >= s.height)
    return Error{"pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                 std::to_string(s.width) + "x" + std::to_string(s.height) + " image"};
  return report::explain_pixel(*frame_, x, y);
}

Result<std::string> Lab::explain(int x, int y, std::optional<ShadingMode> shading) {
  auto e = explanation(x, y, shading);
  if (!e) return e.error();
  return report::explain_json(*frame_, e.value());
}

Result<std::string> Lab::explain_text(int x, int y, std::optional<ShadingMode> shading) {
  auto e = explanation(x, y, shading);
  if (!e) return e.error();
  return report::explain_text(*frame_, e.value());
}

Result<std::string> Lab::curves(int x, int y, std::optional<ShadingMode> shading) {
  auto e = explanation(x, y, shading);
  if (!e) return e.error();
  const report::PixelExplanation& p = e.value();
  std::string out = "[";
  if (p.probe.covered) {
    const auto& lights = frame_->scene.lights;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      if (i) out += ",";
      out += curves_json(lighting_curves(lights[i], p.probe.material.material, frame_->lighting,
                                         p.lighting.lights[i], p.lighting.n, p.lighting.v));
    }
  }
  return out + "]";
}

std::vector<std::optional<std::array<double, 2>>> Lab::project(std::span<const Vec3> points) const {
  std::vector<std::optional<std::array<double, 2>>> out;
  if (!frame_) return out;
  const RenderSettings& s = frame_->settings;
  const Mat4 clip_from_world =
      clip_from_view(frame_->camera, s.width, s.height) * view_from_world(frame_->camera);
  for (const Vec3& p : points) {
    const Vec4 c = clip_from_world * Vec4{p.x, p.y, p.z, 1};
    if (!(c.w > 0)) {
      out.push_back(std::nullopt);
      continue;
    }
    // The viewport transform of OpenGL (2.1, section 2.11), as the vertex stage places corners.
    out.push_back(std::array<double, 2>{(double(c.x) / c.w + 1) * 0.5 * s.width,
                                        (1 - double(c.y) / c.w) * 0.5 * s.height});
  }
  return out;
}

}  // namespace phong::web
