// Homogeneous clipping (Sutherland-Hodgman) against the six planes -w <= x, y, z <= w.
// Clipping in clip space, before the divide, is what makes a triangle through the eye plane
// render correctly: nothing with w <= 0 survives the near plane.
#include "phong/math/interpolation.hpp"
#include "pipeline.hpp"
#include "project.hpp"

namespace phong::raster {

namespace {

// Signed distance to clip plane k (inside >= 0), in outcode_of's order: w + x, w - x, w + y,
// w - y, w + z, w - z.
float plane_distance(const Vec4& c, int k) {
  float coordinate = k < 2 ? c.x : k < 4 ? c.y : c.z;
  return (k % 2 == 0) ? c.w + coordinate : c.w - coordinate;
}

ClipVertex intersect(const ClipVertex& a, const ClipVertex& b, float da, float db) {
  float t = da / (da - db);
  ClipVertex out;
  out.clip = lerp(a.clip, b.clip, t);
  for (int i = 0; i < 3; ++i) out.weights[i] = lerp(a.weights[i], b.weights[i], t);
  return out;
}

}  // namespace

int outcode(const Vec4& clip) {
  const float c[4] = {clip.x, clip.y, clip.z, clip.w};
  return PHONG_SIMD_TARGET::outcode_of(c);
}

void clip_triangle(const std::array<ClipVertex, 3>& triangle, ClipPolygon& out) {
  int c0 = outcode(triangle[0].clip), c1 = outcode(triangle[1].clip),
      c2 = outcode(triangle[2].clip);
  if (c0 & c1 & c2) {  // all outside one plane
    out.count = 0;
    return;
  }
  for (int i = 0; i < 3; ++i) out.vertices[i] = triangle[i];
  out.count = 3;
  int crossing = c0 | c1 | c2;
  if (!crossing) return;

  std::array<ClipVertex, kMaxClipVertices> scratch;
  for (int k = 0; k < 6; ++k) {
    if (!(crossing & (1 << k))) continue;
    int n = 0;
    for (int i = 0; i < out.count; ++i) {
      const ClipVertex& a = out.vertices[i];
      const ClipVertex& b = out.vertices[(i + 1) % out.count];
      float da = plane_distance(a.clip, k), db = plane_distance(b.clip, k);
      if (da >= 0) scratch[n++] = a;
      // Always from the inside vertex out, so the two triangles sharing an edge compute the
      // same point and no crack opens between them.
      if ((da >= 0) != (db >= 0))
        scratch[n++] = da >= 0 ? intersect(a, b, da, db) : intersect(b, a, db, da);
    }
    out.count = n;
    for (int i = 0; i < n; ++i) out.vertices[i] = scratch[i];
    if (n < 3) {
      out.count = 0;
      return;
    }
  }
}

}  // namespace phong::raster
