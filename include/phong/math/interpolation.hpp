// The interpolation toolkit of the lecture notes (SPEC section 1): lerp and extrapolation, the
// robust inverse lerp with the closest point on the line, and barycentric coordinates.
// Works on scalars and on every FloatVector (Vec2, Vec3, Vec4, Color).
#pragma once

#include "phong/math/vec.hpp"

#include <array>
#include <span>

namespace phong {

// lerp(x1, x2, a) = (1-a) x1 + a x2, for every real a: outside [0,1] it extrapolates, so
// lerp(x1, x2, 2) = 2 x2 - x1. Written x1 + a (x2 - x1)? No: (1-a) x1 + a x2 is exact at both
// ends (a = 0 gives x1, a = 1 gives x2 bit for bit), which interpolating colours relies on.
constexpr float lerp(float x1, float x2, float a) { return (1 - a) * x1 + a * x2; }

constexpr double lerp(double x1, double x2, double a) { return (1 - a) * x1 + a * x2; }

template <FloatVector V>
constexpr V lerp(const V& x1, const V& x2, ScalarOf<V> a) {
  return (1 - a) * x1 + a * x2;
}

enum class Degeneracy {
  none,
  zero_length_segment,  // inverse lerp: x1 == x2, every alpha gives the same point
  collinear_triangle,   // barycentric: the triangle has no area, but its vertices are not all one
  point_triangle,       // barycentric: all three vertices coincide
};

const char* describe(Degeneracy d);

// Inverse lerp (the notes' dot-product form, never per component):
//   alpha = (u - x1).(x2 - x1) / |x2 - x1|^2,   closest = lerp(x1, x2, alpha).
// For u off the line, closest is the point of the line nearest to u.
// A zero-length segment gives alpha = 0, closest = x1 and degeneracy = zero_length_segment.
template <FloatVector V>
struct InverseLerp {
  ScalarOf<V> alpha = 0;
  V closest{};
  Degeneracy degeneracy = Degeneracy::none;
};

template <FloatVector V>
constexpr InverseLerp<V> inverse_lerp(const V& x1, const V& x2, const V& u) {
  V segment = x2 - x1;
  ScalarOf<V> length_squared = dot(segment, segment);
  if (!(length_squared > 0)) return {0, x1, Degeneracy::zero_length_segment};
  ScalarOf<V> alpha = dot(u - x1, segment) / length_squared;
  return {alpha, lerp(x1, x2, alpha), Degeneracy::none};
}

// Barycentric coordinates (alpha, beta, gamma) of p in triangle abc, alpha + beta + gamma = 1,
// p = alpha a + beta b + gamma c for p in the plane. Computed from dot products (Buss, 3D
// Computer Graphics, section V.1), so a point off the plane gets the coordinates of its
// orthogonal projection onto it. Works in 2D and 3D.
// A triangle with no area gets the coordinates of the point nearest p on its longest edge
// (degeneracy = collinear_triangle), or (1, 0, 0) if its vertices coincide (point_triangle).
template <class T>
struct BarycentricT {
  std::array<T, 3> coords{1, 0, 0};
  Degeneracy degeneracy = Degeneracy::none;

  bool inside() const { return coords[0] >= 0 && coords[1] >= 0 && coords[2] >= 0; }
};
using Barycentric = BarycentricT<float>;

Barycentric barycentric(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p);
Barycentric barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p);
BarycentricT<double> barycentric(const Vec2d& a, const Vec2d& b, const Vec2d& c, const Vec2d& p);
BarycentricT<double> barycentric(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& p);

// The value at a point from the values at the three vertices: alpha va + beta vb + gamma vc.
template <FloatVector V>
constexpr V interpolate(const std::array<ScalarOf<V>, 3>& coords, const V& va, const V& vb,
                        const V& vc) {
  return coords[0] * va + coords[1] * vb + coords[2] * vc;
}

template <std::floating_point T>
constexpr T interpolate(const std::array<T, 3>& coords, T va, T vb, T vc) {
  return coords[0] * va + coords[1] * vb + coords[2] * vc;
}

}  // namespace phong
