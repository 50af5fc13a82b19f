#include "phong/lighting/light.hpp"

#include <cmath>
#include <numbers>

namespace phong {

LightingOptions profile_options(Profile profile) {
  LightingOptions o;  // the defaults are the notes' rules
  switch (profile) {
    case Profile::notes: break;
    case Profile::opengl:
      o.spot_on_ambient = SpotOnAmbient::yes;
      o.viewer = ViewerModel::infinite;     // GL_LIGHT_MODEL_LOCAL_VIEWER defaults to GL_FALSE
      o.flat = FlatSource::last_vertex;     // GL_FLAT takes the provoking (last) vertex's colour
      o.texturing = TextureRule::modulate;  // GL_TEXTURE_ENV_MODE GL_MODULATE
      break;
    case Profile::mesa:
      o = profile_options(Profile::opengl);
      o.cone_edge = ConeEdge::exclusive;
      break;
  }
  return o;
}

float cos_deg(float degrees) {
  if (degrees == 0) return 1;
  if (degrees == 90) return 0;
  if (degrees == 180) return -1;
  return float(std::cos(double(degrees) * std::numbers::pi / 180.0));
}

double degrees_of_cos(float cosine) { return std::acos(double(cosine)) * 180 / std::numbers::pi; }

std::optional<std::string> find_attenuation_problem(const Attenuation& k) {
  if (k.constant == 0 && k.linear == 0 && k.quadratic == 0)
    return "constant, linear and quadratic are all 0, so S = 1/0";
  if (!(k.range >= 0) || !std::isfinite(k.range)) return "range is not a distance >= 0";
  return std::nullopt;
}

std::optional<std::string> find_light_problem(const Light& light) {
  if (light.type != LightType::directional)
    if (auto problem = find_attenuation_problem(light.attenuation))
      return "attenuation: " + *problem;
  if (light.type != LightType::point && !(std::abs(length(light.direction) - 1) < 1e-4f))
    return "direction is not a unit vector";
  if (light.type == LightType::spot && light.spot_falloff == SpotFalloff::blend &&
      !(light.cos_cutoff >= 0 && light.cos_inner > light.cos_cutoff && light.cos_inner <= 1))
    return "a blended cone needs 0 <= inner cone < cutoff <= 90 degrees";
  return std::nullopt;
}

}  // namespace phong
