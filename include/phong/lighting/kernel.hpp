// The lighting equation for many points at once, in SIMD lanes: the kernel behind the
// renderer's Phong pixels and Gouraud vertices and behind evaluate_lighting_batch. One kernel
// per instruction set (scalar, SSE4, AVX2, AVX-512), chosen at run time by what the processor
// runs, or forced with PHONG_SIMD=scalar|sse4|avx2|avx512. Every target computes the same
// IEEE operations as evaluate_lighting, so all give the same bits.
#pragma once

#include "phong/lighting/evaluate.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace phong {

enum class SimdTarget { automatic, scalar, sse4, avx2, avx512 };

const char* simd_target_name(SimdTarget target);
std::optional<SimdTarget> parse_simd_target(std::string_view name);  // "scalar", "avx2", ...

// The targets this processor runs, from scalar to the widest.
std::vector<SimdTarget> supported_simd_targets();

// automatic: PHONG_SIMD if it is set (and names a target this processor runs), else the widest
// supported; a forced target the processor cannot run falls back to the widest supported.
SimdTarget resolve_simd_target(SimdTarget requested);

// Points as structure of arrays, `count` values per array. Optional arrays are null when every
// point shares the value: back (1 for a back-facing point, else 0; null: all front), eye_position
// and towards_viewer (null: the Eye given to the kernel), color (per-point colour replacing the
// material's ambient and diffuse, as VertexColors::ambient_and_diffuse; null: the material's).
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
                       const Material& m, std::span<const Light> lights,
                       const LightingOptions& o, const ShadedArrays& out);
};

// The kernel of a target (resolved first: automatic, or one this processor cannot run, gives
// the one resolve_simd_target picks).
const LightingKernel& lighting_kernel(SimdTarget target = SimdTarget::automatic);

}  // namespace phong
