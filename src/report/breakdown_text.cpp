// The text forms of the lighting breakdown and of the pixel probe: what `phong shade` and
// `phong explain` print and what the browser lab's probe shows, written once here.
#include "phong/math/numbers.hpp"
#include "phong/report/report.hpp"
#include "phong/scene/scene.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace phong::report {

namespace {

// printf into a std::string: the tables line up in columns as the command line has always
// printed them.
[[gnu::format(printf, 2, 3)]] void append(std::string& out, const char* format, ...) {
  char small[512];
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(small, sizeof small, format, args);
  va_end(args);
  if (n >= 0 && std::size_t(n) < sizeof small) {
    out.append(small, std::size_t(n));
  } else if (n > 0) {
    std::string big(std::size_t(n) + 1, '\0');
    std::vsnprintf(big.data(), big.size(), format, again);
    out.append(big.data(), std::size_t(n));
  }
  va_end(again);
}

std::string f(double x) { return format_number(x); }
std::string f(const std::vector<double>& v) { return format_numbers(v); }
template <FloatVector V>
std::string f(const V& v) {
  return format_numbers(v);
}

const char* spec_symbol(const LightingOptions& o) {
  return o.specular == SpecularModel::blinn ? "h" : "r";
}

const char* spec_cosine_name(const LightingOptions& o) {
  return o.specular == SpecularModel::blinn ? "h.n" : "r.v";
}

// Six significant digits: enough to check by hand, narrow enough to line up.
void append_row(std::string& out, const char* label, const Color& c) {
  append(out, "  %-46s %11.6g %11.6g %11.6g\n", label, double(c.r), double(c.g), double(c.b));
}

std::string describe_light(const Light& light) {
  switch (light.type) {
    case LightType::directional: return "directional, travelling " + f(light.direction);
    case LightType::point: return "point at " + f(light.position);
    case LightType::spot:
      return "spot at " + f(light.position) + ", axis s = " + f(light.direction) +
             ", cos(cutoff) = " + f(light.cos_cutoff) +
             (light.spot_falloff == SpotFalloff::blend
                  ? ", cos(inner) = " + f(light.cos_inner)
                  : ", exponent c = " + f(light.spot_exponent));
  }
  return "?";
}

}  // namespace

std::string options_text(const LightingOptions& o) {
  std::string out;
  append(out,
         "rules: specular %s (%s), fresnel %s, spot on ambient %s, cone edge %s, "
         "viewer %s, %s, %s\n",
         name_of(o.specular), spec_cosine_name(o), name_of(o.fresnel),
         o.spot_on_ambient == SpotOnAmbient::yes ? "yes (A = SP)" : "no (A = 1)",
         o.cone_edge == ConeEdge::inclusive ? ">=" : ">", name_of(o.viewer),
         o.sides == Sides::two ? "two-sided" : "one-sided",
         o.clamp == ColorClamp::unit ? "clamped to [0,1]" : "unclamped");
  return out;
}

std::string breakdown_text(const LightingBreakdown& b, std::span<const Light> lights,
                           const Material& m, const LightingOptions& o) {
  std::string out;
  append(out, "n = %s%s, v = %s\n", f(b.n).c_str(),
         b.normal_flipped ? " (flipped: two-sided back face)" : "", f(b.v).c_str());
  append(out, "material: rho_a = %s, rho_d = %s, rho_s = %s, f = %s, I_e = %s\n\n",
         f(m.ambient).c_str(), f(m.diffuse).c_str(), f(m.specular).c_str(), f(m.shininess).c_str(),
         f(m.emissive).c_str());
  append(out, "  %-46s %11s %11s %11s\n", "term", "R", "G", "B");
  append_row(out, "emissive I_e", b.emissive);
  append_row(out, "global ambient rho_a * I_a_global", b.global_ambient);
  for (std::size_t i = 0; i < b.lights.size(); ++i) {
    const LightContribution& c = b.lights[i];
    append(out, "\nlight %zu: %s\n", i, describe_light(lights[i]).c_str());
    if (std::isfinite(c.d))
      append(out, "  l = %s, d = %s, S = 1/(kc + kl d + kq d^2)%s = %s\n", f(c.l).c_str(),
             f(c.d).c_str(),
             lights[i].attenuation.range > 0
                 ? (" * max(0, 1 - (d/" + f(lights[i].attenuation.range) + ")^4)").c_str()
                 : "",
             f(c.S).c_str());
    else
      append(out, "  l = %s, at infinity: S = 1\n", f(c.l).c_str());
    append(out, "  SP = %s%s, A = %s\n", f(c.SP).c_str(),
           lights[i].type == LightType::spot && lights[i].cos_cutoff > -1
               ? (c.SP == 0 ? " (outside the cone)"
                  : lights[i].spot_falloff == SpotFalloff::blend
                      ? " = clamp((-l.s - cos(cutoff)) / (cos(inner) - cos(cutoff)), 0, 1)^2"
                      : " = (-l.s)^c")
               : " (not a spot)",
           f(c.A).c_str());
    append(out, "  l.n = %s%s\n", f(c.n_dot_l).c_str(),
           c.n_dot_l > 0 ? "" : " (light behind the surface: no diffuse, no specular)");
    append(out, "  %s = %s, %s = %s, (%s)^f = %s\n", spec_symbol(o), f(c.h_or_r).c_str(),
           spec_cosine_name(o), f(c.specular_cosine).c_str(), spec_cosine_name(o),
           f(c.specular_power).c_str());
    if (o.fresnel != Fresnel::none)
      append(out, "  beta = (1 - %s)^5 = %s, rho_s' = (1 - beta) rho_s + beta = %s\n",
             o.fresnel == Fresnel::schlick ? "l.n" : "v.n", f(c.beta).c_str(),
             f(c.rho_s_effective).c_str());
    append_row(out, "ambient  S * A * rho_a * I_a", c.ambient);
    append_row(out, "diffuse  S * SP * rho_d * I_d * max(0, l.n)", c.diffuse);
    std::string specular_label = std::string("specular S * SP * rho_s") +
                                 (o.fresnel != Fresnel::none ? "'" : "") + " * I_s * (" +
                                 spec_cosine_name(o) + ")^f";
    append_row(out, specular_label.c_str(), c.specular);
  }
  out += "\n";
  append_row(out, "sum", b.unclamped);
  append_row(out, o.clamp == ColorClamp::unit ? "colour (clamped to [0,1])" : "colour (unclamped)",
             b.color);
  return out;
}

std::string explain_text(const PreparedScene& frame, const PixelExplanation& e) {
  std::string out;
  const RenderSettings& s = frame.settings;
  const PixelProbe& probe = e.probe;
  if (!probe.covered) {
    const std::string background =
        s.transparent_background ? "none (transparent)" : f(s.background);
    append(out, "pixel (%d, %d): background %s: no triangle covers its centre\n", e.x, e.y,
           background.c_str());
    if (probe.blended_in_front > 0)
      append(out, "  under %d blended surface(s), drawn over it\n", probe.blended_in_front);
    return out;
  }
  append(out, "pixel (%d, %d), %s shading\n", e.x, e.y, name_of(s.shading));
  append(out, "object %zu (%s), triangle %u (%u of the object), %s face, material \"%s\"\n",
         e.object, e.object_source.c_str(), probe.triangle, e.triangle_in_object,
         probe.facing == Facing::front ? "front" : "back", e.material_name.c_str());
  append(out, "barycentric (perspective-correct) %s, window depth %s\n",
         f(std::vector<double>(probe.barycentric.begin(), probe.barycentric.end())).c_str(),
         f(probe.depth).c_str());
  append(out, "interpolated position x = %s, normal n = %s\n", f(probe.position).c_str(),
         f(probe.normal).c_str());
  if (!frame.world.mesh.uvs.empty()) append(out, "interpolated uv %s\n", f(probe.uv).c_str());
  bool any_map = false;
  for (MapSlot slot : kMapSlots)
    if (const auto& map = probe.maps[slot]) {
      append(out, "%s map %s: st %s, level of detail %s, texel %s = %s (alpha %s)\n",
             map_slot_name(slot), map->source.c_str(), f(map->st).c_str(), f(map->lod).c_str(),
             slot == MapSlot::diffuse ? "T" : "T'", f(map->texel.color).c_str(),
             f(map->texel.alpha).c_str());
      append(out, "  %s\n", map_rule_text(slot, frame.lighting).c_str());
      any_map = true;
    }
  for (PixelMap m : kPixelMaps)
    if (const auto& map = probe.pixel_maps[m]) {
      append(out, "%s map %s: st %s, level of detail %s, texel %s\n", pixel_map_name(m),
             map->source.c_str(), f(map->st).c_str(), f(map->lod).c_str(),
             f(map->texel.color).c_str());
      append(out, "  %s\n", pixel_map_rule_text(m).c_str());
      any_map = true;
    }
  if (const auto& map = probe.normal_map)
    append(out,
           "normal map %s: st %s, level of detail %s, texel %s: n above is the texel's "
           "(2 T - 1) in the tangent frame\n",
           map->source.c_str(), f(map->st).c_str(), f(map->lod).c_str(),
           f(map->texel.color).c_str());
  if (any_map) append(out, "  drawn %s\n", f(e.drawn).c_str());
  if (probe.material.alpha.mode != AlphaMode::opaque)
    append(out, "alpha %s: %s\n", f(probe.alpha).c_str(),
           alpha_rule_text(probe.material.alpha).c_str());
  if (probe.blended_in_front > 0)
    append(out, "under %d blended surface(s): the pixel's colour is theirs drawn over this one's\n",
           probe.blended_in_front);
  const LightingBreakdown& b = e.lighting;
  if (s.shading == ShadingMode::gouraud) {
    append(out, "\nGouraud: lit colours at the three vertices %s %s %s\n",
           f(probe.vertex_colors[0]).c_str(), f(probe.vertex_colors[1]).c_str(),
           f(probe.vertex_colors[2]).c_str());
    append(out, "interpolated here: %s; per-pixel lighting gives %s; Gouraud error %s\n",
           f(probe.gouraud).c_str(), f(b.color).c_str(), f(probe.gouraud - b.color).c_str());
  } else if (s.shading == ShadingMode::flat) {
    append(out, "\nflat: the triangle's colour (lit once at its centroid) is %s\n",
           f(probe.flat).c_str());
  }
  out += "\nper-pixel lighting at this point:\n";
  out += options_text(frame.lighting);
  out += breakdown_text(b, frame.scene.lights, probe.material.material, frame.lighting);
  return out;
}

}  // namespace phong::report
