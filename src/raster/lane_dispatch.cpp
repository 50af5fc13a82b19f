// Which lane kernels the rasterizer runs: the build of lane_kernels.cpp for the lighting
// kernel's target, so that one PHONG_SIMD choice (or the processor) sets both.
#include "lane_kernels.hpp"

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
  for (int j = 0; j < lanes; ++j) {
    p.pixel[std::size_t(j)] = j / samples;
    p.dx[std::size_t(j)] = (j / samples) * 256 + offsets[j % samples][0];
    p.dy[std::size_t(j)] = offsets[j % samples][1];
  }
  p.pixels = lanes / samples;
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
