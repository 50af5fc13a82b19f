// The rasterizer's lane kernels for one instruction set (see lane_kernels.hpp). Compiled once
// per target with PHONG_SIMD_TARGET naming its namespace and PHONG_SIMD_LANES its width; the
// scalar target uses 4 lanes of the baseline SSE2. Built with -ffp-contract=off: each lane must
// round exactly as the scalar formulas in pipeline.hpp do.
//
// Everything here lives in the target's namespace and calls no inline function of a shared
// header: code compiled for AVX-512 must never become the copy that other files link to.
#include "lane_kernels.hpp"
#include "phong/math/lanes.hpp"
#include "pipeline.hpp"

#ifndef PHONG_SIMD_LANES
#define PHONG_SIMD_LANES 1
#endif

namespace phong::raster::PHONG_SIMD_TARGET {

namespace {

constexpr int kN = PHONG_SIMD_LANES < 4 ? 4 : PHONG_SIMD_LANES;
static_assert(kN <= kMaxLanes);

typedef std::int32_t Int32s __attribute__((vector_size(4 * kN)));
typedef std::uint32_t Uint32s __attribute__((vector_size(4 * kN)));
typedef std::int64_t Int64s __attribute__((vector_size(8 * kN)));
typedef float Floats __attribute__((vector_size(4 * kN)));
typedef double Doubles __attribute__((vector_size(8 * kN)));

template <class V>
V load(const void* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
void store(void* p, const V& v) {
  __builtin_memcpy(p, &v, sizeof v);
}

Int32s iota() {
  Int32s v;
  for (int j = 0; j < kN; ++j) v[j] = j;
  return v;
}

bool any_lane(Int32s mask) { return any(simd::PHONG_SIMD_TARGET::Mask<kN>{mask}); }

// The edge tests in lanes of `Edges` (32-bit when the triangle is small enough for every value
// to fit, 64-bit otherwise: TriangleSetup::narrow_edges), the depth in double as
// window_depth evaluates it, the depth test and the writes masked per lane.
template <class Edges, class Edge>
void cover_rows(const TriangleSetup& t, std::uint32_t id, int x0, int y0, int x1, int y1,
                const CoverageBuffer& buffer) {
  const LanePattern& pattern = *buffer.pattern;
  const Int32s lane_dx = load<Int32s>(pattern.dx.data()), lane_dy = load<Int32s>(pattern.dy.data());
  const Int32s lane_pixel = load<Int32s>(pattern.pixel.data());
  const Edges dx = __builtin_convertvector(lane_dx, Edges);
  const Edges dy = __builtin_convertvector(lane_dy, Edges);
  Edges lane_offset[3];
  Edge group_step[3], row_step[3], row[3];
  const std::int64_t X0 = std::int64_t(x0) * kSubpixel, Y0 = std::int64_t(y0) * kSubpixel;
  for (int i = 0; i < 3; ++i) {
    lane_offset[i] = Edge(t.a[i]) * dx + Edge(t.b[i]) * dy;
    group_step[i] = Edge(t.a[i] * kSubpixel * pattern.pixels);
    row_step[i] = Edge(t.b[i] * kSubpixel);
    row[i] = Edge(t.a[i] * X0 + t.b[i] * Y0 + t.c[i] + t.bias[i]);
  }
  const Doubles lane_x = __builtin_convertvector(lane_dx, Doubles);
  const Doubles lane_y = __builtin_convertvector(lane_dy, Doubles);
  const Uint32s triangle_id = Uint32s{} + id;
  const int samples = buffer.samples;
  for (int py = y0; py <= y1; ++py) {
    Edge e[3] = {row[0], row[1], row[2]};
    for (int i = 0; i < 3; ++i) row[i] += row_step[i];
    const Doubles depth_y = t.z_b * (double(std::int64_t(py) * kSubpixel) + lane_y);
    std::size_t base =
        (std::size_t(py - buffer.tile_y) * kTileSize + std::size_t(x0 - buffer.tile_x)) * samples;
    for (int px = x0; px <= x1; px += pattern.pixels, base += kN) {
      const Edges e0 = e[0] + lane_offset[0], e1 = e[1] + lane_offset[1], e2 = e[2] + lane_offset[2];
      for (int i = 0; i < 3; ++i) e[i] += group_step[i];
      Int32s inside = __builtin_convertvector((e0 | e1 | e2) >= 0, Int32s);
      inside &= lane_pixel <= (x1 - px);
      if (!any_lane(inside)) continue;
      const Doubles x = double(std::int64_t(px) * kSubpixel) + lane_x;
      const Floats z = __builtin_convertvector(t.z_a * x + depth_y + t.z_c, Floats);
      float* depth = buffer.depth + base;
      std::uint32_t* triangle = buffer.triangle + base;
      const Floats old_z = load<Floats>(depth);
      const Int32s nearer = inside & (z < old_z);
      store(depth, Floats((Int32s(z) & nearer) | (Int32s(old_z) & ~nearer)));
      const Uint32s old_id = load<Uint32s>(triangle);
      store(triangle, (triangle_id & Uint32s(nearer)) | (old_id & ~Uint32s(nearer)));
    }
  }
}

void cover(const TriangleSetup& t, std::uint32_t id, int x0, int y0, int x1, int y1,
           const CoverageBuffer& buffer) {
  if (t.narrow_edges)
    cover_rows<Int32s, std::int32_t>(t, id, x0, y0, x1, y1, buffer);
  else
    cover_rows<Int64s, std::int64_t>(t, id, x0, y0, x1, y1, buffer);
}

void evaluate_planes(const float* planes, const PlaneOutput* outputs, int output_count, int x,
                     int y, int count) {
  // As fragment_at: the offset from the planes' origin in float, each plane a dx + b dy + c.
  const float dy = float(y) + 0.5f - planes[1];
  auto plane_at = [&](int plane, const Floats& dx) {
    const float* p = planes + 2 + 3 * plane;
    return p[0] * dx + p[1] * dy + p[2];
  };
  const Int32s lane = iota();
  for (int j = 0; j < count; j += kN) {
    const Floats dx = __builtin_convertvector(lane + (x + j), Floats) + 0.5f - planes[0];
    const Floats w = 1.0f / plane_at(0, dx);
    for (int k = 0; k < output_count; ++k) {
      Floats value = plane_at(outputs[k].plane, dx);
      if (outputs[k].over_w) value *= w;
      store(outputs[k].values + j, value);
    }
  }
}

}  // namespace

extern const RasterLanes kRasterLanes;
const RasterLanes kRasterLanes{kN, cover, evaluate_planes};

}  // namespace phong::raster::PHONG_SIMD_TARGET
