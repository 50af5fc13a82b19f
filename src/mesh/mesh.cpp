#include "phong/mesh/mesh.hpp"
#include "vertex_welder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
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

// Triangle t's unit normal by the right-hand rule (zero for a degenerate one).
Vec3 face_normal(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  return normalize_or_zero(cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                 mesh.positions[t[2]] - mesh.positions[t[0]]));
}

// The interior angle at triangle t's corner k: between its edges to the next corner and to the
// one before.
float corner_angle(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t, int k) {
  const Vec3& at = mesh.positions[t[std::size_t(k)]];
  const Vec3 to_next = normalize_or_zero(mesh.positions[t[std::size_t((k + 1) % 3)]] - at);
  const Vec3 from_before = normalize_or_zero(at - mesh.positions[t[std::size_t((k + 2) % 3)]]);
  return std::acos(std::clamp(dot(to_next, -from_before), -1.0f, 1.0f));
}

}  // namespace

void generate_normals(TriangleMesh& mesh, float crease_angle_deg) {
  const std::size_t n_tri = mesh.triangles.size();
  // A vertex's place: vertices at bit-identical positions share one, so that faces meeting at a
  // uv or colour seam (where a loader split a vertex for its other attributes) are smoothed
  // together. Without those attributes a mesh's vertices are its places.
  const std::size_t n_vertices = mesh.positions.size();
  std::vector<std::uint32_t> place_of;  // empty: each vertex its own place
  std::size_t n_places = n_vertices;
  if (!mesh.uvs.empty() || !mesh.colors.empty()) {
    place_of.resize(n_vertices);
    struct BitsHash {
      std::size_t operator()(const std::array<std::uint32_t, 3>& k) const {
        return (std::size_t(k[0]) * 73856093u) ^ (std::size_t(k[1]) * 19349663u) ^
               (std::size_t(k[2]) * 83492791u);
      }
    };
    std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, BitsHash> place_at;
    for (std::size_t v = 0; v < n_vertices; ++v) {
      std::array<std::uint32_t, 3> key;
      for (std::size_t i = 0; i < 3; ++i) {
        const float x = mesh.positions[v][i] == 0 ? 0.0f : mesh.positions[v][i];  // -0 == 0
        std::memcpy(&key[i], &x, sizeof x);
      }
      place_of[v] = place_at.try_emplace(key, std::uint32_t(place_at.size())).first->second;
    }
    n_places = place_at.size();
  }
  auto place = [&](std::uint32_t v) { return place_of.empty() ? v : place_of[v]; };
  // Corners grouped by place (counting sort: place -> list of (triangle, corner)), in the order
  // of the mesh's corners within each place. first[p] runs ahead as place p fills, up to where
  // place p + 1 begins; shifted back after.
  std::vector<std::uint32_t> first(n_places + 1, 0);
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) ++first[place(v) + 1];
  for (std::size_t p = 0; p < n_places; ++p) first[p + 1] += first[p];
  std::vector<std::uint32_t> corners(n_tri * 3);
  for (std::size_t i = 0; i < n_tri; ++i)
    for (int k = 0; k < 3; ++k)
      corners[first[place(mesh.triangles[i][k])]++] = std::uint32_t(i * 3 + k);
  for (std::size_t p = n_places; p > 0; --p) first[p] = first[p - 1];
  first[0] = 0;

  const float cos_crease = std::cos(crease_angle_deg * std::numbers::pi_v<float> / 180);
  mesh.normals.clear();       // made again below, one per output vertex
  TriangleMesh out_vertices;  // only the per-vertex arrays are used
  out_vertices.positions.reserve(n_vertices);
  out_vertices.normals.reserve(n_vertices);
  // Each face's normal and each corner's angle are made where a place gathers its faces, not
  // kept for the whole mesh (24 bytes a triangle): a corner is gathered once, a face once for
  // each of its corners. Each corner's output vertex replaces its entry in `corners`, and the
  // triangles are renumbered from them at the end.

  struct Made {
    std::uint32_t vertex;
    Vec3 normal;
    std::uint32_t index;  // in the output
  };
  std::vector<Made> made;  // at this place
  // The place's faces, in its corners' order: each face's normal made once a place, not once
  // for each pair of its corners.
  struct Face {
    Vec3 normal;
    float angle;  // at the place's corner
    std::uint32_t triangle;
    int corner;  // the place's corner of it, 0 to 2
  };
  std::vector<Face> faces;
  for (std::size_t p = 0; p < n_places; ++p) {
    // Each corner's normal: the angle-weighted sum over the place's faces within the crease
    // angle of the corner's own face. Corners of one vertex with equal sums share one output
    // vertex. Where every face is within the angle (a smooth place) the sum is the same for
    // each corner, the same terms in the same order: it is added up and normalised once.
    made.clear();
    faces.clear();
    for (std::uint32_t c = first[p]; c < first[p + 1]; ++c) {
      const std::uint32_t tri = corners[c] / 3;
      const int k = int(corners[c] % 3);
      faces.push_back({face_normal(mesh, mesh.triangles[tri]),
                       corner_angle(mesh, mesh.triangles[tri], k), tri, k});
    }
    std::optional<Vec3> smooth;  // the normal from every face, once made
    for (std::uint32_t c = first[p]; c < first[p + 1]; ++c) {
      const Face& own = faces[c - first[p]];
      const std::uint32_t tri = own.triangle;
      const std::uint32_t v = mesh.triangles[tri][std::size_t(own.corner)];
      auto within = [&](const Face& other) {
        return dot(other.normal, own.normal) >= cos_crease || other.triangle == tri;
      };
      const bool every_face = std::all_of(faces.begin(), faces.end(), within);
      Vec3 normal;
      if (every_face && smooth) {
        normal = *smooth;
      } else {
        Vec3 sum{};
        for (const Face& other : faces)
          if (within(other)) sum += other.angle * other.normal;
        normal = normalize_or_zero(sum);
        if (every_face) smooth = normal;
      }
      std::uint32_t index = 0;
      bool found = false;
      for (const Made& m : made)
        if (m.vertex == v && m.normal == normal) index = m.index, found = true;
      if (!found) {
        index = std::uint32_t(out_vertices.positions.size());
        append_vertex(mesh, v, out_vertices);
        out_vertices.normals.push_back(normal);
        made.push_back({v, normal, index});
      }
      corners[c] = index;
    }
  }
  // The corners in the order the counting sort put them: each place's in the mesh's order.
  for (auto& t : mesh.triangles)
    for (std::uint32_t& v : t) v = corners[first[place(v)]++];
  mesh.positions = std::move(out_vertices.positions);
  mesh.normals = std::move(out_vertices.normals);
  mesh.colors = std::move(out_vertices.colors);
  mesh.uvs = std::move(out_vertices.uvs);
  mesh.second_uvs = std::move(out_vertices.second_uvs);
  mesh.vertex_alphas = std::move(out_vertices.vertex_alphas);
  mesh.tangents = std::move(out_vertices.tangents);
}

void tangent_frames(const TriangleMesh& mesh, std::vector<Vec3>& tangents,
                    std::vector<Vec3>& bitangents) {
  const std::size_t n = mesh.positions.size();
  std::vector<Vec3> along_s(n), along_t(n);
  for (const auto& tri : mesh.triangles) {
    const Vec3 e1 = mesh.positions[tri[1]] - mesh.positions[tri[0]];
    const Vec3 e2 = mesh.positions[tri[2]] - mesh.positions[tri[0]];
    const Vec2 a = mesh.uvs[tri[0]], b = mesh.uvs[tri[1]], c = mesh.uvs[tri[2]];
    const float s1 = b.x - a.x, t1 = b.y - a.y, s2 = c.x - a.x, t2 = c.y - a.y;
    // e1 = s1 S + t1 T and e2 = s2 S + t2 T, solved for S and T times the uv determinant, so
    // that each triangle weighs by its area in uv.
    const float det = s1 * t2 - s2 * t1;
    if (!(std::abs(det) > 0)) continue;
    const float sign = det > 0 ? 1.0f : -1.0f;
    const Vec3 s_dir = (t2 * e1 - t1 * e2) * sign, t_dir = (s1 * e2 - s2 * e1) * sign;
    for (std::uint32_t v : tri) along_s[v] += s_dir, along_t[v] += t_dir;
  }
  tangents.resize(n);
  bitangents.resize(n);
  const bool file_tangents = mesh.tangents.size() == n;
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3 normal = normalize_or_zero(mesh.normals[v]);
    if (file_tangents && mesh.tangents[v].w != 0) {
      const Vec4& given = mesh.tangents[v];
      const Vec3 along{given.x, given.y, given.z};
      tangents[v] = normalize_or_zero(along - dot(along, normal) * normal);
      bitangents[v] = (given.w < 0 ? -1.0f : 1.0f) * cross(normal, tangents[v]);
      continue;
    }
    Vec3 t = along_s[v] - dot(along_s[v], normal) * normal;
    if (!(length(t) > 1e-20f)) {
      // No uv direction here: any direction across the normal, so the map still tilts it.
      const Vec3 axis = std::abs(normal.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      t = axis - dot(axis, normal) * normal;
    }
    tangents[v] = normalize_or_zero(t);
    const Vec3 b = cross(normal, tangents[v]);
    bitangents[v] = dot(b, along_t[v]) < 0 ? -b : b;
  }
}

void weld_identical_positions(TriangleMesh& mesh) {
  mesh_detail::VertexWelder welder(mesh.positions.size() / 2);
  std::vector<std::uint32_t> remap(mesh.positions.size());
  mesh.normals.clear();
  TriangleMesh welded;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec2 uv = mesh.uvs.empty() ? Vec2{} : mesh.uvs[v];
    remap[v] = welder.find_or_add(welded.positions, welded.uvs, mesh.positions[v], uv);
    if (remap[v] == welded.positions.size()) append_vertex(mesh, std::uint32_t(v), welded);
  }
  for (auto& t : mesh.triangles)
    for (auto& v : t) v = remap[v];
  mesh.positions = std::move(welded.positions);
  mesh.colors = std::move(welded.colors);
  mesh.uvs = std::move(welded.uvs);
  mesh.second_uvs = std::move(welded.second_uvs);
  mesh.vertex_alphas = std::move(welded.vertex_alphas);
  mesh.tangents = std::move(welded.tangents);
}

void append_vertex(const TriangleMesh& from, std::uint32_t v, TriangleMesh& to) {
  to.positions.push_back(from.positions[v]);
  if (!from.normals.empty()) to.normals.push_back(from.normals[v]);
  if (!from.colors.empty()) to.colors.push_back(from.colors[v]);
  if (!from.vertex_alphas.empty()) to.vertex_alphas.push_back(from.vertex_alphas[v]);
  if (!from.uvs.empty()) to.uvs.push_back(from.uvs[v]);
  if (!from.second_uvs.empty()) to.second_uvs.push_back(from.second_uvs[v]);
  if (!from.tangents.empty()) to.tangents.push_back(from.tangents[v]);
}

void transform_mesh(TriangleMesh& mesh, const Mat4& world_from_object) {
  for (Vec3& p : mesh.positions) {
    Vec4 q = transform_point(world_from_object, p);
    p = {q.x, q.y, q.z};
  }
  Mat3 n_from = normal_matrix(world_from_object);
  for (Vec3& n : mesh.normals) n = normalize_or_zero(n_from * n);
  // A tangent is a direction along the surface: it goes by the matrix itself. A mirroring
  // transform turns n x t the other way, so the bitangent's sign turns with it.
  const Mat3 along = upper_left(world_from_object);
  const bool mirrors = determinant(along) < 0;
  for (Vec4& t : mesh.tangents) {
    const Vec3 turned = normalize_or_zero(along * Vec3{t.x, t.y, t.z});
    t = {turned.x, turned.y, turned.z, mirrors ? -t.w : t.w};
  }
  if (mirrors)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace phong
