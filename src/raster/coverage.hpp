// Coverage and depth of a sample: a triangle's edge functions under the fill rule, its window
// depth and the depth test (GL_LESS, ties as CoverageBuffer::submission says). Written once
// over lane types (stage_lanes.hpp) for the lane kernels' coverage, the coverage of sample
// counts the lanes do not take, the pixel probe and setup's tile fitting, so all agree bit for
// bit.
#pragma once

#include "lane_kernels.hpp"
#include "pipeline.hpp"
#include "stage_lanes.hpp"

namespace phong::raster::PHONG_SIMD_TARGET {

// Edge i of t at (X, Y), in 1/256 pixel, with its fill-rule bias: the sample is inside the
// edge where this is >= 0. Exact integers (TriangleSetup's bit budget).
inline std::int64_t edge_at(const TriangleSetup& t, std::size_t i, std::int64_t X, std::int64_t Y) {
  return t.a[i] * X + t.b[i] * Y + t.c[i] + t.bias[i];
}

// A sample's coordinate in 1/256 pixel: its pixel's and its offset in the pixel (one axis).
inline std::int64_t sample_at(int pixel, int offset) {
  return std::int64_t(pixel) * kSubpixel + offset;
}

// Whether the sample at (X, Y), in 1/256 pixel, is inside t under the fill rule.
inline bool covers(const TriangleSetup& t, std::int64_t X, std::int64_t Y) {
  return (edge_at(t, 0, X, Y) | edge_at(t, 1, X, Y) | edge_at(t, 2, X, Y)) >= 0;
}

// The window depth of samples at X (1/256 pixel, as doubles: exact integers) on a row whose
// depth_row_term is b_y: (z_a X + z_b Y) + z_c in double, rounded to float (F), evaluated
// directly, never stepped, so that every path rounds it the same way. (b_y is an output
// parameter: a function returning 4 doubles would change the ABI of an SSE build.)
template <class D>
inline void depth_row_term(const TriangleSetup& t, const D& Y, D& b_y) {
  b_y = t.z_b * Y;
}
template <class F, class D>
inline F window_depth_at(const TriangleSetup& t, const D& X, const D& b_y) {
  return convert<F>(t.z_a * X + b_y + t.z_c);
}
inline float window_depth(const TriangleSetup& t, std::int64_t X, std::int64_t Y) {
  double b_y;
  depth_row_term(t, double(Y), b_y);
  return window_depth_at<float>(t, double(X), b_y);
}

// The depth test of a sample at depth z over old_z: GL_LESS; where the buffer keeps the mesh's
// number of each sample's triangle (own, over old_owner), a tie also goes to the triangle first
// in the mesh, so drawing in any order gives what drawing in the mesh's order gives. A tie with
// the clear depth is never won: no triangle was drawn there.
template <class F>
inline auto depth_is_less(const F& z, const F& old_z) {
  return z < old_z;
}
template <class F, class U>
inline auto wins_depth_tie(const F& z, const F& old_z, const U& own, const U& old_owner) {
  return (z == old_z) & (z < kClearDepth) & (own < old_owner);
}

}  // namespace phong::raster::PHONG_SIMD_TARGET

namespace phong::raster {

using PHONG_SIMD_TARGET::covers;
using PHONG_SIMD_TARGET::edge_at;
using PHONG_SIMD_TARGET::sample_at;
using PHONG_SIMD_TARGET::window_depth;

// Whether t covers none of the samples in its box (offsets: the frame's pattern), for a box of
// at most 16 samples (2 x 2 pixels at 4 samples, one pixel at 16; false for a larger box, which
// is not looked at). Many of a dense mesh's sub-pixel triangles fall between samples: setup
// drops them, where keeping them cost their record and planes (about 250 bytes each) and a
// pass of the coverage kernel that writes nothing. The bound keeps the test cheap: a sliver
// that covers nothing is tested at every sample of its box.
inline constexpr int kMostSamplesTestedAtSetup = 16;
inline bool covers_no_sample(const TriangleSetup& t,
                             const std::vector<std::array<int, 2>>& offsets) {
  const std::int64_t pixels = std::int64_t(t.max_x - t.min_x + 1) * (t.max_y - t.min_y + 1);
  if (pixels * std::int64_t(offsets.size()) > kMostSamplesTestedAtSetup) return false;
  for (int py = t.min_y; py <= t.max_y; ++py)
    for (int px = t.min_x; px <= t.max_x; ++px)
      for (const auto& [ox, oy] : offsets)
        if (covers(t, sample_at(px, ox), sample_at(py, oy))) return false;
  return true;
}

// The alpha test of an alpha-tested material's triangle (AlphaMode::mask): its fragment passes at
// a pixel where surface_alpha at the pixel centre is at least the cutoff. One test a pixel for
// all the samples it covers there, as OpenGL tests a multisampled fragment once.
struct AlphaTest {
  const DrawContext& frame;
  const SurfaceMaterial& material;
  const float* planes;
  bool passes(int px, int py) const;
};

// Coverage and depth (GL_LESS) of triangle t, drawn as `index`, over pixels [x0, x1] x [y0, y1]
// of the buffer's tile, one sample at a time with the formulas above: for alpha-tested triangles
// (`test`: pixels that fail it are left as they were), whose test samples a texture per pixel;
// every other triangle is drawn by the lane kernels (RasterLanes::cover), with the same bits.
void cover_by_sample(const TriangleSetup& t, std::uint32_t index, std::uint32_t submission, int x0,
                     int y0, int x1, int y1, const CoverageBuffer& buffer,
                     const std::vector<std::array<int, 2>>& offsets,
                     const AlphaTest* test = nullptr);

}  // namespace phong::raster
