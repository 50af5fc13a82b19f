// Triangle setup: snap to the 1/256-pixel grid, orient, cull, and derive the edge functions,
// fill-rule biases, depth plane and pixel bounds the rasterizer steps through.
#include "coverage.hpp"
#include "pipeline.hpp"
#include "project.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

namespace phong::raster {

ScreenVertex to_screen(const Vec4& clip, const Viewport& vp) {
  using namespace PHONG_SIMD_TARGET;
  const float c[4] = {clip.x, clip.y, clip.z, clip.w};
  float inv_w;
  double x, y, z;
  window_position(c, double(vp.width), double(vp.height), inv_w, x, y, z);
  return {round_to_subpixel<std::int64_t>(x), round_to_subpixel<std::int64_t>(y), z, inv_w};
}

bool setup_triangle(const ClipVertex& c0, const ClipVertex& c1, const ClipVertex& c2,
                    std::uint32_t triangle, const Viewport& viewport, CullMode cull,
                    TriangleSetup& out, SetupCorners& corners_out) {
  const std::array<std::array<float, 3>, 3> weights{c0.weights, c1.weights, c2.weights};
  return setup_triangle(to_screen(c0.clip, viewport), to_screen(c1.clip, viewport),
                        to_screen(c2.clip, viewport), &weights, triangle, viewport, cull, out,
                        corners_out);
}

bool setup_triangle(const ScreenVertex& c0, const ScreenVertex& c1, const ScreenVertex& c2,
                    const std::array<std::array<float, 3>, 3>* weights, std::uint32_t triangle,
                    const Viewport& viewport, CullMode cull, TriangleSetup& out,
                    SetupCorners& corners_out) {
  std::int64_t area2 = (c1.x - c0.x) * (c2.y - c0.y) - (c1.y - c0.y) * (c2.x - c0.x);
  if (area2 == 0) return false;
  // Image y points down, so OpenGL's counter-clockwise front faces have negative area here.
  out.facing = area2 < 0 ? Facing::front : Facing::back;
  if ((cull == CullMode::back && out.facing == Facing::back) ||
      (cull == CullMode::front && out.facing == Facing::front))
    return false;
  std::int64_t min_x = std::min({c0.x, c1.x, c2.x}), max_x = std::max({c0.x, c1.x, c2.x});
  std::int64_t min_y = std::min({c0.y, c1.y, c2.y}), max_y = std::max({c0.y, c1.y, c2.y});
  // Pixel p has samples at p * 256 + [sample_min, sample_max]; only pixels with a sample in the
  // (closed) box can be covered. A box between two rows or columns of samples, as most of a
  // dense mesh's sub-pixel triangles are, is dropped here, before its edges and planes are made.
  // (>> rounds towards minus infinity: floor of a division by 256.)
  auto first_pixel = [](std::int64_t low, int sample_max) {
    return (low - sample_max + int(kSubpixel) - 1) >> kSubpixelBits;
  };
  auto last_pixel = [](std::int64_t high, int sample_min) {
    return (high - sample_min) >> kSubpixelBits;
  };
  out.min_x = int(std::max<std::int64_t>(0, first_pixel(min_x, viewport.sample_max_x)));
  out.min_y = int(std::max<std::int64_t>(0, first_pixel(min_y, viewport.sample_max_y)));
  out.max_x =
      int(std::min<std::int64_t>(viewport.width - 1, last_pixel(max_x, viewport.sample_min_x)));
  out.max_y =
      int(std::min<std::int64_t>(viewport.height - 1, last_pixel(max_y, viewport.sample_min_y)));
  if (out.min_x > out.max_x || out.min_y > out.max_y) return false;
  // The corners are read where they are (the vertex stage's own array for a whole triangle),
  // through pointers in clockwise order: copying them in showed in the profile, whose samples
  // piled up on reading the copies back.
  const std::array<std::uint8_t, 3> corner =
      clockwise_corners(out.facing);  // v[i] is given corner[i]
  const std::array<const ScreenVertex*, 3> given{&c0, &c1, &c2};
  const std::array<const ScreenVertex*, 3> v{given[corner[0]], given[corner[1]], given[corner[2]]};
  area2 = std::abs(area2);
  for (int i = 0; i < 3; ++i) {
    const ScreenVertex& a = *v[std::size_t((i + 1) % 3)];
    const ScreenVertex& b = *v[std::size_t((i + 2) % 3)];
    out.a[i] = std::int32_t(-(b.y - a.y));
    out.b[i] = std::int32_t(b.x - a.x);
    out.c[i] = -(out.a[i] * a.x + out.b[i] * a.y);
    // Top-left rule in OpenGL's window coordinates (y up), as Mesa's llvmpipe applies it:
    // here, with image y down and the triangle clockwise on screen, a left edge goes up
    // (a > 0) and GL's top edge is our bottom one, horizontal going left (a == 0, b < 0).
    // Samples exactly on other edges belong to the neighbour. Measured: with the image-space
    // top edge instead, a row of pixel centres on a horizontal edge went the other way.
    bool top_left = out.a[i] > 0 || (out.a[i] == 0 && out.b[i] < 0);
    out.bias[i] = top_left ? 0 : -1;
    corners_out.inv_w[i] = v[std::size_t(i)]->inv_w;
    if (weights) corners_out.weights[i] = (*weights)[std::size_t(corner[i])];
  }
  corners_out.corner = corner;
  corners_out.unclipped = weights == nullptr;
  const double inv_area2 = 1.0 / double(area2);
  corners_out.inv_area2 = inv_area2;
  out.z_a = out.z_b = out.z_c = 0;
  for (int i = 0; i < 3; ++i) {
    out.z_a += double(out.a[i]) * v[std::size_t(i)]->z;
    out.z_b += double(out.b[i]) * v[std::size_t(i)]->z;
    out.z_c += double(out.c[i]) * v[std::size_t(i)]->z;
  }
  out.z_a *= inv_area2;
  out.z_b *= inv_area2;
  out.z_c *= inv_area2;

  // The lanes reach at most a group of 16 pixels (and one more step) past the bounds and a
  // pixel around them; an edge is 0 at its own corners, so |E| <= |a| dX + |b| dY there.
  constexpr std::int64_t kReachX = kLaneReachX * kSubpixel, kReachY = kLaneReachY * kSubpixel;
  const std::int64_t reach_x = max_x - min_x + kReachX, reach_y = max_y - min_y + kReachY;
  std::int64_t largest_edge = 0;
  for (int i = 0; i < 3; ++i)
    largest_edge =
        std::max(largest_edge, std::abs(out.a[i]) * reach_x + std::abs(out.b[i]) * reach_y + 1);
  out.narrow_edges = largest_edge < kNarrowEdgeLimit;
  out.triangle = triangle;
  return true;
}

SetupCorners corners_of_unclipped(const TriangleSetup& t, const TriangleMesh& mesh,
                                  const VertexStage& vertices) {
  SetupCorners out;
  out.inv_area2 = 1.0 / double(t.c[0] + t.c[1] + t.c[2]);
  out.corner = clockwise_corners(t.facing);
  const auto& tri = mesh.triangles[t.triangle];
  for (std::size_t i = 0; i < 3; ++i) out.inv_w[i] = vertices.screen[tri[out.corner[i]]].inv_w;
  out.unclipped = true;
  return out;
}

bool fit_to_tile_part(const TriangleSetup& t, int x0, int y0, int x1, int y1,
                      const Viewport& viewport, TriangleSetup& fitted) {
  fitted = t;
  // The part's extreme samples, and the corners of where the lanes compute edge values.
  const std::int64_t X0 = sample_at(x0, viewport.sample_min_x);
  const std::int64_t X1 = sample_at(x1, viewport.sample_max_x);
  const std::int64_t Y0 = sample_at(y0, viewport.sample_min_y);
  const std::int64_t Y1 = sample_at(y1, viewport.sample_max_y);
  const std::int64_t reach_x[2] = {std::int64_t(x0) * kSubpixel,
                                   std::int64_t(x1 + kLaneReachX) * kSubpixel};
  const std::int64_t reach_y[2] = {std::int64_t(y0) * kSubpixel,
                                   std::int64_t(y1 + kLaneReachY) * kSubpixel};
  std::int64_t largest = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const bool rises_x = t.a[i] > 0, rises_y = t.b[i] > 0;
    if (edge_at(t, i, rises_x ? X1 : X0, rises_y ? Y1 : Y0) < 0) return false;
    if (edge_at(t, i, rises_x ? X0 : X1, rises_y ? Y0 : Y1) >= 0) {
      fitted.a[i] = fitted.b[i] = 0;
      fitted.c[i] = 0;
      fitted.bias[i] = 0;
      continue;
    }
    for (std::int64_t X : reach_x)
      for (std::int64_t Y : reach_y) largest = std::max(largest, std::abs(edge_at(t, i, X, Y)));
  }
  fitted.narrow_edges = largest < kNarrowEdgeLimit;
  return true;
}

std::vector<std::array<int, 2>> sample_offsets(int samples) {
  if (samples <= 1) return {{128, 128}};
  // The rotated grid of 4x multisampling: no two samples share a row or column.
  if (samples == 4) return {{96, 32}, {224, 96}, {32, 160}, {160, 224}};
  // n-rooks: one sample per row and column, columns stepped by a stride coprime with n so the
  // pattern spreads over the pixel.
  int stride = 1;
  for (int s = int(std::sqrt(double(samples))); s < samples; ++s)
    if (std::gcd(s, samples) == 1 && s > 1) {
      stride = s;
      break;
    }
  std::vector<std::array<int, 2>> out;
  for (int i = 0; i < samples; ++i) {
    int column = (i * stride) % samples;
    out.push_back({int((2 * column + 1) * 128 / samples), int((2 * i + 1) * 128 / samples)});
  }
  return out;
}

}  // namespace phong::raster
