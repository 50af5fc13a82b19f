// A mesh whose triangles come in an order with little locality (a scanned model such as the
// Stanford bunny: consecutive triangles far apart, their vertices too) is drawn as a copy in a
// better one: triangles sorted along a Morton curve through their centroids, vertices numbered
// by first use in that order. Setup then reads vertices that are near in memory, and a tile's
// triangles are near in the setup buffers. The image is the same: the depth test breaks ties
// by the mesh's own triangle order (DrawContext::submission), not the order of drawing.
#include "parallel.hpp"
#include "pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>

namespace phong::raster {

namespace {

// Below this many triangles a mesh's vertices and setups fit the caches in any order.
constexpr std::size_t kFewestTrianglesToReorder = 16384;
// A jump between consecutive triangles' highest vertex numbers larger than this (in vertices:
// 32 KiB of screen positions) leaves the lines the last triangle read.
constexpr std::uint32_t kFarJump = 1024;
// The share of far jumps above which the copy pays: the bunny as loaded has 27.8%, the
// benchmarks' spheres and height field none.
constexpr double kMostFarJumps = 0.1;
// Vertices copied, and triangles compared, per task each frame.
constexpr std::size_t kGatherChunk = 16384;

bool has_little_locality(const TriangleMesh& mesh) {
  const auto& triangles = mesh.triangles;
  if (triangles.size() < kFewestTrianglesToReorder) return false;
  std::size_t far = 0;
  std::uint32_t last = 0;
  for (const auto& t : triangles) {
    const std::uint32_t highest = std::max({t[0], t[1], t[2]});
    far += (highest > last ? highest - last : last - highest) > kFarJump;
    last = highest;
  }
  return double(far) > kMostFarJumps * double(triangles.size());
}

// x's low 10 bits spread to every third bit.
std::uint32_t spread_bits(std::uint32_t x) {
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x30000ff;
  x = (x | (x << 8)) & 0x300f00f;
  x = (x | (x << 4)) & 0x30c30c3;
  x = (x | (x << 2)) & 0x9249249;
  return x;
}

// to[i] = from[index_of[i]] for i in [begin, end).
template <class T>
void gather(const std::vector<T>& from, const std::vector<std::uint32_t>& index_of,
            std::size_t begin, std::size_t end, std::vector<T>& to) {
  for (std::size_t i = begin; i < end; ++i) to[i] = from[index_of[i]];
}

// The triangles along a Morton curve of their centroids (10 bits an axis over the mesh's box;
// ties in mesh order), the vertices by first use in it (unused ones last), and the copy's
// triangles and their materials in that order; with the triangles it was made from.
void make_order(const TriangleMesh& mesh, LocalOrder& out) {
  const Bounds box = bounds_of(mesh);
  const Vec3 extent = box.max - box.min;
  auto cell = [&](float centre, float low, float size) {
    if (!(size > 0)) return std::uint32_t(0);
    const float at = (centre - low) / size * 1023.0f;
    if (!(at >= 0)) return std::uint32_t(0);  // and NaN
    return std::uint32_t(std::min(at, 1023.0f));
  };
  const std::size_t n = mesh.triangles.size();
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[i];
    const Vec3 centre = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f;
    const std::uint32_t code = spread_bits(cell(centre.x, box.min.x, extent.x)) |
                               spread_bits(cell(centre.y, box.min.y, extent.y)) << 1 |
                               spread_bits(cell(centre.z, box.min.z, extent.z)) << 2;
    keys[i] = std::uint64_t(code) << 32 | i;
  }
  std::sort(keys.begin(), keys.end());
  out.triangle_of.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.triangle_of[k] = std::uint32_t(keys[k]);
  constexpr std::uint32_t kUnnumbered = 0xffffffffu;
  std::vector<std::uint32_t> local_vertex(mesh.positions.size(),
                                          kUnnumbered);  // vertex_of's inverse
  out.vertex_of.clear();
  out.vertex_of.reserve(mesh.positions.size());
  auto number = [&](std::uint32_t v) {
    if (local_vertex[v] != kUnnumbered) return;
    local_vertex[v] = std::uint32_t(out.vertex_of.size());
    out.vertex_of.push_back(v);
  };
  for (std::uint32_t triangle : out.triangle_of)
    for (std::uint32_t v : mesh.triangles[triangle]) number(v);
  for (std::uint32_t v = 0; v < local_vertex.size(); ++v) number(v);

  TriangleMesh& local = out.mesh;
  local.triangles.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& t = mesh.triangles[out.triangle_of[k]];
    local.triangles[k] = {local_vertex[t[0]], local_vertex[t[1]], local_vertex[t[2]]};
  }
  local.triangle_materials.resize(mesh.triangle_materials.empty() ? 0 : n);
  gather(mesh.triangle_materials, out.triangle_of, 0, local.triangle_materials.size(),
         local.triangle_materials);
  out.triangles_seen = mesh.triangles;
  out.materials_seen = mesh.triangle_materials;
}

// Whether elements [begin, end) of a and b (both at least `end` long) have the same bytes:
// one memcmp, where the arrays' == compared triangle by triangle, a call each, and took half
// the bunny's gain from its local order in the side by side.
template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b, std::size_t begin,
                std::size_t end) {
  return begin >= end ||
         std::memcmp(a.data() + begin, b.data() + begin, (end - begin) * sizeof(T)) == 0;
}

}  // namespace

const TriangleMesh* local_mesh_for(const TriangleMesh& mesh, LocalOrder& order, WorkerPool& pool) {
  const VertexStage::MeshKey key{mesh.positions.data(),          mesh.positions.size(),
                                 mesh.triangles.data(),          mesh.triangles.size(),
                                 mesh.triangle_materials.data(), mesh.triangle_materials.size()};
  TriangleMesh& local = order.mesh;
  // A mesh's first frame draws it as it is: making the order takes several times longer than
  // it saves in one frame, so only a mesh drawn again gets one.
  auto as_new_mesh = [&] {
    order.of = key;
    order.decided = order.in_use = false;
    return nullptr;
  };
  if (!(key == order.of)) return as_new_mesh();
  bool made_now = false;
  if (!order.decided) {
    order.decided = true;
    order.in_use = has_little_locality(mesh);
    if (order.in_use) {
      make_order(mesh, order);
      made_now = true;
    }
  }
  if (!order.in_use) return nullptr;
  // (The copy has no MeshMaterial list: the renderer reads DrawInput::materials.)
  // Every frame, on the workers: the vertices' values, which may change between frames in the
  // same arrays, copied into the local order; and the triangles and their materials compared
  // with those the order was made from (the sizes are the key's). When those changed in place,
  // or another mesh took the same addresses, the mesh is taken as a new one.
  const std::size_t vertices = mesh.positions.size(), triangles = mesh.triangles.size();
  local.positions.resize(vertices);
  local.normals.resize(mesh.normals.empty() ? 0 : vertices);
  local.colors.resize(mesh.colors.empty() ? 0 : vertices);
  local.uvs.resize(mesh.uvs.empty() ? 0 : vertices);
  local.tangents.resize(mesh.tangents.empty() ? 0 : vertices);
  local.second_uvs.resize(mesh.second_uvs.empty() ? 0 : vertices);
  local.vertex_alphas.resize(mesh.vertex_alphas.empty() ? 0 : vertices);
  std::atomic<bool> changed{false};
  const std::size_t items = std::max(vertices, made_now ? 0 : triangles);
  pool.run(int((items + kGatherChunk - 1) / kGatherChunk), [&](int task) {
    const std::size_t begin = std::size_t(task) * kGatherChunk;
    const std::size_t end = std::min(vertices, begin + kGatherChunk);
    if (begin < end) {
      gather(mesh.positions, order.vertex_of, begin, end, local.positions);
      if (!local.normals.empty()) gather(mesh.normals, order.vertex_of, begin, end, local.normals);
      if (!local.colors.empty()) gather(mesh.colors, order.vertex_of, begin, end, local.colors);
      if (!local.uvs.empty()) gather(mesh.uvs, order.vertex_of, begin, end, local.uvs);
      if (!local.vertex_alphas.empty())
        gather(mesh.vertex_alphas, order.vertex_of, begin, end, local.vertex_alphas);
      if (!local.second_uvs.empty())
        gather(mesh.second_uvs, order.vertex_of, begin, end, local.second_uvs);
      if (!local.tangents.empty())
        gather(mesh.tangents, order.vertex_of, begin, end, local.tangents);
    }
    if (made_now) return;
    const std::size_t end_triangle = std::min(triangles, begin + kGatherChunk);
    const std::size_t end_material = std::min(mesh.triangle_materials.size(), end_triangle);
    if (!same_bytes(mesh.triangles, order.triangles_seen, begin, end_triangle) ||
        !same_bytes(mesh.triangle_materials, order.materials_seen, begin, end_material))
      changed.store(true, std::memory_order_relaxed);
  });
  if (changed.load()) return as_new_mesh();
  return &local;
}

}  // namespace phong::raster
