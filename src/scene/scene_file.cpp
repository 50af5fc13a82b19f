// Reads the scene file format of docs/scene-format.md into a Scene, validating every field.
#include "json_reader.hpp"
#include "phong/math/mat.hpp"
#include "phong/math/normalize_wide.hpp"
#include "phong/raster/render.hpp"  // kMaxImageSide
#include "phong/scene/scene.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace phong {

using json_detail::InputError;
using json_detail::Json;
using json_detail::ObjectReader;
using json_detail::Range;
using json_detail::ReadContext;

namespace {

// Scene files describe; meshes carry the bulk. This keeps a mistaken path from loading gigabytes.
constexpr std::uintmax_t kMaxSceneFileBytes = 64u << 20;
constexpr Range kNonNegative{0, 3.4e38};
constexpr Range kPositive{0, 3.4e38, true};

template <class E>
E read_enum(ObjectReader& r, std::string_view key, std::optional<E> (*parse)(std::string_view),
            const char* choices, E fallback) {
  auto text = r.string(key);
  if (!text) return fallback;
  auto value = parse(*text);
  if (!value) r.fail(key, "\"" + *text + "\" is not one of " + choices);
  return *value;
}

template <class E>
std::optional<E> read_optional_enum(ObjectReader& r, std::string_view key,
                                    std::optional<E> (*parse)(std::string_view),
                                    const char* choices) {
  if (!r.has(key)) return std::nullopt;
  return read_enum(r, key, parse, choices, E{});
}

void read_image(ObjectReader& r, ImageSettings& image, const SceneLimits& limits) {
  constexpr Range kSide{1, double(kMaxImageSide)};
  image.width = r.integer("width", kSide).value_or(image.width);
  image.height = r.integer("height", kSide).value_or(image.height);
  if (auto problem = find_pixel_limit_problem(image.width, image.height, limits))
    r.fail_here(*problem);
  if (const Json* b = r.get("background"); b && b->is_string()) {
    if (b->get<std::string>() != "transparent")
      r.fail("background", "expected a colour or \"transparent\"");
    image.transparent_background = true;
  } else {
    image.background = r.color("background").value_or(image.background);
  }
  image.samples = r.integer("samples", {1, double(limits.max_samples)}).value_or(image.samples);
  image.encoding = read_enum(r, "encoding", parse_color_encoding, "linear, srgb", image.encoding);
  r.finish();
}

void read_camera(ObjectReader& r, Camera& camera) {
  camera.eye = r.vec3("eye").value_or(camera.eye);
  camera.target = r.vec3("target").value_or(camera.target);
  camera.up = r.vec3("up").value_or(camera.up);
  camera.projection =
      read_enum(r, "projection", parse_projection, "perspective, orthographic", camera.projection);
  const bool orthographic = camera.projection == Projection::orthographic;
  camera.fov_y_deg = float(r.number("fov_y_deg", {0, 180, true}).value_or(camera.fov_y_deg));
  if (camera.fov_y_deg >= 180) r.fail("fov_y_deg", "must be less than 180");
  const auto ortho_height = orthographic ? r.number("ortho_height", kPositive) : std::nullopt;
  if (!orthographic) r.ignore("ortho_height", "a perspective camera's extent is its fov_y_deg");
  // An orthographic view may start at the eye (glTF's znear 0); a perspective one cannot.
  camera.near =
      float(r.number("near", orthographic ? kNonNegative : kPositive).value_or(camera.near));
  camera.far = float(r.number("far", kPositive).value_or(camera.far));
  if (!(camera.far > camera.near)) r.fail("far", "must be greater than near");
  // The view is built in float (look_at), normalising target - eye with float squares: they
  // overflow beyond a distance of about 1.8e19 and underflow below about 1e-22, and the view
  // direction would be zero (every up then "parallel" to it). So the distance is checked first.
  const Vec3 forward = camera.target - camera.eye;
  if (forward == Vec3{}) r.fail("target", "is the same point as eye");
  const Vec3 view = normalize_or_zero(forward);  // as look_at computes it
  if (!all_finite(view) || view == Vec3{}) {
    const double distance =
        std::hypot(double(camera.target.x) - camera.eye.x, double(camera.target.y) - camera.eye.y,
                   double(camera.target.z) - camera.eye.z);
    r.fail("target", "is " + json_detail::format_number(distance) +
                         " from eye; a camera aims across distances of about 1e-22 to 1e19 only");
  }
  // Without its own extent, an orthographic view frames the target's plane as the perspective
  // view of fov_y_deg does, so switching the projection keeps the target's size.
  if (orthographic) {
    const double tan_half = std::tan(double(camera.fov_y_deg) * std::numbers::pi / 360);
    const float height =
        float(ortho_height ? *ortho_height : 2 * double(length(forward)) * tan_half);
    if (!(height > 0) || !std::isfinite(height))
      r.fail("ortho_height", "must be a positive float (from 1e-38 to 3.4e38)");
    camera.ortho_height = height;
  }
  // Up's length means nothing: normalised in double, so that no length overflows in look_at.
  camera.up = normalize_wide_or_zero(camera.up);
  if (!(length(cross(view, camera.up)) > 1e-6f))
    r.fail("up", "is zero or parallel to the view direction");
  // The view's translation is the eye in view axes (-dot(axis, eye) in float): an eye near
  // float's limit can overflow it to infinity, and nothing would be drawn.
  const Mat4 view_matrix = look_at(camera.eye, camera.target, camera.up);
  for (int row = 0; row < 3; ++row)
    if (!std::isfinite(view_matrix(row, 3)))
      r.fail("eye",
             "is too far from the origin: its distance along a view axis leaves float's range");
  r.finish();
}

void read_lighting(ObjectReader& r, LightingRules& rules) {
  rules.profile = read_enum(r, "profile", parse_profile, "notes, opengl, mesa", rules.profile);
  rules.global_ambient = r.color("global_ambient");
  rules.specular = read_optional_enum(r, "specular", parse_specular, "blinn, phong");
  rules.fresnel = read_optional_enum(r, "fresnel", parse_fresnel, "none, schlick, schlick-view");
  rules.viewer = read_optional_enum(r, "viewer", parse_viewer, "local, infinite");
  if (auto two = r.boolean("two_sided")) rules.sides = *two ? Sides::two : Sides::one;
  if (auto on = r.boolean("spot_on_ambient"))
    rules.spot_on_ambient = *on ? SpotOnAmbient::yes : SpotOnAmbient::no;
  if (auto strict = r.boolean("strict_cone_edge"))
    rules.cone_edge = *strict ? ConeEdge::exclusive : ConeEdge::inclusive;
  if (auto clamp = r.boolean("clamp")) rules.clamp = *clamp ? ColorClamp::unit : ColorClamp::none;
  rules.flat = read_optional_enum(r, "flat_source", parse_flat_source, "centroid, last_vertex");
  rules.texturing = read_optional_enum(r, "texturing", parse_texture_rule, "reflectance, modulate");
  if (auto separate = r.boolean("separate_specular"))
    rules.specular_color = *separate ? SpecularColor::separate : SpecularColor::single;
  r.finish();
}

// A map: its image's path (relative to the scene file's folder), or an object with the image
// and how it is sampled.
// A map whose object may say its "strength" (a normal map's tilt, up to 100; an occlusion
// map's, up to 1) has most_strength > 0.
std::optional<TextureMapRef> read_map(ObjectReader& r, std::string_view key,
                                      const std::filesystem::path& base_dir,
                                      double most_strength = 0) {
  const Json* v = r.get(key);
  if (!v) return std::nullopt;
  TextureMapRef map;
  map.where = r.context().source + " " + r.pointer_of(key);
  if (v->is_string()) {
    map.image = base_dir / v->get<std::string>();
    return map;
  }
  ObjectReader mr(*v, r.pointer_of(key), r.context());
  auto image = mr.string("image");
  if (!image) mr.fail_here("missing \"image\" (the texture's file)");
  map.image = base_dir / *image;
  const char* wraps = "repeat, clamp_to_edge, mirrored_repeat";
  const TextureWrap wrap = read_enum(mr, "wrap", parse_texture_wrap, wraps, TextureWrap::repeat);
  map.sampler.wrap_s = read_enum(mr, "wrap_s", parse_texture_wrap, wraps, wrap);
  map.sampler.wrap_t = read_enum(mr, "wrap_t", parse_texture_wrap, wraps, wrap);
  map.sampler.filter = read_enum(mr, "filter", parse_texture_filter, "nearest, bilinear, trilinear",
                                 map.sampler.filter);
  map.scale = mr.vec2("scale").value_or(map.scale);
  map.offset = mr.vec2("offset").value_or(map.offset);
  map.encoding = read_enum(mr, "encoding", parse_color_encoding, "linear, srgb", map.encoding);
  if (most_strength > 0)
    map.strength = float(mr.number("strength", {0, most_strength}).value_or(map.strength));
  mr.finish();
  return map;
}

NamedMaterial read_material(ObjectReader& r, const std::string& name,
                            const std::filesystem::path& base_dir) {
  NamedMaterial named{name, {}, std::nullopt};
  Material& m = named.material;
  m.ambient = r.color("ambient").value_or(m.ambient);
  m.diffuse = r.color("diffuse").value_or(m.diffuse);
  m.specular = r.color("specular").value_or(m.specular);
  m.emissive = r.color("emissive").value_or(m.emissive);
  m.shininess = float(r.number("shininess", {0, 1e4}).value_or(m.shininess));
  for (MapSlot slot : kMapSlots)
    named.maps[slot] = read_map(r, std::string(map_slot_name(slot)) + "_map", base_dir);
  named.normal_map = read_map(r, "normal_map", base_dir, 100);
  named.pixel_maps.shininess = read_map(r, "shininess_map", base_dir);
  named.pixel_maps.occlusion = read_map(r, "occlusion_map", base_dir, 1);
  SurfaceAlpha& a = named.alpha;
  a.alpha = float(r.number("alpha", {0, 1}).value_or(a.alpha));
  a.cutoff = float(r.number("alpha_cutoff", {0, 1}).value_or(a.cutoff));
  named.alpha_map = read_map(r, "alpha_map", base_dir);
  // Without a mode, a material that says it is see-through is blended.
  const AlphaMode implied = a.alpha < 1 || named.alpha_map ? AlphaMode::blend : AlphaMode::opaque;
  a.mode = read_enum(r, "alpha_mode", parse_alpha_mode, "opaque, mask, blend", implied);
  r.finish();
  return named;
}

Light read_light(ObjectReader& r) {
  Light light;
  auto type_text = r.string("type");
  if (!type_text) r.fail_here("missing \"type\" (directional, point or spot)");
  auto type = parse_light_type(*type_text);
  if (!type) r.fail("type", "\"" + *type_text + "\" is not one of directional, point, spot");
  light.type = *type;
  light.ambient = r.color("ambient").value_or(light.ambient);
  light.diffuse = r.color("diffuse").value_or(light.diffuse);
  light.specular = r.color("specular").value_or(light.specular);

  if (light.type == LightType::directional) {
    r.ignore("position", "a directional light has no position");
    r.ignore("attenuation", "a directional light is at infinity (S = 1)");
  } else {
    light.position = r.vec3("position").value_or(light.position);
    if (const Json* k = r.get("attenuation")) {
      ObjectReader kr(*k, r.pointer_of("attenuation"), r.context());
      Attenuation& a = light.attenuation;
      a.constant = float(kr.number("constant", kNonNegative).value_or(a.constant));
      a.linear = float(kr.number("linear", kNonNegative).value_or(a.linear));
      a.quadratic = float(kr.number("quadratic", kNonNegative).value_or(a.quadratic));
      a.range = float(kr.number("range", {0, 3.4e38, true}).value_or(a.range));
      if (auto problem = find_attenuation_problem(a)) kr.fail_here(*problem);
      kr.finish();
    }
  }

  if (light.type == LightType::point) {
    r.ignore("direction", "a point light shines in every direction");
  } else {
    if (auto direction = r.vec3("direction")) {
      // Any length, normalised in double: in float, the squares of [3e38, 3e38, 0] overflow
      // (giving a zero direction) and those of [1e-30, 0, 0] underflow (calling it zero).
      light.direction = normalize_wide_or_zero(*direction);
      if (light.direction == Vec3{}) r.fail("direction", "is the zero vector");
    }
  }

  if (light.type == LightType::spot) {
    if (auto cutoff = r.number("cutoff_deg", {0, 180})) {
      if (*cutoff > 90 && *cutoff != 180)
        r.fail("cutoff_deg",
               json_detail::format_number(*cutoff) + " is outside [0,90] and is not 180");
      light.cos_cutoff = cos_deg(float(*cutoff));
    }
    light.spot_exponent = float(r.number("exponent", {0, 128}).value_or(0));
    if (auto inner = r.number("inner_cutoff_deg", {0, 90})) {
      if (r.has("exponent"))
        r.fail("inner_cutoff_deg", "and exponent are two falloffs of a cone: give one of them");
      if (!(light.cos_cutoff >= 0 && cos_deg(float(*inner)) > light.cos_cutoff))
        r.fail("inner_cutoff_deg", json_detail::format_number(*inner) +
                                       " is not less than the cutoff_deg (at most 90)");
      light.spot_falloff = SpotFalloff::blend;
      light.cos_inner = cos_deg(float(*inner));
    }
  } else {
    r.ignore("cutoff_deg", "only a spot light has a cone");
    r.ignore("exponent", "only a spot light has a cone");
    r.ignore("inner_cutoff_deg", "only a spot light has a cone");
  }
  r.finish();
  return light;
}

Transform read_transform(ObjectReader& r) {
  Transform t;
  t.translate = r.vec3("translate").value_or(t.translate);
  t.rotate_deg = r.vec3("rotate_deg").value_or(t.rotate_deg);
  if (const Json* s = r.get("scale")) {
    if (s->is_number()) {
      float k = float(r.number("scale", kPositive).value());
      t.scale = {k, k, k};
    } else {
      t.scale = r.vec3("scale").value();
      for (std::size_t i = 0; i < 3; ++i)
        if (!(t.scale[i] != 0))
          r.fail_at(json_detail::child_pointer(r.pointer_of("scale"), i), "is 0");
    }
  }
  r.finish();
  return t;
}

ObjectSpec read_object(ObjectReader& r, const std::filesystem::path& base_dir, const Scene& scene,
                       const SceneLimits& limits) {
  ObjectSpec object;
  object.pointer = r.pointer();
  bool has_mesh = r.has("mesh"), has_primitive = r.has("primitive");
  if (has_mesh == has_primitive)
    r.fail_here("needs exactly one of \"mesh\" (a file) or \"primitive\"");
  if (has_mesh) {
    std::string path = r.string("mesh").value();
    if (path.empty()) r.fail("mesh", "is an empty path");
    object.source = MeshFileSpec{base_dir / path};
  } else {
    PrimitiveSpec p;
    p.kind =
        read_enum(r, "primitive", parse_primitive, "plane, cube, sphere, torus, teapot", p.kind);
    p.size = float(r.number("size", kPositive).value_or(p.size));
    p.radius = float(r.number("radius", kPositive).value_or(p.radius));
    p.minor_radius = float(r.number("minor_radius", kPositive).value_or(p.minor_radius));
    p.segments = r.integer("segments", {3, double(limits.max_segments)}).value_or(p.segments);
    object.source = p;
  }
  if (auto name = r.string("material")) {
    if (!scene.find_material(*name)) r.fail("material", "no material named \"" + *name + "\"");
    object.material = *name;
  }
  object.crease_angle_deg =
      float(r.number("crease_angle_deg", {0, 180}).value_or(object.crease_angle_deg));
  if (const Json* t = r.get("transform")) {
    ObjectReader tr(*t, r.pointer_of("transform"), r.context());
    object.transform = read_transform(tr);
  }
  r.finish();
  return object;
}

template <class F>
void for_each_element(ObjectReader& r, std::string_view key, F&& read_one) {
  const Json* list = r.get(key);
  if (!list) return;
  if (!list->is_array()) r.fail(key, std::string("expected an array, found ") + list->type_name());
  for (std::size_t i = 0; i < list->size(); ++i)
    read_one((*list)[i], json_detail::child_pointer(r.pointer_of(key), i));
}

}  // namespace

Result<Scene> parse_scene(std::string_view text, const std::string& name,
                          const std::filesystem::path& base_dir, const SceneLimits& limits) {
  Scene scene;
  ReadContext context{name, &scene.warnings};
  try {
    Json root = json_detail::parse_json_strictly(text, name);
    ObjectReader r(root, "", context);
    if (const Json* v = r.get("image")) {
      ObjectReader section(*v, "/image", context);
      read_image(section, scene.image, limits);
    }
    if (const Json* v = r.get("camera")) {
      ObjectReader section(*v, "/camera", context);
      read_camera(section, scene.camera);
    }
    scene.shading = read_enum(r, "shading", parse_shading, shading_names().c_str(), scene.shading);
    scene.cull = read_enum(r, "cull", parse_cull, "none, back, front", scene.cull);
    if (const Json* v = r.get("lighting")) {
      ObjectReader section(*v, "/lighting", context);
      read_lighting(section, scene.lighting);
    }
    if (const Json* v = r.get("materials")) {
      ObjectReader section(*v, "/materials", context);
      for (const auto& [material_name, value] : v->items()) {
        ObjectReader mr(value, section.pointer_of(material_name), context);
        section.get(material_name);
        scene.materials.push_back(read_material(mr, material_name, base_dir));
      }
      section.finish();
    }
    for_each_element(r, "lights", [&](const Json& v, const std::string& pointer) {
      if (scene.lights.size() >= std::size_t(limits.max_lights))
        throw InputError(name + " " + pointer + ": more than " + std::to_string(limits.max_lights) +
                         " lights");
      ObjectReader lr(v, pointer, context);
      // A label, by which --set reaches the light (/lights/key/diffuse); no rule of lighting.
      scene.light_names.push_back(lr.string("name").value_or(""));
      scene.lights.push_back(read_light(lr));
    });
    for_each_element(r, "objects", [&](const Json& v, const std::string& pointer) {
      ObjectReader orr(v, pointer, context);
      scene.objects.push_back(read_object(orr, base_dir, scene, limits));
    });
    r.finish();
  } catch (const InputError& e) {
    return Error{json_detail::printable(e.what())};
  }
  for (std::string& warning : scene.warnings) warning = json_detail::printable(warning);
  return scene;
}

std::optional<std::string> find_pixel_limit_problem(int width, int height,
                                                    const SceneLimits& limits) {
  if (std::int64_t(width) * height <= limits.max_pixels) return std::nullopt;
  std::string problem = std::to_string(width) + "x" + std::to_string(height) +
                        " is more than the limit of " + std::to_string(limits.max_pixels) +
                        " pixels";
  if (!limits.max_pixels_option.empty())
    problem += " (raise it with " + std::string(limits.max_pixels_option) + ")";
  return problem;
}

Result<Scene> load_scene(const std::filesystem::path& file, const SceneLimits& limits) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return Error{file.string() + ": is a directory"};
  auto size = std::filesystem::file_size(file, ec);
  if (ec) return Error{file.string() + ": cannot open the scene file (" + ec.message() + ")"};
  if (size > kMaxSceneFileBytes)
    return Error{file.string() + ": " + std::to_string(size) +
                 " bytes is too large for a scene file (meshes belong in their own files)"};
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot open the scene file"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{file.string() + ": cannot read the scene file"};
  auto scene = parse_scene(text.str(), file.string(), file.parent_path(), limits);
  if (scene) scene.value().file = file;
  return scene;
}

}  // namespace phong
