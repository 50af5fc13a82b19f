#include "lighting_curves.hpp"

#include "phong/math/numbers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phong::web {

namespace {

constexpr int kSamples = 121;
constexpr double kDegree = std::numbers::pi / 180;

// A frame on the unit normal z = (0, 0, 1): the direction at `deg` from it, in the x-z plane.
Vec3 at_angle(double deg) {
  return {float(std::sin(deg * kDegree)), 0.0f, float(std::cos(deg * kDegree))};
}
const Vec3 kNormal{0, 0, 1};
const Vec3 kOrigin{0, 0, 0};

double angle_deg(double cosine) { return std::acos(std::clamp(cosine, -1.0, 1.0)) / kDegree; }

// The library's contribution of `light` at the origin, normal z, seen from `v`.
LightContribution contribution(const Light& light, const Vec3& v, const Material& m,
                               const LightingOptions& o) {
  return light_contribution<Detail::full, float>(light, kOrigin, kNormal, v, m, o);
}

// The specular lobe against the angle between the mirror direction r and v: the light along
// the normal (so r = n), v turned away from it by the angle. Phong's (r.v)^f is cos^f of the
// angle; Blinn's (h.n)^f, with h halfway between n and v, is cos^f of half the angle: the
// wider lobe for the same f.
double lobe_at(double deg, SpecularModel model, const Material& m, LightingOptions o) {
  Light light;
  light.type = LightType::directional;
  light.direction = -kNormal;
  o.specular = model;
  o.fresnel = Fresnel::none;
  return contribution(light, at_angle(deg), m, o).specular_power;
}

// The distance attenuation S of a point light d away along the normal.
double attenuation_at(double d, const Light& like, const Material& m, const LightingOptions& o) {
  Light light;
  light.type = LightType::point;
  light.attenuation = like.attenuation;
  light.position = float(d) * kNormal;
  return contribution(light, kNormal, m, o).S;
}

// The spot factor SP at `deg` off the spot's axis: the spot above the point along the normal,
// its axis turned away from the point by the angle.
double spot_at(double deg, const Light& like, const Material& m, const LightingOptions& o) {
  Light light = like;
  light.position = kNormal;
  light.direction = -at_angle(deg);
  light.attenuation = {};
  return contribution(light, kNormal, m, o).SP;
}

// Schlick's beta at `deg` between n and the rule's vector (l for schlick, v for schlick-view):
// a directional light and the eye at that angle.
double fresnel_at(double deg, Fresnel rule, const Material& m, LightingOptions o) {
  Light light;
  light.type = LightType::directional;
  const Vec3 towards = at_angle(deg);
  light.direction = -towards;
  o.fresnel = rule;
  return contribution(light, towards, m, o).beta;
}

template <class F>
Curve sampled(std::string name, std::string x_label, std::string y_label, double x_max, F at) {
  Curve c;
  c.name = std::move(name);
  c.x_label = std::move(x_label);
  c.y_label = std::move(y_label);
  for (int i = 0; i < kSamples; ++i) {
    const double x = x_max * i / (kSamples - 1);
    c.samples.push_back({x, at(x)});
  }
  return c;
}

template <class F>
void mark(Curve& c, double x, double probe_value, F at) {
  c.mark = CurvePoint{x, probe_value};
  c.curve_at_mark = at(x);
}

}  // namespace

std::vector<Curve> lighting_curves(const Light& light, const Material& m, const LightingOptions& o,
                                   const LightContribution& c, const Vec3& n, const Vec3& v) {
  std::vector<Curve> curves;
  const bool lit = c.n_dot_l > 0;
  for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn}) {
    const bool phong = model == SpecularModel::phong;
    auto at = [&](double deg) { return lobe_at(deg, model, m, o); };
    Curve lobe = sampled(phong ? "phong lobe" : "blinn lobe", "angle between r and v (degrees)",
                         phong ? "(r.v)^f" : "(h.n)^f", 180, at);
    // The probe on the curve of the rule in force: Phong's r.v is the cosine of the angle;
    // with l along n, h.n is the cosine of half of it.
    if (lit && o.specular == model) {
      mark(lobe, angle_deg(c.specular_cosine) * (phong ? 1 : 2), c.specular_power, at);
    }
    curves.push_back(std::move(lobe));
  }
  if (light.type != LightType::directional) {
    const double d_max = std::max(10.0, 2 * double(c.d));
    auto at = [&](double d) { return attenuation_at(d, light, m, o); };
    Curve s = sampled("attenuation", "distance d", "S = 1/(kc + kl d + kq d^2)", d_max, at);
    mark(s, c.d, c.S, at);
    curves.push_back(std::move(s));
  }
  if (light.type == LightType::spot && light.cos_cutoff > -1) {
    auto at = [&](double deg) { return spot_at(deg, light, m, o); };
    Curve sp =
        sampled("spot", "angle phi between -l and the axis s (degrees)", "SP = (-l.s)^c", 90, at);
    sp.cutoff_deg = angle_deg(light.cos_cutoff);
    sp.exponent = light.spot_exponent;
    const double cos_phi = -double(dot(c.l, light.direction));
    if (angle_deg(cos_phi) <= 90) mark(sp, angle_deg(cos_phi), c.SP, at);
    curves.push_back(std::move(sp));
  }
  const Fresnel rule = o.fresnel == Fresnel::none ? Fresnel::schlick : o.fresnel;
  auto at = [&](double deg) { return fresnel_at(deg, rule, m, o); };
  Curve beta = sampled("fresnel",
                       rule == Fresnel::schlick ? "angle between l and n (degrees)"
                                                : "angle between v and n (degrees)",
                       "beta = (1 - cos)^5", 90, at);
  if (o.fresnel != Fresnel::none) {
    // Beta is taken of the cosine clamped to [0, 1]: a light or eye below the surface has the
    // beta of 90 degrees (angle_deg clamps the same way).
    const double cosine = rule == Fresnel::schlick ? double(c.n_dot_l) : double(dot(n, v));
    mark(beta, std::min(90.0, angle_deg(cosine)), c.beta, at);
  }
  curves.push_back(std::move(beta));
  return curves;
}

std::string curves_json(const std::vector<Curve>& curves) {
  nlohmann::json out = nlohmann::json::array();
  for (const Curve& c : curves) {
    nlohmann::json samples = nlohmann::json::array();
    for (const CurvePoint& p : c.samples) samples.push_back({p.x, tidy_number(float(p.y))});
    nlohmann::json j{{"name", c.name},
                     {"x_label", c.x_label},
                     {"y_label", c.y_label},
                     {"samples", samples},
                     {"mark", nullptr}};
    if (c.mark) {
      // The probe's value as `phong explain --json` shows it (its float's shortest form).
      j["mark"] = {c.mark->x, tidy_number(float(c.mark->y))};
      j["curve_at_mark"] = tidy_number(float(c.curve_at_mark));
    }
    if (c.cutoff_deg) j["cutoff_deg"] = tidy_number(float(*c.cutoff_deg));
    if (c.exponent) j["exponent"] = tidy_number(float(*c.exponent));
    out.push_back(std::move(j));
  }
  return out.dump();
}

}  // namespace phong::web
