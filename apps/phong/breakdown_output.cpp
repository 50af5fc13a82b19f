#include "breakdown_output.hpp"

#include "phong/scene/scene.hpp"

#include <cmath>
#include <cstdio>

namespace phong::cli {

namespace {

const char* spec_symbol(const LightingOptions& o) {
  return o.specular == SpecularModel::blinn ? "h" : "r";
}

const char* spec_cosine_name(const LightingOptions& o) {
  return o.specular == SpecularModel::blinn ? "h.n" : "r.v";
}

// Six significant digits: enough to check by hand, narrow enough to line up.
void print_row(const char* label, const Color& c) {
  std::printf("  %-46s %11.6g %11.6g %11.6g\n", label, double(c.r), double(c.g), double(c.b));
}

std::string describe_light(const Light& light) {
  switch (light.type) {
    case LightType::directional: return "directional, travelling " + format(light.direction);
    case LightType::point: return "point at " + format(light.position);
    case LightType::spot:
      return "spot at " + format(light.position) + ", axis s = " + format(light.direction) +
             ", cos(cutoff) = " + format(light.cos_cutoff) +
             ", exponent c = " + format(light.spot_exponent);
  }
  return "?";
}

}  // namespace

void print_options(const LightingOptions& o) {
  std::printf(
      "rules: specular %s (%s), fresnel %s, spot on ambient %s, cone edge %s, "
      "viewer %s, %s, %s\n",
      name_of(o.specular), spec_cosine_name(o), name_of(o.fresnel),
      o.spot_on_ambient == SpotOnAmbient::yes ? "yes (A = SP)" : "no (A = 1)",
      o.cone_edge == ConeEdge::inclusive ? ">=" : ">", name_of(o.viewer),
      o.sides == Sides::two ? "two-sided" : "one-sided",
      o.clamp == ColorClamp::unit ? "clamped to [0,1]" : "unclamped");
}

void print_breakdown(const LightingBreakdown& b, std::span<const Light> lights, const Material& m,
                     const LightingOptions& o) {
  std::printf("n = %s%s, v = %s\n", format(b.n).c_str(),
              b.normal_flipped ? " (flipped: two-sided back face)" : "", format(b.v).c_str());
  std::printf("material: rho_a = %s, rho_d = %s, rho_s = %s, f = %s, I_e = %s\n\n",
              format(m.ambient).c_str(), format(m.diffuse).c_str(), format(m.specular).c_str(),
              format(m.shininess).c_str(), format(m.emissive).c_str());
  std::printf("  %-46s %11s %11s %11s\n", "term", "R", "G", "B");
  print_row("emissive I_e", b.emissive);
  print_row("global ambient rho_a * I_a_global", b.global_ambient);
  for (std::size_t i = 0; i < b.lights.size(); ++i) {
    const LightContribution& c = b.lights[i];
    std::printf("\nlight %zu: %s\n", i, describe_light(lights[i]).c_str());
    if (std::isfinite(c.d))
      std::printf("  l = %s, d = %s, S = 1/(kc + kl d + kq d^2) = %s\n", format(c.l).c_str(),
                  format(c.d).c_str(), format(c.S).c_str());
    else
      std::printf("  l = %s, at infinity: S = 1\n", format(c.l).c_str());
    std::printf("  SP = %s%s, A = %s\n", format(c.SP).c_str(),
                lights[i].type == LightType::spot && lights[i].cos_cutoff > -1
                    ? (c.SP == 0 ? " (outside the cone)" : " = (-l.s)^c")
                    : " (not a spot)",
                format(c.A).c_str());
    std::printf("  l.n = %s%s\n", format(c.n_dot_l).c_str(),
                c.n_dot_l > 0 ? "" : " (light behind the surface: no diffuse, no specular)");
    std::printf("  %s = %s, %s = %s, (%s)^f = %s\n", spec_symbol(o), format(c.h_or_r).c_str(),
                spec_cosine_name(o), format(c.specular_cosine).c_str(), spec_cosine_name(o),
                format(c.specular_power).c_str());
    if (o.fresnel != Fresnel::none)
      std::printf("  beta = (1 - %s)^5 = %s, rho_s' = (1 - beta) rho_s + beta = %s\n",
                  o.fresnel == Fresnel::schlick ? "l.n" : "v.n", format(c.beta).c_str(),
                  format(c.rho_s_effective).c_str());
    print_row("ambient  S * A * rho_a * I_a", c.ambient);
    print_row("diffuse  S * SP * rho_d * I_d * max(0, l.n)", c.diffuse);
    std::string specular_label = std::string("specular S * SP * rho_s") +
                                 (o.fresnel != Fresnel::none ? "'" : "") + " * I_s * (" +
                                 spec_cosine_name(o) + ")^f";
    print_row(specular_label.c_str(), c.specular);
  }
  std::printf("\n");
  print_row("sum", b.unclamped);
  print_row(o.clamp == ColorClamp::unit ? "colour (clamped to [0,1])" : "colour (unclamped)",
            b.color);
}

}  // namespace phong::cli
