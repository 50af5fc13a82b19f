// Which lane kernels the rasterizer runs: the build of lane_kernels.cpp for the lighting
// kernel's target, so that one PHONG_SIMD choice (or the processor) sets both.
#include "lane_kernels.hpp"

#include <cassert>

#if PHONG_SIMD_DISPATCH
// PHONG_SIMD_EACH_TARGET, from cmake/warnings.cmake's list (the lighting kernel's targets).
#include "phong_simd_targets.h"
#endif

namespace phong::raster {

#define PHONG_DECLARE_RASTER_LANES(target, ...) \
  namespace target {                            \
  extern const RasterLanes kRasterLanes;        \
  }
#if PHONG_SIMD_DISPATCH
PHONG_SIMD_EACH_TARGET(PHONG_DECLARE_RASTER_LANES)
#else
PHONG_DECLARE_RASTER_LANES(native)
#endif
#undef PHONG_DECLARE_RASTER_LANES

LanePattern lane_pattern(int lanes, const std::array<int, 2>* offsets, int samples) {
  LanePattern p{};
  p.pixels = samples <= lanes ? lanes / samples : 1;
  p.entries = p.pixels * samples;
  p.groups = (p.entries + lanes - 1) / lanes;
  assert(p.groups * lanes <= kMaxPatternEntries);
  for (int k = 0; k < p.groups * lanes; ++k) {
    const auto at = std::size_t(k);
    if (k >= p.entries) {
      p.pixel[at] = kNoPatternPixel;
      continue;
    }
    p.pixel[at] = k / samples;
    p.dx[at] = (k / samples) * 256 + offsets[k % samples][0];
    p.dy[at] = offsets[k % samples][1];
  }
  return p;
}

const RasterLanes& raster_lanes(SimdTarget target) {
#if PHONG_SIMD_DISPATCH
  // The build for the target's name; scalar's for any other (automatic).
#define PHONG_RASTER_LANES_OF(name, ...) \
  if (target == parse_simd_target(#name)) return name::kRasterLanes;
  PHONG_SIMD_EACH_TARGET(PHONG_RASTER_LANES_OF)
#undef PHONG_RASTER_LANES_OF
  return scalar::kRasterLanes;
#else
  (void)target;
  return native::kRasterLanes;
#endif
}

}  // namespace phong::raster
