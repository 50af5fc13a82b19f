#include "phong/math/interpolation.hpp"

namespace phong {

const char* describe(Degeneracy d) {
  switch (d) {
    case Degeneracy::none: return "none";
    case Degeneracy::zero_length_segment: return "zero-length segment (x1 == x2)";
    case Degeneracy::collinear_triangle: return "zero-area triangle (collinear vertices)";
    case Degeneracy::point_triangle: return "zero-area triangle (all vertices coincide)";
  }
  return "unknown";
}

namespace {

// Accumulated in double: the determinant below subtracts two nearly equal products for thin
// triangles, and float would lose the coordinates long before the triangle is truly degenerate.
template <FloatVector V>
double dot_d(const V& a, const V& b) {
  double sum = 0;
  for (std::size_t i = 0; i < V::kSize; ++i) sum += double(a[i]) * double(b[i]);
  return sum;
}

// The triangle has no area: the nearest point on its longest edge stands in for p's projection.
template <FloatVector V>
BarycentricT<ScalarOf<V>> barycentric_of_degenerate(const V& a, const V& b, const V& c,
                                                    const V& p) {
  const V* vertices[3] = {&a, &b, &c};
  int best = -1;
  double best_length = 0;
  for (int edge = 0; edge < 3; ++edge) {
    V d = *vertices[(edge + 1) % 3] - *vertices[edge];
    double len = dot_d(d, d);
    if (len > best_length) best_length = len, best = edge;
  }
  BarycentricT<ScalarOf<V>> result;
  if (best < 0) {
    result.degeneracy = Degeneracy::point_triangle;
    return result;
  }
  auto along = inverse_lerp(*vertices[best], *vertices[(best + 1) % 3], p);
  result.coords = {0, 0, 0};
  result.coords[best] = 1 - along.alpha;
  result.coords[(best + 1) % 3] = along.alpha;
  result.degeneracy = Degeneracy::collinear_triangle;
  return result;
}

template <FloatVector V>
BarycentricT<ScalarOf<V>> barycentric_any(const V& a, const V& b, const V& c, const V& p) {
  V e1 = b - a, e2 = c - a, f = p - a;
  double e1e1 = dot_d(e1, e1), e1e2 = dot_d(e1, e2), e2e2 = dot_d(e2, e2);
  double e1f = dot_d(e1, f), e2f = dot_d(e2, f);
  // |e1|^2 |e2|^2 - (e1.e2)^2 = |e1 x e2|^2 (Lagrange's identity): zero exactly when the area is.
  double determinant = e1e1 * e2e2 - e1e2 * e1e2;
  // Relative test: a triangle is degenerate when its squared area is lost in rounding of the
  // squared edge lengths, whatever the scene's scale.
  if (!(determinant > 1e-12 * e1e1 * e2e2)) return barycentric_of_degenerate(a, b, c, p);
  double beta = (e2e2 * e1f - e1e2 * e2f) / determinant;
  double gamma = (e1e1 * e2f - e1e2 * e1f) / determinant;
  using T = ScalarOf<V>;
  BarycentricT<T> result;
  result.coords = {T(1 - beta - gamma), T(beta), T(gamma)};
  return result;
}

}  // namespace

Barycentric barycentric(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  return barycentric_any(a, b, c, p);
}

Barycentric barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  return barycentric_any(a, b, c, p);
}

BarycentricT<double> barycentric(const Vec2d& a, const Vec2d& b, const Vec2d& c, const Vec2d& p) {
  return barycentric_any(a, b, c, p);
}

BarycentricT<double> barycentric(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& p) {
  return barycentric_any(a, b, c, p);
}

}  // namespace phong
