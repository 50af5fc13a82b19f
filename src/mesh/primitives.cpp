#include "phong/mesh/mesh.hpp"

#include <cmath>
#include <numbers>

namespace phong {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A (columns+1) x (rows+1) grid of vertices from f(u, v) -> (position, normal), u and v in
// [0,1], two counter-clockwise triangles per cell (as seen from where the normals point). The
// texture coordinates are (u, 1 - v): row 0 is the picture's top. The last column repeats the
// first's positions with s = 1, so a closed surface's seam is split and the picture wraps once.
template <class F>
TriangleMesh make_grid(int columns, int rows, F&& f) {
  TriangleMesh mesh;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i) {
      const float u = float(i) / float(columns), v = float(j) / float(rows);
      auto [p, n] = f(u, v);
      mesh.positions.push_back(p);
      mesh.normals.push_back(n);
      mesh.uvs.push_back({u, 1 - v});
    }
  auto at = [&](int i, int j) { return std::uint32_t(j * (columns + 1) + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return mesh;
}

struct VertexOut {
  Vec3 position, normal;
};

// sin and cos of the turn fraction t (of 2 pi), exact at t = 1 as at t = 0: a closed surface's
// seam vertices (s = 0 and s = 1) are then at bit-identical positions (sin(2 pi) in float is
// -1.7e-7), so generate_normals smooths across the seam and the surface is watertight.
float wrapped_sin(float t) { return t == 0 || t == 1 ? 0 : std::sin(t * 2 * kPi); }
float wrapped_cos(float t) { return t == 0 || t == 1 ? 1 : std::cos(t * 2 * kPi); }

}  // namespace

TriangleMesh make_plane(float size, int segments) {
  float h = size / 2;
  // u runs along +x, v along +z: (i, j+1) is nearer +z, so the winding faces +y, and the
  // picture's top is at -z (upright to a camera looking along -z).
  return make_grid(segments, segments, [h](float u, float v) {
    return VertexOut{{-h + 2 * h * u, 0, -h + 2 * h * v}, {0, 1, 0}};
  });
}

TriangleMesh make_cube(float size) {
  TriangleMesh mesh;
  float h = size / 2;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f}) {
      Vec3 n = sign * axes[axis];
      Vec3 s = axes[(axis + 1) % 3], t = axes[(axis + 2) % 3];
      if (sign < 0) std::swap(s, t);  // keep s x t = n so the quad winds counter-clockwise
      std::uint32_t base = std::uint32_t(mesh.positions.size());
      // The picture once per face, s along the face's s axis and t along its t.
      for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        mesh.positions.push_back(h * (n + float(a) * s + float(b) * t));
        mesh.normals.push_back(n);
        mesh.uvs.push_back({float(a + 1) / 2, float(b + 1) / 2});
      }
      mesh.triangles.push_back({base, base + 1, base + 2});
      mesh.triangles.push_back({base, base + 2, base + 3});
    }
  return mesh;
}

TriangleMesh make_sphere(float radius, int segments) {
  int rings = std::max(2, segments / 2);
  // v from the north pole (0) to the south pole (1), u around +y.
  TriangleMesh mesh = make_grid(segments, rings, [radius](float u, float v) {
    float theta = v * kPi;
    // Exact poles: sin(pi) in float is 8.7e-8, which would leave slivers instead of a point.
    float sin_theta = v == 0 || v == 1 ? 0 : std::sin(theta);
    float cos_theta = v == 0 ? 1 : v == 1 ? -1 : std::cos(theta);
    Vec3 n{sin_theta * wrapped_sin(u), cos_theta, sin_theta * wrapped_cos(u)};
    return VertexOut{radius * n, n};
  });
  // The rows at the poles collapse to points: drop their zero-area triangles.
  std::erase_if(mesh.triangles, [&](const auto& t) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
           mesh.positions[t[0]] == mesh.positions[t[1]] ||
           mesh.positions[t[1]] == mesh.positions[t[2]] ||
           mesh.positions[t[0]] == mesh.positions[t[2]];
  });
  return mesh;
}

TriangleMesh make_torus(float radius, float minor_radius, int segments) {
  int tube = std::max(3, segments / 2);
  return make_grid(segments, tube, [=](float u, float v) {
    Vec3 ring{wrapped_sin(u), 0, wrapped_cos(u)};
    Vec3 n = wrapped_cos(v) * ring + Vec3{0, -wrapped_sin(v), 0};
    return VertexOut{radius * ring + minor_radius * n, n};
  });
}

}  // namespace phong
