#include "json_values.hpp"
#include "phong/report/report.hpp"
#include "phong/scene/scene.hpp"

#include <cmath>

namespace phong::report {

Json json_of(const std::vector<double>& v) {
  Json out = Json::array();
  for (double x : v) out.push_back(tidy_number(x));
  return out;
}

Json options_value(const LightingOptions& o) {
  return Json{{"specular", name_of(o.specular)},
              {"fresnel", name_of(o.fresnel)},
              {"spot_on_ambient", o.spot_on_ambient == SpotOnAmbient::yes},
              {"strict_cone_edge", o.cone_edge == ConeEdge::exclusive},
              {"viewer", name_of(o.viewer)},
              {"two_sided", o.sides == Sides::two},
              {"clamp", o.clamp == ColorClamp::unit},
              {"global_ambient", json_of(o.global_ambient)}};
}

Json breakdown_value(const LightingBreakdown& b, std::span<const Light> lights,
                     const LightingOptions& o) {
  Json out{{"color", json_of(b.color)},
           {"unclamped", json_of(b.unclamped)},
           {"emissive", json_of(b.emissive)},
           {"global_ambient", json_of(b.global_ambient)},
           {"n", json_of(b.n)},
           {"v", json_of(b.v)},
           {"normal_flipped", b.normal_flipped},
           {"options", options_value(o)}};
  const bool blinn = o.specular == SpecularModel::blinn;
  Json list = Json::array();
  for (std::size_t i = 0; i < b.lights.size(); ++i) {
    const LightContribution& c = b.lights[i];
    Json j{{"index", i}, {"type", name_of(lights[i].type)}, {"l", json_of(c.l)}};
    j["d"] = std::isfinite(c.d) ? Json(tidy_number(c.d)) : Json(nullptr);  // null: at infinity
    j["S"] = tidy_number(c.S);
    j["SP"] = tidy_number(c.SP);
    j["A"] = tidy_number(c.A);
    j["n_dot_l"] = tidy_number(c.n_dot_l);
    j[blinn ? "h" : "r"] = json_of(c.h_or_r);
    j[blinn ? "h_dot_n" : "r_dot_v"] = tidy_number(c.specular_cosine);
    j["specular_power"] = tidy_number(c.specular_power);
    j["beta"] = tidy_number(c.beta);
    j["rho_s_effective"] = json_of(c.rho_s_effective);
    j["ambient"] = json_of(c.ambient);
    j["diffuse"] = json_of(c.diffuse);
    j["specular"] = json_of(c.specular);
    list.push_back(std::move(j));
  }
  out["lights"] = std::move(list);
  return out;
}

std::string options_json(const LightingOptions& o, int indent) {
  return text_of(options_value(o), indent);
}

std::string shade_json(const LightingBreakdown& b, std::span<const Light> lights,
                       const LightingOptions& o, const std::string& material_name, int indent) {
  Json j = breakdown_value(b, lights, o);
  j["material"] = material_name;
  return text_of(j, indent);
}

}  // namespace phong::report
