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
#include <type_traits>
#include <vector>

namespace phong {

enum class Facing { front, back };

// How the lighting takes a point's normal. as_given: it need not be unit, and is normalised
// first (normalize_or_zero). unit: it is normalize_or_zero's result already, as the renderer's
// interpolated normals and the pixel probe's are, and is used as it is: normalising it again
// would cost a square root and three divisions per point and move its last bits.
enum class NormalForm { as_given, unit };

struct SurfacePoint {
  Vec3 position{};
  Vec3 normal{};                  // any length unless normal_form is unit; a zero normal gets
                                  // no diffuse or specular
  Facing facing = Facing::front;  // with Sides::two a back-facing point is lit with -normal
  NormalForm normal_form = NormalForm::as_given;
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

// The equation below is written once over a lane type F (phong/math/lanes.hpp): F = float is
// one point (shade, explain, the probe), F = Lanes<N> is N pixels or vertices at once (the
// renderer, evaluate_lighting_batch). Branches on the point are selects on masks; branches on
// the rules (LightingOptions) and on the light test values that are the same for every lane.
template <class F>
using ColorOf = std::conditional_t<kIsOneLane<F>, Color, Vec3T<F>>;

// A point's constant (a light's colour, the eye) as every lane's value.
template <class F>
inline ColorOf<F> broadcast(const Color& c) {
  if constexpr (kIsOneLane<F>)
    return c;
  else
    return {F(c.r), F(c.g), F(c.b)};
}
template <class F>
inline Vec3T<F> broadcast(const Vec3& p) {
  if constexpr (kIsOneLane<F>)
    return p;
  else
    return {F(p.x), F(p.y), F(p.z)};
}

// Everything about one light at one point: the terms of the equation and their ingredients.
template <class F>
struct LightContributionT {
  Vec3T<F> l{};
  F d = std::numeric_limits<float>::infinity();  // infinite for a directional light
  F S = 1;                                       // distance attenuation
  F SP = 1;                                      // spot factor
  F A = 1;                                       // the spot factor as applied to ambient (1 or SP)
  F n_dot_l = 0;
  Vec3T<F> h_or_r{};             // h (Blinn) or r (Phong), per the options
  F specular_cosine = 0;         // max(0, h.n) or max(0, r.v)
  F specular_power = 0;          // specular_cosine^f, 0 where l.n <= 0
  F beta = 0;                    // Schlick's (1 - cos)^5; 0 without Fresnel
  ColorOf<F> rho_s_effective{};  // rho_s, or (1 - beta) rho_s + beta
  ColorOf<F> ambient{}, diffuse{}, specular{};
};
using LightContribution = LightContributionT<float>;

struct LightingBreakdown {
  Vec3 n{}, v{};
  bool normal_flipped = false;  // two-sided lighting of a back face
  Color emissive{};
  Color global_ambient{};  // rho_a * I_a_global
  std::vector<LightContribution> lights;
  Color unclamped{};
  Color color{};  // the result, clamped per the options
};

// A material whose colours may differ per lane (vertex colours replace rho_a and rho_d, maps
// make reflectances per point). The exponent is one for every lane (a batch never mixes
// materials), or, where a map makes one per point (PointArrays::shininess), per lane:
// shininess_lanes with shininess_varies.
template <class F>
struct MaterialLanes {
  ColorOf<F> ambient, diffuse, specular, emissive;
  float shininess = 0;
  F shininess_lanes{};
  bool shininess_varies = false;
};

// Whether a material's exponent differs per lane (never for one point's Material).
template <class M>
[[gnu::always_inline]] inline bool exponent_per_lane(const M& m) {
  if constexpr (std::is_same_v<M, Material>)
    return false;
  else
    return m.shininess_varies;
}
template <class F>
using MaterialOf = std::conditional_t<kIsOneLane<F>, Material, MaterialLanes<F>>;

template <class F>
inline MaterialLanes<F> broadcast(const Material& m) {
  return {broadcast<F>(m.ambient),
          broadcast<F>(m.diffuse),
          broadcast<F>(m.specular),
          broadcast<F>(m.emissive),
          m.shininess,
          F(m.shininess),
          false};
}

// r = 2 (l.n) n - l: l mirrored about the unit normal n.
template <class F>
inline Vec3T<F> reflect_about_normal(const Vec3T<F>& l, const Vec3T<F>& n) {
  return F(2) * dot(l, n) * n - l;
}

// x^f for x in [0, 1], as the specular and spot exponents need it. Whole exponents up to 256
// (nearly every material and spot in practice) go by repeated squaring, within a few float ulps
// of pow; 0^0 = 1 as pow has it. f is the same in every lane, so the squaring steps are too.
// Any other exponent goes by fast_pow (phong/math/fast_pow.hpp): exp2 and log2 as polynomials,
// in lanes, the same bits for one point and on every target.
// f is a whole exponent that power() raises by repeated squaring: 0 to 256. Always inlined,
// as is_half_exponent_of_square: the SIMD kernels call them, and an out-of-line copy compiled
// for a kernel's instruction set must never be the one other files link to.
[[gnu::always_inline]] inline bool is_squaring_exponent(float f) {
  return f >= 0 && f <= 256 && f == float(int(f));
}

template <class F = float>
[[gnu::always_inline]] inline F power(std::type_identity_t<F> x, float f) {
  if (is_squaring_exponent(f)) {
    int e = int(f);
    if (e == 0) return F(1);
    // The lowest set bit's power starts the product (not 1 times it: one product less on the
    // chain, the same bits).
    F base = x;
    for (; !(e & 1); e >>= 1) base *= base;
    F result = base;
    for (e >>= 1; e; e >>= 1) {
      base *= base;
      if (e & 1) result *= base;
    }
    return result;
  }
  return fast_pow(x, f);
}

// An exponent that x^f = (x^2)^(f / 2) takes without a square root: every one but an odd
// squaring exponent (whose half is not whole, and would go by fast_pow instead).
[[gnu::always_inline]] inline bool is_half_exponent_of_square(float f) {
  return !is_squaring_exponent(f) || int(f) % 2 == 0;
}

// The spot factor SP of the notes from cos_phi = -l.s: 0 outside the cone, cos_phi^c inside.
// For a light that is not a spot it is 1 (the caller need not compute cos_phi for it).
template <class F = float>
[[gnu::always_inline]] inline F spot_factor_of_cosine(const Light& light,
                                                      std::type_identity_t<F> cos_phi,
                                                      ConeEdge edge) {
  if (light.type != LightType::spot || light.cos_cutoff <= -1) return F(1);
  MaskOf<F> inside =
      edge == ConeEdge::inclusive ? cos_phi >= F(light.cos_cutoff) : cos_phi > F(light.cos_cutoff);
  // pow(0, 0) = 1: a hard-edged cone at cutoff 90 is full brightness up to the edge. A cone
  // of at most 90 degrees holds no negative cosine (-0 stays -0 either way): no clamp.
  // Lanes all outside the cone skip the power (fast_pow's is several times the squarings').
  if (!any(inside)) return F(0);
  if (light.spot_falloff == SpotFalloff::blend) {
    // KHR_lights_punctual's recommended blend: (cos_phi - cos psi) / (cos_inner - cos psi),
    // clamped to [0, 1], squared. The scene reader and the glTF loader keep cos_inner above
    // cos psi, so the scale is finite.
    const float scale = 1 / (light.cos_inner - light.cos_cutoff);
    F t = (cos_phi - F(light.cos_cutoff)) * F(scale);
    t = select(t > F(1), F(1), select(t < F(0), F(0), t));
    return select(inside, t * t, F(0));
  }
  F base = light.cos_cutoff >= 0 ? cos_phi : select(cos_phi < F(0), F(0), cos_phi);
  F powered = power<F>(base, light.spot_exponent);
  return select(inside, powered, F(0));
}

// The spot factor SP for a unit l (from the point towards the light).
template <class F = float>
[[gnu::always_inline]] inline F spot_factor(const Light& light,
                                            const std::type_identity_t<Vec3T<F>>& l,
                                            ConeEdge edge) {
  return spot_factor_of_cosine<F>(light, -dot(l, broadcast<F>(light.direction)), edge);
}

// S = 1 / (kc + kl d + kq d^2), and with a range, times clamp(1 - (d / range)^4, 0, 1).
// Always inlined, as the spot factor: an out-of-line copy compiled for a kernel's instruction
// set must never be the one other files link to (cmake/simd_kernel_checks.cmake).
template <class F = float>
[[gnu::always_inline]] inline F distance_attenuation(const Attenuation& k,
                                                     std::type_identity_t<F> d) {
  F denominator = F(k.constant) + F(k.linear) * d + F(k.quadratic) * d * d;
  F S = F(1) / select(denominator < F(kMinAttenuationDenominator), F(kMinAttenuationDenominator),
                      denominator);
  if (k.range > 0) {
    const F ratio = d * F(1 / k.range);
    const F ratio_squared = ratio * ratio;
    const F window = F(1) - ratio_squared * ratio_squared;  // at most 1: no upper clamp
    S *= select(window < F(0), F(0), window);
  }
  return S;
}

// How much of a contribution to compute. `full` fills every field for the breakdown; `terms`
// skips what cannot change the ambient, diffuse and specular terms (h and the powers where the
// point is outside the cone or faces away from the light; in lanes: where every lane is), so
// rendering pays only for what it draws. Both give bit-identical terms: the skipped products
// are exact zeros.
enum class Detail { full, terms };

// Always inlined into the per-pixel loop: called out of line it returns the whole struct through
// memory (a third of a Phong frame's time), inlined only the used terms survive.
template <Detail kDetail = Detail::full, class F>
[[gnu::always_inline]] inline LightContributionT<F> light_contribution(
    const Light& light, const Vec3T<F>& x, const Vec3T<F>& n, const Vec3T<F>& v,
    const MaterialOf<F>& m, const LightingOptions& o) {
  LightContributionT<F> c;
  // l, l.n and -l.s (the spot's cosine): for a point or spot light, l = to_light / d, and the
  // two dot products are taken with to_light while d's square root and division run, then
  // scaled by 1 / d. The kernel's profile has it waiting on this chain (docs/performance.md):
  // dotting the unit l would add a product and two sums after the division.
  F cos_phi = 0;
  if (light.type == LightType::directional) {
    c.l = -broadcast<F>(light.direction);
    c.n_dot_l = dot(n, c.l);
  } else {
    const Vec3T<F> to_light = broadcast<F>(light.position) - x;
    const bool spot = light.type == LightType::spot && light.cos_cutoff > -1;
    const Vec3T<F> s = broadcast<F>(light.direction);
    const F n_dot_to_light = dot(n, to_light);
    const F to_light_dot_s = spot ? dot(to_light, s) : F(0);
    c.d = length(to_light);
    const MaskOf<F> apart = c.d > F(kCoincidentDistance);
    // A light at one of the points is rare: only then are the lanes' l chosen between
    // to_light / d and n (a test per light and group instead of selects and the dot products
    // n.n and n.s in every lane; the same bits). The lanes that take n divide by 1, not by 0.
    const bool all_apart = all(apart);
    const F inverse_d = F(1) / (all_apart ? c.d : select(apart, c.d, F(1)));
    c.l = to_light * inverse_d;
    c.n_dot_l = n_dot_to_light * inverse_d;
    if (spot) cos_phi = -(to_light_dot_s * inverse_d);
    if (!all_apart) {
      c.l = select(apart, c.l, n);
      c.n_dot_l = select(apart, c.n_dot_l, dot(n, n));
      if (spot) cos_phi = select(apart, cos_phi, -dot(n, s));
    }
    // Constant attenuation (OpenGL's default) is the same in every lane: no division per lane.
    const Attenuation& k = light.attenuation;
    c.S = k.linear == 0 && k.quadratic == 0 && k.range == 0 ? F(distance_attenuation(k, 0.0f))
                                                            : distance_attenuation<F>(k, c.d);
  }
  c.SP = spot_factor_of_cosine<F>(light, cos_phi, o.cone_edge);
  c.A = o.spot_on_ambient == SpotOnAmbient::yes ? c.SP : F(1);
  // A light with no ambient colour (OpenGL's default for every light) adds no ambient term: it
  // stays +0, with no products per lane (the products gave +0 too, but -0 for a material colour
  // of -0 or below: only a zero's sign can differ, and the scene reader refuses negative ones).
  if (!(light.ambient == Color{0, 0, 0}))
    c.ambient = (c.S * c.A) * (m.ambient * broadcast<F>(light.ambient));

  MaskOf<F> lit = c.n_dot_l > F(0);
  if constexpr (kDetail == Detail::terms) {
    lit = both(lit, c.SP != F(0));
    if (!any(lit)) return c;
  }
  c.diffuse = select(lit, (c.S * c.SP * c.n_dot_l) * (m.diffuse * broadcast<F>(light.diffuse)),
                     ColorOf<F>{});

  // The specular power (h.n)^f or (r.v)^f. For Blinn with any f but an odd whole one it is
  // taken from the squared cosine, ((l + v).n)^2 / |l + v|^2, raised to f / 2: no square root
  // and no normalised h on the kernel's longest chain.
  // With an exponent per lane both cosines are taken, and each lane picks as one exponent would
  // (blinn_power_per_lane).
  F squared_cosine = 0;
  const bool per_lane = exponent_per_lane(m);
  const bool from_square =
      o.specular == SpecularModel::blinn && (per_lane || is_half_exponent_of_square(m.shininess));
  if (o.specular == SpecularModel::blinn) {
    const Vec3T<F> sum = c.l + v;  // zero where l = -v: no half vector, h.n = 0
    const F sum_squared = dot(sum, sum), sum_dot_n = dot(sum, n);
    const MaskOf<F> towards = both(sum_squared > F(0), sum_dot_n > F(0));
    // The divisor is floored where the select drops the quotient anyway, so that nothing
    // divides by zero (the sanitizer build checks float division by zero).
    if (from_square)
      squared_cosine =
          select(towards, sum_dot_n * sum_dot_n / select(towards, sum_squared, F(1)), F(0));
    if (kDetail == Detail::full || !from_square || per_lane) {
      using std::sqrt;  // or a lane type's own
      const F length_of_sum = sqrt(sum_squared);
      c.specular_cosine = select(towards, sum_dot_n / select(towards, length_of_sum, F(1)), F(0));
    }
    if constexpr (kDetail == Detail::full) c.h_or_r = normalize_or_zero(sum);
  } else {
    c.h_or_r = reflect_about_normal(c.l, n);
    F cosine = dot(c.h_or_r, v);
    c.specular_cosine = select(F(0) < cosine, cosine, F(0));
  }
  c.rho_s_effective = m.specular;
  if (o.fresnel != Fresnel::none) {
    F cosine = o.fresnel == Fresnel::schlick ? c.n_dot_l : dot(n, v);
    cosine = select(cosine < F(0), F(0), select(F(1) < cosine, F(1), cosine));  // std::clamp
    F one_minus = F(1) - cosine;
    c.beta = one_minus * one_minus * one_minus * one_minus * one_minus;
    c.rho_s_effective = (F(1) - c.beta) * m.specular + splat<ColorOf<F>>(c.beta);
  }
  if (any(lit)) {
    F powered{};
    if constexpr (!kIsOneLane<F>) {
      if (per_lane)
        powered = o.specular == SpecularModel::blinn
                      ? blinn_power_per_lane(c.specular_cosine, squared_cosine, m.shininess_lanes)
                      : power_per_lane(c.specular_cosine, m.shininess_lanes);
    }
    if (!per_lane)
      powered = from_square ? power<F>(squared_cosine, m.shininess / 2)
                            : power<F>(c.specular_cosine, m.shininess);
    c.specular_power = select(lit, powered, F(0));
    c.specular = select(
        lit, (c.S * c.SP * c.specular_power) * (c.rho_s_effective * broadcast<F>(light.specular)),
        ColorOf<F>{});
  }
  return c;
}

// The normal and view vector the equation uses at a point, after two-sided flipping.
template <class F>
struct ShadingVectorsT {
  Vec3T<F> n, v;
  MaskOf<F> flipped;
};
using ShadingVectors = ShadingVectorsT<float>;

// position, normal (as `form` says), back: the point faces away (per lane); eye_position and
// towards_viewer as in Eye.
template <class F>
inline ShadingVectorsT<F> shading_vectors(const Vec3T<F>& position, const Vec3T<F>& normal,
                                          NormalForm form, MaskOf<F> back,
                                          const Vec3T<F>& eye_position,
                                          const Vec3T<F>& towards_viewer,
                                          const LightingOptions& o) {
  Vec3T<F> n = form == NormalForm::unit ? normal : normalize_or_zero(normal);
  MaskOf<F> flip = o.sides == Sides::two ? back : MaskOf<F>{};
  Vec3T<F> v =
      o.viewer == ViewerModel::local ? normalize_or_zero(eye_position - position) : towards_viewer;
  return {select(flip, -n, n), v, flip};
}

inline ShadingVectors shading_vectors(const SurfacePoint& p, const Eye& eye,
                                      const LightingOptions& o) {
  return shading_vectors<float>(p.position, p.normal, p.normal_form, p.facing == Facing::back,
                                eye.position, eye.towards_viewer, o);
}

template <class V>
inline V finish_color(const V& unclamped, const LightingOptions& o) {
  return o.clamp == ColorClamp::unit ? clamp01(unclamped) : unclamped;
}

// I = I_e + rho_a I_a_global + sum_i (ambient_i + diffuse_i + specular_i), unclamped.
// on_light(c) sees each light's contribution: a no-op for rendering, a recorder for explain.
template <Detail kDetail, class F, class OnLight>
ColorOf<F> sum_lighting(const ShadingVectorsT<F>& f, const Vec3T<F>& x, const MaterialOf<F>& m,
                        std::span<const Light> lights, const LightingOptions& o,
                        OnLight&& on_light) {
  ColorOf<F> sum = m.emissive + m.ambient * broadcast<F>(o.global_ambient);
  for (const Light& light : lights) {
    LightContributionT<F> c = light_contribution<kDetail, F>(light, x, f.n, f.v, m, o);
    sum += c.ambient + c.diffuse + c.specular;
    on_light(c);
  }
  return sum;
}

inline Color evaluate_lighting(const SurfacePoint& p, const Eye& eye, const Material& m,
                               std::span<const Light> lights, const LightingOptions& o) {
  ShadingVectors f = shading_vectors(p, eye, o);
  return finish_color(sum_lighting<Detail::terms, float>(f, p.position, m, lights, o,
                                                         [](const LightContribution&) {}),
                      o);
}

// The same evaluation, keeping every term for a student to check.
LightingBreakdown explain_lighting(const SurfacePoint& p, const Eye& eye, const Material& m,
                                   std::span<const Light> lights, const LightingOptions& o);

}  // namespace phong
