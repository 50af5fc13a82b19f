// The uv at a pixel, its footprint over the pixel's 2x2 quad and a map's filtered texel there,
// written once over lane types (stage_lanes.hpp): float for one pixel (texturing.cpp: the
// probe, the general resolve, the reference the lanes are tested against) and GCC vectors for a
// group of pixels (lane_kernels.cpp's texels_of_runs), which compute the same bits.
#pragma once

#include "phong/lighting/light.hpp"
#include "phong/texture/sample_lanes.hpp"
#include "planes.hpp"

namespace phong::raster::PHONG_SIMD_TARGET {

template <class F>
struct UvOf {
  F u, v;
};

// The uv at (x, y): planes uv_plane and uv_plane + 1 over the 1/w plane (perspective-correct,
// as OpenGL interpolates). P: the planes' floats, or lanes of them (plane_at).
template <class F, class P, class D>
inline UvOf<F> uv_at(const P* planes, int uv_plane, const F& x, const D& y) {
  const F dx = offset_from_origin(x, planes[0]);
  const auto dy = offset_from_origin(y, planes[1]);
  const F w = 1.0f / plane_at(planes, 0, dx, dy);
  return {plane_at(planes, uv_plane, dx, dy) * w, plane_at(planes, uv_plane + 1, dx, dy) * w};
}

// The points a quad's derivatives are taken from, as llvmpipe takes them: its upper-left pixel
// centre (qx, qy), the one right of it and the one below. Pixels (2i, 2j) to (2i + 1, 2j + 1)
// make a quad; a quad pixel the triangle does not cover still has its plane values (the helper
// pixels of a GPU).
template <class F>
struct QuadUvsOf {
  UvOf<F> corner, right, below;
};
template <class F, class P>
inline QuadUvsOf<F> quad_uvs(const P* planes, int uv_plane, const F& qx, float qy) {
  return {uv_at(planes, uv_plane, qx, qy), uv_at(planes, uv_plane, qx + 1.0f, qy),
          uv_at(planes, uv_plane, qx, qy + 1.0f)};
}

// A pixel's uv and its derivatives across its quad: the quad's right point minus its corner,
// its lower point minus its corner (uv per pixel).
template <class F>
struct FootprintOf {
  UvOf<F> uv, d_dx, d_dy;
};
template <class F>
inline FootprintOf<F> footprint(const QuadUvsOf<F>& q, const UvOf<F>& uv) {
  return {uv,
          {q.right.u - q.corner.u, q.right.v - q.corner.v},
          {q.below.u - q.corner.u, q.below.v - q.corner.v}};
}

// A map's texel at a footprint: its texture coordinates (the map's scale and offset applied),
// level of detail (the derivatives scaled as the coordinates are) and filtered value.
template <class F>
struct MapSampleOf {
  F s, t, lod;
  simd::PHONG_SIMD_TARGET::sampling::RgbaF<F> texel;
};
template <class F>
[[gnu::always_inline]] inline MapSampleOf<F> sample_map_at(const TextureMap& map,
                                                           const FootprintOf<F>& at) {
  namespace sampling = simd::PHONG_SIMD_TARGET::sampling;
  const Texture& texture = *map.texture;
  const float scale_s = map.scale.x, scale_t = map.scale.y;
  MapSampleOf<F> out;
  out.s = at.uv.u * scale_s + map.offset.x;
  out.t = at.uv.v * scale_t + map.offset.y;
  out.lod = sampling::level_of_detail(
      float(texture.levels[0].width), float(texture.levels[0].height), at.d_dx.u * scale_s,
      at.d_dx.v * scale_t, at.d_dy.u * scale_s, at.d_dy.v * scale_t);
  out.texel = sampling::sample(texture, map.sampler, out.s, out.t, out.lod);
  return out;
}

}  // namespace phong::raster::PHONG_SIMD_TARGET
