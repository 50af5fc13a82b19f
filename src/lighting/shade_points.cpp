// The lighting kernel of one instruction set. This file is compiled once per target, with
// PHONG_SIMD_TARGET naming the target's namespace and PHONG_SIMD_LANES its width (1: scalar,
// the float instantiation of the same template). It holds no formula: it loads lanes, calls
// the lighting equation of evaluate.hpp over them and stores the results.
#include "phong/lighting/kernel.hpp"

#include <algorithm>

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
// 16 lanes on a target without 16-lane registers: two groups of 8 side by side (lanes.hpp).
template <int N>
using LanesOf = std::conditional_t<N == 16 && !kHasAvx512, LanePair<Lanes<8>>, Lanes<N>>;
using F = std::conditional_t<kN == 1, float, LanesOf<kN == 1 ? 4 : kN>>;

[[maybe_unused]] inline float load_lanes(const float* p, float*) { return *p; }
template <class L>
inline L load_lanes(const float* p, L*) { return L::load(p); }
inline F load(const float* p) { return load_lanes(p, static_cast<F*>(nullptr)); }

[[maybe_unused]] inline void store(float v, float* p) { *p = v; }
template <class L>
inline void store(const L& v, float* p) { v.store(p); }

[[maybe_unused]] inline Material uniform_material(const Material& m, float*) { return m; }
template <class L>
inline MaterialLanes<L> uniform_material(const Material& m, L*) { return broadcast<L>(m); }

template <class V = Vec3T<F>>
inline V load3(const float* const (&arrays)[3], std::size_t i) {
  return {load(arrays[0] + i), load(arrays[1] + i), load(arrays[2] + i)};
}
inline void store3(const ColorOf<F>& c, float* const (&arrays)[3], std::size_t i) {
  for (int k = 0; k < 3; ++k) store(c[std::size_t(k)], arrays[k] + i);
}

// The kN points from index i on. with_colors: a copy of the uniform material, whose rho_a and
// rho_d the points' vertex colours replace here when they have them.
template <bool kTerms>
[[gnu::always_inline]] inline void shade_lanes(const PointArrays& in, std::size_t i,
                                               const Eye& eye, const MaterialOf<F>& uniform,
                                               MaterialOf<F>& with_colors,
                                               std::span<const Light> lights,
                                               const LightingOptions& o, const ShadedArrays& out) {
  if (in.color[0]) with_colors.ambient = with_colors.diffuse = load3<ColorOf<F>>(in.color, i);
  const MaterialOf<F>& m = in.color[0] ? with_colors : uniform;
  Vec3T<F> x = load3(in.position, i);
  MaskOf<F> back = in.back ? load(in.back + i) > F(0.5f) : MaskOf<F>{};
  Vec3T<F> eye_position = in.eye_position[0] ? load3(in.eye_position, i)
                                             : broadcast<F>(eye.position);
  Vec3T<F> towards = in.towards_viewer[0] ? load3(in.towards_viewer, i)
                                          : broadcast<F>(eye.towards_viewer);
  Vec3T<F> normal = load3(in.normal, i);
  if (in.normal_form == NormalForm::interpolated) normal = normalize_or_zero(normal);
  ShadingFrameT<F> frame = shading_frame<F>(x, normal, back, eye_position, towards, o);
  ColorOf<F> sum;
  if constexpr (kTerms) {
    ColorOf<F> ambient = m.ambient * broadcast<F>(o.global_ambient), diffuse{}, specular{};
    sum = sum_lighting<Detail::terms, F>(frame, x, m, lights, o,
                                         [&](const LightContributionT<F>& c) {
                                           ambient += c.ambient;
                                           diffuse += c.diffuse;
                                           specular += c.specular;
                                         });
    store3(m.emissive, out.terms[0], i);
    store3(ambient, out.terms[1], i);
    store3(diffuse, out.terms[2], i);
    store3(specular, out.terms[3], i);
  } else {
    sum = sum_lighting<Detail::terms, F>(frame, x, m, lights, o,
                                         [](const LightContributionT<F>&) {});
  }
  store3(finish_color(sum, o), out.color, i);
}

template <bool kTerms>
void shade_all(const PointArrays& in, std::size_t count, const Eye& eye, const Material& material,
               std::span<const Light> lights, const LightingOptions& o, const ShadedArrays& out) {
  const MaterialOf<F> m = uniform_material(material, static_cast<F*>(nullptr));
  // Made once per call, not per group: a local in shade_lanes was constructed for every group,
  // 768 bytes at 16 lanes, colours or not.
  MaterialOf<F> with_colors = m;
  std::size_t i = 0;
  for (; i + kN <= count; i += kN) shade_lanes<kTerms>(in, i, eye, m, with_colors, lights, o, out);
  if (i == count) return;
  // The last, partial group: through arrays of kN values, the unused lanes copies of the last
  // point (so they compute nothing unusual), of which only the used ones are written back.
  const std::size_t rest = count - i;
  float inputs[16][kN], outputs[15][kN] = {};
  int next_input = 0;
  auto pad = [&](const float* source) -> const float* {
    if (!source) return nullptr;
    float* lanes = inputs[next_input++];
    for (std::size_t k = 0; k < std::size_t(kN); ++k) lanes[k] = source[i + std::min(k, rest - 1)];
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
  }
  tail.back = pad(in.back);
  float* tail_terms[4][3];
  ShadedArrays tail_out;
  for (int k = 0; k < 3; ++k) tail_out.color[k] = outputs[k];
  if (out.terms) {
    for (int t = 0; t < 4; ++t)
      for (int k = 0; k < 3; ++k) tail_terms[t][k] = outputs[3 + 3 * t + k];
    tail_out.terms = tail_terms;
  }
  shade_lanes<kTerms>(tail, 0, eye, m, with_colors, lights, o, tail_out);
  for (std::size_t k = 0; k < rest; ++k) {
    for (int c = 0; c < 3; ++c) out.color[c][i + k] = outputs[c][k];
    if (out.terms)
      for (int t = 0; t < 4; ++t)
        for (int c = 0; c < 3; ++c) out.terms[t][c][i + k] = outputs[3 + 3 * t + c][k];
  }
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
