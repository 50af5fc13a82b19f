// The scene format's defaults as JSON, read from the structs' own initial values, which are what
// the scene reader falls back on: one place for them, which the browser page asks for.
#include "phong/math/numbers.hpp"
#include "phong/scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

namespace phong {

namespace {

using Json = nlohmann::ordered_json;

Json number(double x) { return tidy_number(x); }
Json triple(const Vec3& v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }
Json triple(const Color& c) { return Json::array({number(c.r), number(c.g), number(c.b)}); }

// A light of this type as the reader builds it from {"type": ...} alone, with exactly the keys
// that apply to the type.
Json light_defaults(LightType type) {
  const Light l;
  Json j{{"type", name_of(type)},
         {"ambient", triple(l.ambient)},
         {"diffuse", triple(l.diffuse)},
         {"specular", triple(l.specular)}};
  if (type != LightType::directional) j["position"] = triple(l.position);
  if (type != LightType::point) j["direction"] = triple(l.direction);
  if (type != LightType::directional)
    j["attenuation"] = {{"constant", number(l.attenuation.constant)},
                        {"linear", number(l.attenuation.linear)},
                        {"quadratic", number(l.attenuation.quadratic)}};
  if (type == LightType::spot) {
    j["cutoff_deg"] = number(degrees_of_cos(l.cos_cutoff));
    j["exponent"] = number(l.spot_exponent);
  }
  return j;
}

}  // namespace

std::string scene_defaults_json() {
  const Scene s;
  const Material m;
  const SurfaceAlpha a;
  const PrimitiveSpec p;
  const ObjectSpec o;
  Json j;
  j["image"] = {{"width", s.image.width},
                {"height", s.image.height},
                {"background", triple(s.image.background)},
                {"samples", s.image.samples},
                {"encoding", name_of(s.image.encoding)}};
  // No ortho_height: an orthographic camera's default follows from its eye, target and
  // fov_y_deg (read_camera), and a perspective one warns that it ignores one.
  j["camera"] = {{"eye", triple(s.camera.eye)},
                 {"target", triple(s.camera.target)},
                 {"up", triple(s.camera.up)},
                 {"projection", name_of(s.camera.projection)},
                 {"fov_y_deg", number(s.camera.fov_y_deg)},
                 {"near", number(s.camera.near)},
                 {"far", number(s.camera.far)}};
  j["shading"] = name_of(s.shading);
  j["cull"] = name_of(s.cull);
  // The rules beyond the profile are the profile's (profile_options).
  j["lighting"] = {{"profile", name_of(s.lighting.profile)}};
  j["material"] = {{"ambient", triple(m.ambient)},     {"diffuse", triple(m.diffuse)},
                   {"specular", triple(m.specular)},   {"emissive", triple(m.emissive)},
                   {"shininess", number(m.shininess)}, {"alpha", number(a.alpha)},
                   {"alpha_mode", name_of(a.mode)},    {"alpha_cutoff", number(a.cutoff)}};
  j["lights"] = Json::object();
  for (LightType t : {LightType::directional, LightType::point, LightType::spot})
    j["lights"][name_of(t)] = light_defaults(t);
  j["object"] = {{"size", number(p.size)},
                 {"radius", number(p.radius)},
                 {"minor_radius", number(p.minor_radius)},
                 {"segments", p.segments},
                 {"crease_angle_deg", number(o.crease_angle_deg)}};
  return j.dump();
}

}  // namespace phong
