// Which lane kernels the rasterizer runs: the build of lane_kernels.cpp for the lighting
// kernel's target, so that one PHONG_SIMD choice (or the processor) sets both.
#include "lane_kernels.hpp"

namespace phong::raster {

#define PHONG_DECLARE_RASTER_LANES(target) \
  namespace target {                       \
  extern const RasterLanes kRasterLanes;   \
  }
#if PHONG_SIMD_DISPATCH
PHONG_DECLARE_RASTER_LANES(scalar)
PHONG_DECLARE_RASTER_LANES(sse4)
PHONG_DECLARE_RASTER_LANES(avx2)
PHONG_DECLARE_RASTER_LANES(avx512)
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
  switch (target) {
    case SimdTarget::sse4: return sse4::kRasterLanes;
    case SimdTarget::avx2: return avx2::kRasterLanes;
    case SimdTarget::avx512: return avx512::kRasterLanes;
    default: return scalar::kRasterLanes;
  }
#else
  (void)target;
  return native::kRasterLanes;
#endif
}

}  // namespace phong::raster
