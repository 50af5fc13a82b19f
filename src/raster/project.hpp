// The vertex stage's formulas: a world position into clip space, its outcode against the view
// volume, and where it lands on screen, snapped to the sub-pixel grid. Written once over lane
// types (stage_lanes.hpp) for the lane kernels' project_vertices and for the corners of the
// triangles that are clipped (bin.cpp, setup.cpp, clip.cpp), so both give the same bits.
#pragma once

#include "phong/math/mat.hpp"
#include "stage_lanes.hpp"
#include "subpixel.hpp"

namespace phong::raster::PHONG_SIMD_TARGET {

// m (16 floats, column-major, as Mat4) times (x, y, z, 1): each row's products summed left to
// right, as Mat4 * Vec4 sums its columns.
template <class F>
inline void clip_position(const float* m, const F& x, const F& y, const F& z, F (&clip)[4]) {
  for (int r = 0; r < 4; ++r)
    clip[r] = ((m[r] * x + m[4 + r] * y) + m[8 + r] * z) + m[12 + r] * 1.0f;
}

inline Vec4 clip_position(const Mat4& clip_from_world, const Vec3& p) {
  float c[4];
  clip_position(&clip_from_world.columns[0].x, p.x, p.y, p.z, c);
  return {c[0], c[1], c[2], c[3]};
}

// Bit k set: outside clip plane k, whose signed distances (inside >= 0) are w + x, w - x,
// w + y, w - y, w + z, w - z. A triangle whose corners all have 0 needs no clipping.
// (A comparison is a bool for one lane and -1 or 0 per lane otherwise; ?: picks the bit in both.)
template <class F>
inline auto outcode_of(const F (&c)[4]) {
  return (c[3] + c[0] < 0.0f ? 1 : 0) | (c[3] - c[0] < 0.0f ? 2 : 0) |
         (c[3] + c[1] < 0.0f ? 4 : 0) | (c[3] - c[1] < 0.0f ? 8 : 0) |
         (c[3] + c[2] < 0.0f ? 16 : 0) | (c[3] - c[2] < 0.0f ? 32 : 0);
}

// Where a clip position inside the view volume lands in a width x height viewport: 1/w, x and
// y in pixels (image y down) and the window depth in [0, 1], in double from the float 1/w.
template <class F, class D>
inline void window_position(const F (&c)[4], double width, double height, F& inv_w, D& x, D& y,
                            D& z) {
  inv_w = 1.0f / c[3];
  const D wide_inv_w = convert<D>(inv_w);
  x = (convert<D>(c[0]) * wide_inv_w + 1.0) * 0.5 * width;
  y = (1.0 - convert<D>(c[1]) * wide_inv_w) * 0.5 * height;
  z = (convert<D>(c[2]) * wide_inv_w + 1.0) * 0.5;
}

// A position in pixels to the nearest multiple of 1/256 pixel, halves away from zero, as an
// integer count of them (I64: int64 or int64 lanes).
template <class I64, class D>
inline I64 round_to_subpixel(const D& pixels) {
  const D scaled = pixels * double(kSubpixel);
  const I64 magnitude = convert<I64>((scaled < 0.0 ? -scaled : scaled) + 0.5);
  return scaled < 0.0 ? -magnitude : magnitude;
}

}  // namespace phong::raster::PHONG_SIMD_TARGET
