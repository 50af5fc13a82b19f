// The JavaScript face of the Phong lab (embind): text and bytes in, text and bytes out. Every
// answer that can fail is a JSON envelope, {"value": ...} or {"error": "the loader's message"},
// which page/lab.js turns into a value or a thrown Error.
#include "lab.hpp"

#include "phong/report/report.hpp"
#include "phong/scene/builtin.hpp"
#include "phong/scene/scene.hpp"

#include <emscripten/bind.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace phong::web {

namespace {

using nlohmann::json;

std::string error_envelope(const std::string& message) { return json{{"error", message}}.dump(); }
// value_json is JSON text already (the report module's objects).
std::string value_envelope(const std::string& value_json) {
  return "{\"value\":" + value_json + "}";
}

// A vector argument as JSON text, e.g. "[1, 0]"; name is used in the message.
Result<std::vector<double>> read_vector(const std::string& text, const char* name) {
  auto j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_array())
    return Error{std::string(name) + " is not an array of numbers"};
  std::vector<double> v;
  for (const json& x : j) {
    if (!x.is_number()) return Error{std::string(name) + " is not an array of numbers"};
    double d = x.get<double>();
    if (!std::isfinite(d)) return Error{std::string(name) + " has a number that is not finite"};
    v.push_back(d);
  }
  return v;
}

template <class Answer, class ToJson>
std::string answer_envelope(const Result<Answer>& answer, ToJson to_json) {
  if (!answer) return error_envelope(answer.error().message);
  return value_envelope(to_json(answer.value(), -1));
}

std::string lerp(const std::string& x1, const std::string& x2, double alpha) {
  auto a = read_vector(x1, "x1"), b = read_vector(x2, "x2");
  if (!a) return error_envelope(a.error().message);
  if (!b) return error_envelope(b.error().message);
  if (!std::isfinite(alpha)) return error_envelope("alpha is not finite");
  return answer_envelope(report::lerp_vectors(a.value(), b.value(), alpha), report::lerp_json);
}

std::string inverse_lerp(const std::string& x1, const std::string& x2, const std::string& u) {
  auto a = read_vector(x1, "x1"), b = read_vector(x2, "x2"), c = read_vector(u, "u");
  for (auto* r : {&a, &b, &c})
    if (!*r) return error_envelope(r->error().message);
  return answer_envelope(report::inverse_lerp_vectors(a.value(), b.value(), c.value()),
                         report::inverse_lerp_json);
}

std::string barycentric(const std::string& a, const std::string& b, const std::string& c,
                        const std::string& p) {
  auto va = read_vector(a, "a"), vb = read_vector(b, "b"), vc = read_vector(c, "c"),
       vp = read_vector(p, "p");
  for (auto* r : {&va, &vb, &vc, &vp})
    if (!*r) return error_envelope(r->error().message);
  return answer_envelope(
      report::barycentric_vectors(va.value(), vb.value(), vc.value(), vp.value()),
      report::barycentric_json);
}

std::string builtin_scene() { return std::string(builtin_scene_text()); }

// A frame's overrides as JSON text, {"width": 640, "height": 360, "shading": "phong",
// "samples": 4}, each optional: the library checks their values (check_render_overrides), this
// only their JSON types.
Result<RenderOverrides> read_overrides(const std::string& text) {
  auto j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{"the overrides are not a JSON object"};
  RenderOverrides o;
  const std::pair<const char*, std::optional<std::int64_t>*> numbers[] = {
      {"width", &o.width}, {"height", &o.height}, {"samples", &o.samples}};
  for (auto [key, field] : numbers) {
    auto v = j.find(key);
    if (v == j.end() || v->is_null()) continue;
    if (!v->is_number())
      return Error{std::string(key) + ": expected an integer, found " + v->type_name()};
    double x = v->get<double>();
    // Whole numbers as large as 2^62 keep their value for the library's message.
    if (!(x == std::floor(x)) || !(std::abs(x) < 0x1p62))
      return Error{std::string(key) + ": " + v->dump() + " is not an integer"};
    *field = std::int64_t(x);
  }
  if (auto v = j.find("shading"); v != j.end() && !v->is_null()) {
    if (!v->is_string())
      return Error{std::string("shading: expected a string, found ") + v->type_name()};
    o.shading = v->get<std::string>();
  }
  return o;
}

// "" (the last render's), or a shading the library checks as --shading.
Result<std::optional<ShadingMode>> read_shading(const std::string& shading) {
  if (shading.empty()) return std::optional<ShadingMode>();
  RenderOverrides o;
  o.shading = shading;
  if (auto e = check_render_overrides(o)) return *e;
  return parse_shading(shading);
}

class LabBinding {
 public:
  std::string set_scene(const std::string& text, const std::string& name) {
    auto r = lab_.set_scene(text, name);
    if (!r) return error_envelope(r.error().message);
    return json{{"value", {{"warnings", r.value()}}}}.dump();
  }

  void forget_world() { lab_.forget_world(); }

  // An image the page decoded for the texture maps: rgba is a Uint8Array (embind's std::string
  // takes its bytes), width x height RGBA8 pixels, top row first. {"value": null} or the error.
  std::string add_image(const std::string& file_name, int width, int height,
                        const std::string& rgba) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(rgba.data());
    if (auto e = lab_.add_image(file_name, width, height, {bytes, rgba.size()}))
      return error_envelope(e->message);
    return value_envelope("null");
  }
  void clear_images() { lab_.clear_images(); }
  int image_count() const { return int(lab_.image_count()); }

  // What render() would say of these overrides, without drawing: {"value": null} or the error.
  std::string check(const std::string& overrides) const {
    auto o = read_overrides(overrides);
    if (!o) return error_envelope(o.error().message);
    if (auto e = lab_.check(o.value())) return error_envelope(e->message);
    return value_envelope("null");
  }

  // overrides: read_overrides' JSON. On success the bytes are read with view_pixels() and
  // color_pixels().
  // overlay: "" or "wireframe".
  std::string render(const std::string& overrides, const std::string& view, double difference_scale,
                     const std::string& overlay) {
    RenderRequest r;
    auto o = read_overrides(overrides);
    if (!o) return error_envelope(o.error().message);
    r.overrides = std::move(o).value();
    auto v = parse_view(view);
    if (!v) return error_envelope("view \"" + view + "\" is not one the page knows");
    r.view = *v;
    r.difference_scale = float(difference_scale);
    if (overlay == "wireframe")
      r.overlay = Overlay::wireframe;
    else if (!overlay.empty())
      return error_envelope("overlay \"" + overlay + "\" is not one the page knows");
    auto out = lab_.render(r);
    if (!out) return error_envelope(out.error().message);
    view_ = out.value();
    const RenderStats& s = lab_.stats();
    return json{{"value",
                 {{"triangles", s.triangles_in},
                  {"triangles_drawn", s.triangles_drawn},
                  {"seconds_vertices", s.seconds_vertices},
                  {"seconds_setup", s.seconds_setup},
                  {"seconds_raster", s.seconds_raster}}}}
        .dump();
  }

  emscripten::val view_pixels() const {
    return view_ ? emscripten::val(emscripten::typed_memory_view(view_->size(), view_->data()))
                 : emscripten::val::null();
  }
  emscripten::val color_pixels() const {
    const auto& c = lab_.color_rgba();
    return emscripten::val(emscripten::typed_memory_view(c.size(), c.data()));
  }

  std::string scene_for_model(const std::string& file_name, int width, int height) const {
    auto r = lab_.scene_for_model(file_name, width, height);
    if (!r) return error_envelope(r.error().message);
    return json{{"value", r.value()}}.dump();
  }

  std::string rules() const { return lab_.rules_json(); }

  // shading: "" for the last render's.
  std::string explain(int x, int y, const std::string& shading) {
    auto mode = read_shading(shading);
    if (!mode) return error_envelope(mode.error().message);
    auto r = lab_.explain(x, y, mode.value());
    if (!r) return error_envelope(r.error().message);
    return value_envelope(r.value());
  }
  std::string explain_text(int x, int y, const std::string& shading) {
    auto mode = read_shading(shading);
    if (!mode) return error_envelope(mode.error().message);
    auto r = lab_.explain_text(x, y, mode.value());
    if (!r) return error_envelope(r.error().message);
    return json{{"value", r.value()}}.dump();
  }
  std::string curves(int x, int y, const std::string& shading) {
    auto mode = read_shading(shading);
    if (!mode) return error_envelope(mode.error().message);
    auto r = lab_.curves(x, y, mode.value());
    if (!r) return error_envelope(r.error().message);
    return value_envelope(r.value());
  }

  // points: JSON [[x, y, z], ...] in world space; answers [[px, py] or null, ...].
  std::string project(const std::string& points) const {
    auto j = json::parse(points, nullptr, false);
    if (j.is_discarded() || !j.is_array()) return error_envelope("points is not an array");
    std::vector<Vec3> world;
    for (const json& p : j) {
      auto v = read_vector(p.dump(), "a point");
      if (!v) return error_envelope(v.error().message);
      if (v.value().size() != 3) return error_envelope("a point has 3 components");
      world.push_back({float(v.value()[0]), float(v.value()[1]), float(v.value()[2])});
    }
    json out = json::array();
    for (const auto& p : lab_.project(world)) out.push_back(p ? json{(*p)[0], (*p)[1]} : json());
    return json{{"value", out}}.dump();
  }

 private:
  Lab lab_;
  const std::vector<std::uint8_t>* view_ = nullptr;
};

}  // namespace

}  // namespace phong::web

EMSCRIPTEN_BINDINGS(phong_lab) {
  using namespace phong::web;
  emscripten::function("builtinScene", &builtin_scene);
  emscripten::function("sceneDefaults",
                       emscripten::optional_override([] { return phong::scene_defaults_json(); }));
  emscripten::function("lerp", &lerp);
  emscripten::function("inverseLerp", &inverse_lerp);
  emscripten::function("barycentric", &barycentric);
  emscripten::function("modelDir",
                       emscripten::optional_override([] { return std::string(Lab::model_dir()); }));
  emscripten::class_<LabBinding>("Lab")
      .constructor<>()
      .function("setScene", &LabBinding::set_scene)
      .function("forgetWorld", &LabBinding::forget_world)
      .function("addImage", &LabBinding::add_image)
      .function("clearImages", &LabBinding::clear_images)
      .function("imageCount", &LabBinding::image_count)
      .function("check", &LabBinding::check)
      .function("render", &LabBinding::render)
      .function("viewPixels", &LabBinding::view_pixels)
      .function("colorPixels", &LabBinding::color_pixels)
      .function("rules", &LabBinding::rules)
      .function("sceneForModel", &LabBinding::scene_for_model)
      .function("explain", &LabBinding::explain)
      .function("explainText", &LabBinding::explain_text)
      .function("curves", &LabBinding::curves)
      .function("project", &LabBinding::project);
}
