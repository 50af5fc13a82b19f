// The lighting kernel of one instruction set. This file is compiled once per target, with
// PHONG_SIMD_TARGET naming the target's namespace and PHONG_SIMD_LANES its width (1: scalar,
// the float instantiation of the same template). It holds no formula: it loads lanes, calls
// the lighting equation of evaluate.hpp over them and stores the results.
//
// Code compiled for AVX-512 must never become the copy that other files link to:
// what is defined here lives in the target's namespace, and the shared headers' templates are
// instantiated only over this target's lane types, so their names are this target's too. The
// shared helpers those templates call with plain types (is_squaring_exponent, std::span's
// iterators, ...) would be copies with no such name: they are inlined, the kernel objects being
// optimised in every build (cmake/simd_kernel_checks.cmake), and the test simd_kernel_symbols
// fails on any that is not. This file calls none itself (no std::min: a copy of its own).

#include "phong/lighting/kernel.hpp"

#ifndef PHONG_SIMD_LANES
#define PHONG_SIMD_LANES 1
#endif

namespace phong::simd::PHONG_SIMD_TARGET {

namespace {

constexpr int kN = PHONG_SIMD_LANES;
#if defined(__AVX512F__)
constexpr bool kHasAvx512 = true;
#else
constexpr bool kHasAvx512 = false;
#endif
#if defined(__AVX2__)
constexpr bool kHasAvx2 = true;
#else
constexpr bool kHasAvx2 = false;
#endif
// A pair of registers side by side (lanes.hpp): 8 lanes on SSE4, 16 on AVX2, 32 on AVX-512.
// The kernel waits on the latency of its chains (square root, divisions, squarings), so a
// second group's independent chains fill the wait: on AVX-512, 1.89 to 2.01 ns per pixel-light
// with one register of 16, 1.21 to 1.44 with a pair (docs/performance.md, session 14).
template <int N>
using LanesOf = std::conditional_t<
    N == 8 && !kHasAvx2, LanePair<Lanes<4>>,
    std::conditional_t<N == 16 && !kHasAvx512, LanePair<Lanes<8>>,
                       std::conditional_t<N == 32, LanePair<Lanes<16>>, Lanes<N>>>>;
using F = std::conditional_t<kN == 1, float, LanesOf<kN == 1 ? 4 : kN>>;

// A call's last group, when it fills no more than one register of a pair, is shaded with that
// one (Half), not with a pair of which one half is padding.
template <class L>
struct HalfOf {
  using type = L;
};
template <class L>
struct HalfOf<LanePair<L>> {
  using type = L;
};
using Half = typename HalfOf<F>::type;

// std::min, of this target's own (std::min<std::size_t> would be a copy of a shared header's).
template <class T>
constexpr inline const T& lowest(const T& a, const T& b) {
  if (b < a) return b;
  return a;
}

template <class L>
constexpr int lane_count() {
  if constexpr (kIsOneLane<L>)
    return 1;
  else
    return L::kCount;
}

template <class L>
inline L load(const float* p) {
  if constexpr (kIsOneLane<L>)
    return *p;
  else
    return L::load(p);
}

[[maybe_unused]] inline void store(float v, float* p) { *p = v; }
template <class L>
inline void store(const L& v, float* p) {
  v.store(p);
}

template <class L>
inline MaterialOf<L> uniform_material(const Material& m) {
  if constexpr (kIsOneLane<L>)
    return m;
  else
    return broadcast<L>(m);
}

template <class L, class V = Vec3T<L>>
inline V load3(const float* const (&arrays)[3], std::size_t i) {
  return {load<L>(arrays[0] + i), load<L>(arrays[1] + i), load<L>(arrays[2] + i)};
}
template <class L>
inline void store3(const ColorOf<L>& c, float* const (&arrays)[3], std::size_t i) {
  for (int k = 0; k < 3; ++k) store(c[std::size_t(k)], arrays[k] + i);
}

// The lanes of L from index i on. with_colors: a copy of the uniform material, whose rho_a and
// rho_d the points' vertex colours replace here when they have them.
template <class L, bool kTerms>
[[gnu::always_inline]] inline void shade_lanes(const PointArrays& in, std::size_t i, const Eye& eye,
                                               const MaterialOf<L>& uniform,
                                               MaterialOf<L>& with_colors,
                                               std::span<const Light> lights,
                                               const LightingOptions& o, const ShadedArrays& out) {
  if (in.color[0]) with_colors.ambient = with_colors.diffuse = load3<L, ColorOf<L>>(in.color, i);
  if (in.ambient[0]) with_colors.ambient = load3<L, ColorOf<L>>(in.ambient, i);
  if (in.diffuse[0]) with_colors.diffuse = load3<L, ColorOf<L>>(in.diffuse, i);
  if (in.specular[0]) with_colors.specular = load3<L, ColorOf<L>>(in.specular, i);
  if (in.emissive[0]) with_colors.emissive = load3<L, ColorOf<L>>(in.emissive, i);
  if constexpr (!kIsOneLane<L>) {
    if (in.shininess) {
      with_colors.shininess_lanes = load<L>(in.shininess + i);
      with_colors.shininess_varies = true;
    }
  } else {
    if (in.shininess) with_colors.shininess = *(in.shininess + i);
  }
  const bool per_point = in.color[0] || in.ambient[0] || in.diffuse[0] || in.specular[0] ||
                         in.emissive[0] || in.shininess;
  const MaterialOf<L>& m = per_point ? with_colors : uniform;
  Vec3T<L> x = load3<L>(in.position, i);
  MaskOf<L> back = in.back ? load<L>(in.back + i) > L(0.5f) : MaskOf<L>{};
  Vec3T<L> eye_position =
      in.eye_position[0] ? load3<L>(in.eye_position, i) : broadcast<L>(eye.position);
  Vec3T<L> towards =
      in.towards_viewer[0] ? load3<L>(in.towards_viewer, i) : broadcast<L>(eye.towards_viewer);
  ShadingVectorsT<L> vectors =
      shading_vectors<L>(x, load3<L>(in.normal, i), in.normal_form, back, eye_position, towards, o);
  ColorOf<L> sum;
  if constexpr (kTerms) {
    ColorOf<L> ambient = m.ambient * broadcast<L>(o.global_ambient), diffuse{}, specular{};
    sum = sum_lighting<Detail::terms, L>(vectors, x, m, lights, o,
                                         [&](const LightContributionT<L>& c) {
                                           ambient += c.ambient;
                                           diffuse += c.diffuse;
                                           specular += c.specular;
                                         });
    store3<L>(m.emissive, out.terms[0], i);
    store3<L>(ambient, out.terms[1], i);
    store3<L>(diffuse, out.terms[2], i);
    store3<L>(specular, out.terms[3], i);
  } else {
    sum = sum_lighting<Detail::terms, L>(vectors, x, m, lights, o,
                                         [](const LightContributionT<L>&) {});
  }
  store3<L>(finish_color(sum, o), out.color, i);
}

// The last `rest` points from index i on, fewer than L's lanes: through arrays of a full group
// of L, the unused lanes copies of the last point (so they compute nothing unusual), of which
// only the used ones are written back.
template <class L, bool kTerms>
void shade_padded(const PointArrays& in, std::size_t i, std::size_t rest, const Eye& eye,
                  const MaterialOf<L>& m, MaterialOf<L>& with_colors, std::span<const Light> lights,
                  const LightingOptions& o, const ShadedArrays& out) {
  constexpr int kLanesOfL = lane_count<L>();
  float inputs[29][kLanesOfL], outputs[15][kLanesOfL] = {};
  int next_input = 0;
  auto pad = [&](const float* source) -> const float* {
    if (!source) return nullptr;
    float* lanes = inputs[next_input++];
    for (std::size_t k = 0; k < std::size_t(kLanesOfL); ++k)
      lanes[k] = source[i + lowest(k, rest - 1)];
    return lanes;
  };
  PointArrays tail;
  tail.normal_form = in.normal_form;
  for (int k = 0; k < 3; ++k) {
    tail.position[k] = pad(in.position[k]);
    tail.normal[k] = pad(in.normal[k]);
    tail.eye_position[k] = pad(in.eye_position[k]);
    tail.towards_viewer[k] = pad(in.towards_viewer[k]);
    tail.color[k] = pad(in.color[k]);
    tail.ambient[k] = pad(in.ambient[k]);
    tail.diffuse[k] = pad(in.diffuse[k]);
    tail.specular[k] = pad(in.specular[k]);
    tail.emissive[k] = pad(in.emissive[k]);
  }
  tail.back = pad(in.back);
  tail.shininess = pad(in.shininess);
  float* tail_terms[4][3];
  ShadedArrays tail_out;
  for (int k = 0; k < 3; ++k) tail_out.color[k] = outputs[k];
  if (out.terms) {
    for (int t = 0; t < 4; ++t)
      for (int k = 0; k < 3; ++k) tail_terms[t][k] = outputs[3 + 3 * t + k];
    tail_out.terms = tail_terms;
  }
  shade_lanes<L, kTerms>(tail, 0, eye, m, with_colors, lights, o, tail_out);
  for (std::size_t k = 0; k < rest; ++k) {
    for (int c = 0; c < 3; ++c) out.color[c][i + k] = outputs[c][k];
    if (out.terms)
      for (int t = 0; t < 4; ++t)
        for (int c = 0; c < 3; ++c) out.terms[t][c][i + k] = outputs[3 + 3 * t + c][k];
  }
}

template <bool kTerms>
void shade_all(const PointArrays& in, std::size_t count, const Eye& eye, const Material& material,
               std::span<const Light> lights, const LightingOptions& o, const ShadedArrays& out) {
  const MaterialOf<F> m = uniform_material<F>(material);
  // Made once per call, not per group: a local in shade_lanes was constructed for every group,
  // 768 bytes at 16 lanes, colours or not.
  MaterialOf<F> with_colors = m;
  std::size_t i = 0;
  for (; i + kN <= count; i += kN)
    shade_lanes<F, kTerms>(in, i, eye, m, with_colors, lights, o, out);
  if (i == count) return;
  // A pair's two halves run side by side, each waiting on its chains less than one group alone
  // (docs/performance.md): an end of more than half the lanes is one padded pair, a shorter one a
  // padded half, which does half the work.
  const std::size_t rest = count - i;
  if (rest > std::size_t(lane_count<Half>())) {
    shade_padded<F, kTerms>(in, i, rest, eye, m, with_colors, lights, o, out);
    return;
  }
  const MaterialOf<Half> half_m = uniform_material<Half>(material);
  MaterialOf<Half> half_with_colors = half_m;
  shade_padded<Half, kTerms>(in, i, rest, eye, half_m, half_with_colors, lights, o, out);
}

}  // namespace

extern const int kLanes = kN;

void shade_points(const PointArrays& in, std::size_t count, const Eye& eye, const Material& m,
                  std::span<const Light> lights, const LightingOptions& o,
                  const ShadedArrays& out) {
  if (out.terms)
    shade_all<true>(in, count, eye, m, lights, o, out);
  else
    shade_all<false>(in, count, eye, m, lights, o, out);
}

}  // namespace phong::simd::PHONG_SIMD_TARGET
