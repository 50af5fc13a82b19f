// Which lighting kernel runs: the per-target builds of shade_points.cpp, chosen once by what the
// processor supports and PHONG_SIMD.
#include "phong/lighting/kernel.hpp"

#include <cstdlib>

namespace phong {

using ShadePointsFn = decltype(LightingKernel::shade_points);

// The per-target kernels (see src/lighting/CMakeLists.txt).
#define PHONG_DECLARE_KERNEL(target)                                                        \
  namespace simd::target {                                                                  \
  extern const int kLanes;                                                                  \
  void shade_points(const PointArrays&, std::size_t, const Eye&, const Material&,           \
                    std::span<const Light>, const LightingOptions&, const ShadedArrays&);   \
  }
#if PHONG_SIMD_DISPATCH
PHONG_DECLARE_KERNEL(scalar)
PHONG_DECLARE_KERNEL(sse4)
PHONG_DECLARE_KERNEL(avx2)
PHONG_DECLARE_KERNEL(avx512)
#else
PHONG_DECLARE_KERNEL(native)
#endif
#undef PHONG_DECLARE_KERNEL

const char* simd_target_name(SimdTarget target) {
  switch (target) {
    case SimdTarget::automatic: return "automatic";
    case SimdTarget::scalar: return "scalar";
    case SimdTarget::sse4: return "sse4";
    case SimdTarget::avx2: return "avx2";
    case SimdTarget::avx512: return "avx512";
  }
  return "unknown";
}

std::optional<SimdTarget> parse_simd_target(std::string_view name) {
  for (SimdTarget t : {SimdTarget::automatic, SimdTarget::scalar, SimdTarget::sse4,
                       SimdTarget::avx2, SimdTarget::avx512})
    if (name == simd_target_name(t)) return t;
  return std::nullopt;
}

std::vector<SimdTarget> supported_simd_targets() {
#if PHONG_SIMD_DISPATCH
  // GCC's checks include the operating system's support (XSAVE state) for AVX and AVX-512.
  __builtin_cpu_init();
  std::vector<SimdTarget> out{SimdTarget::scalar};
  if (__builtin_cpu_supports("sse4.2")) out.push_back(SimdTarget::sse4);
  if (__builtin_cpu_supports("avx2")) out.push_back(SimdTarget::avx2);
  // The AVX-512 target is x86-64-v4's set (byte and word lanes for the raster kernels' packing).
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
    out.push_back(SimdTarget::avx512);
  return out;
#else
  return {SimdTarget::automatic};  // the one target this build was compiled for
#endif
}

SimdTarget resolve_simd_target(SimdTarget requested) {
  static const std::vector<SimdTarget> supported = supported_simd_targets();
  static const SimdTarget from_environment = [] {
    const char* value = std::getenv("PHONG_SIMD");
    std::optional<SimdTarget> t = value ? parse_simd_target(value) : std::nullopt;
    return t ? *t : SimdTarget::automatic;
  }();
  if (requested == SimdTarget::automatic) requested = from_environment;
  for (SimdTarget t : supported)
    if (t == requested) return t;
  return supported.back();
}

const LightingKernel& lighting_kernel(SimdTarget target) {
#if PHONG_SIMD_DISPATCH
  static const LightingKernel kernels[] = {
      {SimdTarget::scalar, simd::scalar::kLanes, &simd::scalar::shade_points},
      {SimdTarget::sse4, simd::sse4::kLanes, &simd::sse4::shade_points},
      {SimdTarget::avx2, simd::avx2::kLanes, &simd::avx2::shade_points},
      {SimdTarget::avx512, simd::avx512::kLanes, &simd::avx512::shade_points},
  };
  SimdTarget resolved = resolve_simd_target(target);
  for (const LightingKernel& k : kernels)
    if (k.target == resolved) return k;
  return kernels[0];
#else
  (void)target;
  static const LightingKernel native{SimdTarget::automatic, simd::native::kLanes,
                                     &simd::native::shade_points};
  return native;
#endif
}

}  // namespace phong
