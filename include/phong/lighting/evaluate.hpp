// The lighting equation of the notes (SPEC section 2), once, as a pure function. Gouraud calls
// it per vertex, Phong per pixel, `phong shade` and `phong explain` with the breakdown.
// Symbols as in the notes: n unit surface normal, v unit towards the eye, l unit from the point
// towards the light, h = normalize(l + v), r = 2 (l.n) n - l; d the distance to the light.
#pragma once

#include "phong/lighting/light.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace phong {

enum class Facing { front, back };

struct SurfacePoint {
  Vec3 position{};
  Vec3 normal{};                 // need not be unit; a zero normal gets no diffuse or specular
  Facing facing = Facing::front; // with Sides::two a back-facing point is lit with -normal
};

struct Eye {
  Vec3 position{};               // for the local viewer
  Vec3 towards_viewer{0, 0, 1};  // unit, for the infinite viewer (minus the view direction)
};

// Below this distance a light is taken to be at the shaded point: l has no direction, and is
// taken as n (the limit as the light approaches from in front of the surface).
inline constexpr float kCoincidentDistance = 1e-6f;
// The attenuation denominator is floored here, so a light at the point with kc = 0 stays finite.
inline constexpr float kMinAttenuationDenominator = 1e-6f;

// Everything about one light at one point: the terms of the equation and their ingredients.
struct LightContribution {
  Vec3 l{};
  float d = std::numeric_limits<float>::infinity();  // infinite for a directional light
  float S = 1;                 // distance attenuation
  float SP = 1;                // spot factor
  float A = 1;                 // the spot factor as applied to ambient (1 or SP)
  float n_dot_l = 0;
  Vec3 h_or_r{};               // h (Blinn) or r (Phong), per the options
  float specular_cosine = 0;   // max(0, h.n) or max(0, r.v)
  float specular_power = 0;    // specular_cosine^f, 0 where l.n <= 0
  float beta = 0;              // Schlick's (1 - cos)^5; 0 without Fresnel
  Color rho_s_effective{};     // rho_s, or (1 - beta) rho_s + beta
  Color ambient{}, diffuse{}, specular{};
};

struct LightingBreakdown {
  Vec3 n{}, v{};
  bool normal_flipped = false;  // two-sided lighting of a back face
  Color emissive{};
  Color global_ambient{};       // rho_a * I_a_global
  std::vector<LightContribution> lights;
  Color unclamped{};
  Color color{};                // the result, clamped per the options
};

// r = 2 (l.n) n - l: l mirrored about the unit normal n.
inline Vec3 reflect_about_normal(const Vec3& l, const Vec3& n) { return 2 * dot(l, n) * n - l; }

// x^f for x in [0, 1], as the specular and spot exponents need it. Whole exponents up to 256
// (nearly every material and spot in practice) go by repeated squaring, several times faster
// than pow and within a few float ulps of it; 0^0 = 1 as pow has it.
[[gnu::always_inline]] inline float power(float x, float f) {
  if (f >= 0 && f <= 256 && f == float(int(f))) {
    int e = int(f);
    float result = 1, base = x;
    while (e) {
      if (e & 1) result *= base;
      base *= base;
      e >>= 1;
    }
    return result;
  }
  return std::pow(x, f);
}

// The spot factor SP of the notes: 0 outside the cone, (-l.s)^c inside; 1 for a non-spot.
[[gnu::always_inline]] inline float spot_factor(const Light& light, const Vec3& l, ConeEdge edge) {
  if (light.type != LightType::spot || light.cos_cutoff <= -1) return 1;
  float cos_phi = -dot(l, light.direction);
  bool inside = edge == ConeEdge::inclusive ? cos_phi >= light.cos_cutoff
                                            : cos_phi > light.cos_cutoff;
  if (!inside) return 0;
  // pow(0, 0) = 1: a hard-edged cone at cutoff 90 is full brightness up to the edge.
  return power(std::max(cos_phi, 0.0f), light.spot_exponent);
}

inline float distance_attenuation(const Attenuation& k, float d) {
  float denominator = k.constant + k.linear * d + k.quadratic * d * d;
  return 1 / std::max(denominator, kMinAttenuationDenominator);
}

// How much of a contribution to compute. `full` fills every field for the breakdown; `terms`
// skips what cannot change the ambient, diffuse and specular terms (h and the powers where the
// point is outside the cone or faces away from the light), so rendering pays only for what it
// draws. Both give bit-identical terms: the skipped products are exact zeros.
enum class Detail { full, terms };

// Always inlined into the per-pixel loop: called out of line it returns the whole struct through
// memory (measured: a third of the Phong frame time), inlined only the used terms survive.
template <Detail kDetail = Detail::full>
[[gnu::always_inline]] inline LightContribution light_contribution(const Light& light, const Vec3& x, const Vec3& n,
                                            const Vec3& v, const Material& m,
                                            const LightingOptions& o) {
  LightContribution c;
  if (light.type == LightType::directional) {
    c.l = -light.direction;
  } else {
    Vec3 to_light = light.position - x;
    c.d = length(to_light);
    c.l = c.d > kCoincidentDistance ? to_light * (1 / c.d) : n;
    c.S = distance_attenuation(light.attenuation, c.d);
  }
  c.SP = spot_factor(light, c.l, o.cone_edge);
  c.A = o.spot_on_ambient == SpotOnAmbient::yes ? c.SP : 1.0f;
  c.ambient = (c.S * c.A) * (m.ambient * light.ambient);

  c.n_dot_l = dot(n, c.l);
  bool lit = c.n_dot_l > 0;
  if constexpr (kDetail == Detail::terms) {
    if (!lit || c.SP == 0) return c;
  }
  c.diffuse = lit ? (c.S * c.SP * c.n_dot_l) * (m.diffuse * light.diffuse) : Color{};

  if (o.specular == SpecularModel::blinn) {
    c.h_or_r = normalize_or_zero(c.l + v);  // zero when l = -v: then h.n = 0
    c.specular_cosine = std::max(0.0f, dot(c.h_or_r, n));
  } else {
    c.h_or_r = reflect_about_normal(c.l, n);
    c.specular_cosine = std::max(0.0f, dot(c.h_or_r, v));
  }
  c.rho_s_effective = m.specular;
  if (o.fresnel != Fresnel::none) {
    float cosine = o.fresnel == Fresnel::schlick ? c.n_dot_l : dot(n, v);
    cosine = std::clamp(cosine, 0.0f, 1.0f);
    float one_minus = 1 - cosine;
    c.beta = one_minus * one_minus * one_minus * one_minus * one_minus;
    c.rho_s_effective = (1 - c.beta) * m.specular + splat<Color>(c.beta);
  }
  if (lit) {
    c.specular_power = power(c.specular_cosine, m.shininess);
    c.specular = (c.S * c.SP * c.specular_power) * (c.rho_s_effective * light.specular);
  }
  return c;
}

// The normal and view vector the equation uses at a point, after two-sided flipping.
struct ShadingFrame {
  Vec3 n, v;
  bool flipped;
};

inline ShadingFrame shading_frame(const SurfacePoint& p, const Eye& eye,
                                  const LightingOptions& o) {
  Vec3 n = normalize_or_zero(p.normal);
  bool flip = o.sides == Sides::two && p.facing == Facing::back;
  Vec3 v = o.viewer == ViewerModel::local ? normalize_or_zero(eye.position - p.position)
                                          : eye.towards_viewer;
  return {flip ? -n : n, v, flip};
}

inline Color finish_color(const Color& unclamped, const LightingOptions& o) {
  return o.clamp == ColorClamp::unit ? clamp01(unclamped) : unclamped;
}

// I = I_e + rho_a I_a_global + sum_i (ambient_i + diffuse_i + specular_i), unclamped.
// on_light(c) sees each light's contribution: a no-op for rendering, a recorder for explain.
template <Detail kDetail, class OnLight>
Color sum_lighting(const ShadingFrame& f, const Vec3& x, const Material& m,
                   std::span<const Light> lights, const LightingOptions& o, OnLight&& on_light) {
  Color sum = m.emissive + m.ambient * o.global_ambient;
  for (const Light& light : lights) {
    LightContribution c = light_contribution<kDetail>(light, x, f.n, f.v, m, o);
    sum += c.ambient + c.diffuse + c.specular;
    on_light(c);
  }
  return sum;
}

inline Color evaluate_lighting(const SurfacePoint& p, const Eye& eye, const Material& m,
                               std::span<const Light> lights, const LightingOptions& o) {
  ShadingFrame f = shading_frame(p, eye, o);
  return finish_color(
      sum_lighting<Detail::terms>(f, p.position, m, lights, o, [](const LightContribution&) {}), o);
}

// The same evaluation, keeping every term for a student to check.
LightingBreakdown explain_lighting(const SurfacePoint& p, const Eye& eye, const Material& m,
                                   std::span<const Light> lights, const LightingOptions& o);

}  // namespace phong
