// Which lighting kernel runs: the per-target builds of shade_points.cpp, chosen once by what the
// processor supports and PHONG_SIMD.
#include "phong/lighting/kernel.hpp"

#include <cstdlib>

#if PHONG_SIMD_DISPATCH
// PHONG_SIMD_EACH_TARGET and PHONG_SIMD_TARGET_NAMES, from cmake/warnings.cmake's list.
#include "phong_simd_targets.h"
#endif

namespace phong {

using ShadePointsFn = decltype(LightingKernel::shade_points);

// The per-target kernels (see src/lighting/CMakeLists.txt).
#define PHONG_DECLARE_KERNEL(target, ...)                                                 \
  namespace simd::target {                                                                \
  extern const int kLanes;                                                                \
  void shade_points(const PointArrays&, std::size_t, const Eye&, const Material&,         \
                    std::span<const Light>, const LightingOptions&, const ShadedArrays&); \
  }
#if PHONG_SIMD_DISPATCH
namespace {
// Whether `names` (space-separated) are kSimdTargets' names, in order.
constexpr bool are_the_target_names(std::string_view names) {
  for (const SimdTargetName& t : kSimdTargets) {
    std::size_t end = names.find(' ');
    if (names.substr(0, end) != t.name) return false;
    names = end == std::string_view::npos ? std::string_view() : names.substr(end + 1);
  }
  return names.empty();
}
}  // namespace
static_assert(are_the_target_names(PHONG_SIMD_TARGET_NAMES),
              "cmake/warnings.cmake's PHONG_SIMD_TARGETS and kernel.hpp's kSimdTargets name "
              "different targets");
PHONG_SIMD_EACH_TARGET(PHONG_DECLARE_KERNEL)
#else
PHONG_DECLARE_KERNEL(native)
#endif
#undef PHONG_DECLARE_KERNEL

const char* simd_target_name(SimdTarget target) {
  for (const SimdTargetName& t : kSimdTargets)
    if (t.target == target) return t.name.data();  // the names are literals: NUL-terminated
  return "automatic";
}

std::string simd_target_names(std::string_view separator) {
  std::string out;
  for (const SimdTargetName& t : kSimdTargets) {
    if (!out.empty()) out += separator;
    out += t.name;
  }
  return out;
}

std::vector<SimdTarget> supported_simd_targets() {
#if PHONG_SIMD_DISPATCH
  // GCC's checks include the operating system's support (XSAVE state) for AVX and AVX-512.
  __builtin_cpu_init();
  std::vector<SimdTarget> out;
#define PHONG_ADD_IF_RUNS(target, runs) \
  if (runs) out.push_back(*parse_simd_target(#target));
  PHONG_SIMD_EACH_TARGET(PHONG_ADD_IF_RUNS)
#undef PHONG_ADD_IF_RUNS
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
#define PHONG_KERNEL_ROW(target, ...) \
  {*parse_simd_target(#target), simd::target::kLanes, &simd::target::shade_points},
  static const LightingKernel kernels[] = {PHONG_SIMD_EACH_TARGET(PHONG_KERNEL_ROW)};
#undef PHONG_KERNEL_ROW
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
