// The lighting equation for many points at once, in SIMD lanes: the kernel behind the
// renderer's Phong pixels and Gouraud vertices and behind evaluate_lighting_batch. One kernel
// per instruction set (kSimdTargets below), chosen at run time by what the processor runs, or
// forced with PHONG_SIMD=<a target's name>. Every target computes the same IEEE operations as
// evaluate_lighting, so all give the same bits.
#pragma once

#include "phong/lighting/evaluate.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

enum class SimdTarget { automatic, scalar, sse4, avx2, avx512 };

// The targets of a dispatching build, narrowest first, by the names PHONG_SIMD takes: the one
// list. Names, parsing and help texts derive from it; cmake/warnings.cmake's PHONG_SIMD_TARGETS
// (the compiler flags of each build, whose namespace is the name) must list the same names in
// the same order, which kernel.cpp checks when it compiles.
struct SimdTargetName {
  SimdTarget target;
  std::string_view name;
};
inline constexpr std::array<SimdTargetName, 4> kSimdTargets{{{SimdTarget::scalar, "scalar"},
                                                             {SimdTarget::sse4, "sse4"},
                                                             {SimdTarget::avx2, "avx2"},
                                                             {SimdTarget::avx512, "avx512"}}};
static_assert(
    [] {
      for (std::size_t i = 0; i < kSimdTargets.size(); ++i)
        if (kSimdTargets[i].target != SimdTarget(i + 1)) return false;
      return true;
    }(),
    "kSimdTargets lists the SimdTargets after automatic, in the enum's order");

// kSimdTargets' names, or "automatic".
const char* simd_target_name(SimdTarget target);
// "automatic", or a name of kSimdTargets ("scalar", "avx2", ...).
constexpr std::optional<SimdTarget> parse_simd_target(std::string_view name) {
  if (name == "automatic") return SimdTarget::automatic;
  for (const SimdTargetName& t : kSimdTargets)
    if (t.name == name) return t.target;
  return std::nullopt;
}
// kSimdTargets' names joined, e.g. "scalar|sse4|avx2|avx512" (for help texts).
std::string simd_target_names(std::string_view separator = "|");

// The targets this processor runs, from scalar to the widest.
std::vector<SimdTarget> supported_simd_targets();

// automatic: PHONG_SIMD if it is set (and names a target this processor runs), else the widest
// supported; a forced target the processor cannot run falls back to the widest supported.
SimdTarget resolve_simd_target(SimdTarget requested);

// Points as structure of arrays, `count` values per array. Optional arrays are null when every
// point shares the value: back (1 for a back-facing point, else 0; null: all front), eye_position
// and towards_viewer (null: the Eye given to the kernel), color (per-point colour replacing the
// material's ambient and diffuse, as VertexColors::ambient_and_diffuse; null: the material's),
// ambient, diffuse, specular, emissive (per-point rho_a, rho_d, rho_s, I_e: a textured
// material's; ambient and diffuse each replace color's), shininess (a per-point exponent f, as
// a shininess or metallic-roughness map makes: each point gets the bits the scalar equation
// gives it with that exponent).
// normal_form as in SurfacePoint: the renderer's interpolated normals are normalised once,
// either as they are interpolated (NormalForm::unit) or by the kernel, in lanes (as_given).

struct PointArrays {
  const float* position[3] = {};
  const float* normal[3] = {};
  NormalForm normal_form = NormalForm::as_given;
  const float* back = nullptr;
  const float* eye_position[3] = {};
  const float* towards_viewer[3] = {};
  const float* color[3] = {};
  const float* ambient[3] = {};
  const float* diffuse[3] = {};
  const float* specular[3] = {};
  const float* emissive[3] = {};
  const float* shininess = nullptr;
};

// The results: color clamped per the options; terms (emissive, ambient, diffuse, specular,
// each as r, g, b arrays, unclamped) only when not null.
struct ShadedArrays {
  float* color[3] = {};
  float* (*terms)[3] = nullptr;  // terms[4][3], or null
};

struct LightingKernel {
  SimdTarget target;
  int lanes;
  void (*shade_points)(const PointArrays& points, std::size_t count, const Eye& eye,
                       const Material& m, std::span<const Light> lights, const LightingOptions& o,
                       const ShadedArrays& out);
};

// The kernel of a target (resolved first: automatic, or one this processor cannot run, gives
// the one resolve_simd_target picks).
const LightingKernel& lighting_kernel(SimdTarget target = SimdTarget::automatic);

}  // namespace phong
