#include "phong/mesh/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <unordered_map>

namespace phong {

void Bounds::add(const Vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    min[i] = std::min(min[i], p[i]);
    max[i] = std::max(max[i], p[i]);
  }
}

Bounds bounds_of(const TriangleMesh& mesh) {
  Bounds b;
  for (const Vec3& p : mesh.positions) b.add(p);
  return b;
}

namespace {

// The interior angle of triangle t at its corner k.
float corner_angle(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t, int k) {
  Vec3 p = mesh.positions[t[k]];
  Vec3 a = normalize_or_zero(mesh.positions[t[(k + 1) % 3]] - p);
  Vec3 b = normalize_or_zero(mesh.positions[t[(k + 2) % 3]] - p);
  return std::acos(std::clamp(dot(a, b), -1.0f, 1.0f));
}

}  // namespace

void generate_normals(TriangleMesh& mesh, float crease_angle_deg) {
  const std::size_t n_tri = mesh.triangles.size();
  std::vector<Vec3> face_normals(n_tri);
  for (std::size_t i = 0; i < n_tri; ++i) {
    const auto& t = mesh.triangles[i];
    face_normals[i] = normalize_or_zero(cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                              mesh.positions[t[2]] - mesh.positions[t[0]]));
  }
  // Corners grouped by vertex (counting sort: vertex -> list of (triangle, corner)).
  std::vector<std::uint32_t> first(mesh.positions.size() + 1, 0);
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) ++first[v + 1];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) first[v + 1] += first[v];
  std::vector<std::uint32_t> corners(n_tri * 3), fill(first.begin(), first.end() - 1);
  for (std::size_t i = 0; i < n_tri; ++i)
    for (int k = 0; k < 3; ++k) corners[fill[mesh.triangles[i][k]]++] = std::uint32_t(i * 3 + k);

  // Each corner's angle once (a vertex's corners are summed once for each of its corners).
  std::vector<float> angle(n_tri * 3);
  for (std::size_t i = 0; i < n_tri; ++i)
    for (int k = 0; k < 3; ++k)
      angle[i * 3 + std::size_t(k)] = corner_angle(mesh, mesh.triangles[i], k);

  const float cos_crease = std::cos(crease_angle_deg * std::numbers::pi_v<float> / 180);
  TriangleMesh out_vertices;  // only positions, normals, colors are used
  out_vertices.positions.reserve(mesh.positions.size());
  const bool has_colors = !mesh.colors.empty();
  std::vector<std::array<std::uint32_t, 3>> triangles = mesh.triangles;

  std::vector<std::pair<Vec3, std::uint32_t>> made;  // (normal, output index) at this vertex
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    // Each corner's normal: the angle-weighted sum over the vertex's faces within the crease
    // angle of the corner's own face. Corners with equal sums share one output vertex.
    made.clear();
    for (std::uint32_t c = first[v]; c < first[v + 1]; ++c) {
      std::uint32_t tri = corners[c] / 3;
      Vec3 own = face_normals[tri];
      Vec3 sum{};
      for (std::uint32_t d = first[v]; d < first[v + 1]; ++d) {
        std::uint32_t other = corners[d] / 3;
        if (dot(face_normals[other], own) >= cos_crease || other == tri)
          sum += angle[corners[d]] * face_normals[other];
      }
      Vec3 normal = normalize_or_zero(sum);
      std::uint32_t index = 0;
      bool found = false;
      for (const auto& [n, i] : made)
        if (n == normal) index = i, found = true;
      if (!found) {
        index = std::uint32_t(out_vertices.positions.size());
        out_vertices.positions.push_back(mesh.positions[v]);
        out_vertices.normals.push_back(normal);
        if (has_colors) out_vertices.colors.push_back(mesh.colors[v]);
        made.push_back({normal, index});
      }
      triangles[tri][corners[c] % 3] = index;
    }
  }
  mesh.positions = std::move(out_vertices.positions);
  mesh.normals = std::move(out_vertices.normals);
  mesh.colors = std::move(out_vertices.colors);
  mesh.triangles = std::move(triangles);
}

void weld_identical_positions(TriangleMesh& mesh) {
  struct BitsHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const {
      return (std::size_t(k[0]) * 73856093u) ^ (std::size_t(k[1]) * 19349663u) ^
             (std::size_t(k[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, BitsHash> index_of;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  std::vector<Vec3> positions;
  std::vector<Color> colors;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    std::array<std::uint32_t, 3> key;
    for (std::size_t i = 0; i < 3; ++i) {
      float x = mesh.positions[v][i] == 0 ? 0.0f : mesh.positions[v][i];  // -0 == 0
      std::memcpy(&key[i], &x, sizeof x);
    }
    auto [it, inserted] = index_of.try_emplace(key, std::uint32_t(positions.size()));
    if (inserted) {
      positions.push_back(mesh.positions[v]);
      if (!mesh.colors.empty()) colors.push_back(mesh.colors[v]);
    }
    remap[v] = it->second;
  }
  for (auto& t : mesh.triangles)
    for (auto& v : t) v = remap[v];
  mesh.positions = std::move(positions);
  mesh.colors = std::move(colors);
  mesh.normals.clear();
}

void transform_mesh(TriangleMesh& mesh, const Mat4& world_from_object) {
  for (Vec3& p : mesh.positions) {
    Vec4 q = transform_point(world_from_object, p);
    p = {q.x, q.y, q.z};
  }
  Mat3 n_from = normal_matrix(world_from_object);
  for (Vec3& n : mesh.normals) n = normalize_or_zero(n_from * n);
  if (determinant(upper_left(world_from_object)) < 0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace phong
