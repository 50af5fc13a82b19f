// A triangle's attribute planes (the layout of PlaneLayout): 1/w and each attribute/w are linear
// on screen, so setup stores each as a plane a dx + b dy + c about an origin (the triangle's
// first pixel corner), and a pixel gets an attribute as its plane over the 1/w plane
// (perspective-correct interpolation). The plane through a triangle's corner values and the
// plane at a point, written once over lane types (stage_lanes.hpp) for setup_planes and the
// lane kernels' planes_of_unclipped, for fragment_at, the resolves and the lane kernels'
// evaluators.
#pragma once

#include "stage_lanes.hpp"

namespace phong::raster::PHONG_SIMD_TARGET {

// A plane's value at dx pixels right of its origin, its b dy term given: (a dx + b dy) + c,
// in that order, in float. p: the plane's three coefficients, floats (one triangle's) or lanes
// of them (each lane its own triangle's: a group of lanes filled across runs).
template <class F, class P, class B>
inline F plane_value(const P* p, const F& dx, const B& b_dy) {
  return p[0] * dx + b_dy + p[2];
}

// Plane `plane` of a triangle's planes (0: 1/w, then the attribute slots' planes) at (dx, dy)
// pixels from their origin (planes[0], planes[1]); P and dy as plane_value's coefficients.
template <class F, class P, class D>
inline F plane_at(const P* planes, int plane, const F& dx, const D& dy) {
  const P* p = planes + 2 + 3 * plane;
  return plane_value(p, dx, p[1] * dy);
}

// The offset of image position x (pixels, a pixel's top-left corner at its integer coordinates)
// from the planes' origin coordinate `origin` (a float, or lanes of them).
template <class F, class O>
inline auto offset_from_origin(const F& x, const O& origin) {
  return x - origin;
}

// The centre of pixel column (or row) `pixel`, in float: whole numbers and a half, exact below
// 2^23 (the image is at most 65536 pixels a side).
template <class F, class I>
inline F pixel_centre(const I& pixel) {
  return convert<F>(pixel) + 0.5f;
}

// The plane through the values q_i at a triangle's corners, lambda_i = E_i / (doubled area):
// sum_i lambda_i q_i, in double (D: double or double lanes), with a_i and b_i edge i's
// coefficients (per 1/256 pixel), e_i its value at the planes' origin and inv_area2 the
// reciprocal of the doubled area; rounded to float (F) as a, b per pixel and c at the origin.
template <class D, class F>
inline void plane_through(const D (&a)[3], const D (&b)[3], const D (&e)[3], const D (&q)[3],
                          const D& inv_area2, double subpixel, F (&out)[3]) {
  D pa{}, pb{}, pc{};
  for (int i = 0; i < 3; ++i) {
    pa += a[i] * q[i];
    pb += b[i] * q[i];
    pc += e[i] * q[i];
  }
  out[0] = convert<F>(pa * inv_area2 * subpixel);
  out[1] = convert<F>(pb * inv_area2 * subpixel);
  out[2] = convert<F>(pc * inv_area2);
}

}  // namespace phong::raster::PHONG_SIMD_TARGET
