// Vertex stage: each vertex's outcode and screen position, in the lane kernels' project_vertices
// (project.hpp's formulas); for the frames that light their vertices, the vertices' materials.
#include "parallel.hpp"
#include "pipeline.hpp"
#include "vertex_batches.hpp"

#include <algorithm>

namespace phong::raster {

namespace {

// Each vertex belongs to one material: assembly splits vertices shared across materials.
void material_of_vertices(const TriangleMesh& mesh, std::vector<std::uint32_t>& material) {
  material.assign(mesh.positions.size(), 0);
  if (mesh.triangle_materials.empty()) return;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t]) material[v] = mesh.triangle_materials[t];
}

}  // namespace

void transform_vertices(const DrawContext& frame, VertexStage& out, WorkerPool& pool) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const std::size_t n = mesh.positions.size();
  out.outcode.resize(n);
  out.screen.resize(n);
  const bool per_vertex_colors = lights_vertices(frame);
  const bool two_sided = in.lighting.sides == Sides::two;
  const bool terms = per_vertex_colors && frame.keeps_terms;
  if (per_vertex_colors) {
    // Built once per mesh: a Renderer drawing the same mesh again reuses it.
    VertexStage::MeshKey key{mesh.positions.data(),          mesh.positions.size(),
                             mesh.triangles.data(),          mesh.triangles.size(),
                             mesh.triangle_materials.data(), mesh.triangle_materials.size()};
    if (!(key == out.vertex_material_of)) {
      material_of_vertices(mesh, out.vertex_material);
      out.vertex_material_of = key;
    }
    out.in_use.resize(n);
    out.front.resize(n);
    if (two_sided) out.back.resize(n);
    if (terms) {
      out.front_terms.resize(n);
      if (two_sided) out.back_terms.resize(n);
    }
  }
  // An empty back array means one-sided lighting to setup and the resolve: a reused Renderer's
  // back colours from an earlier two-sided frame must not stay.
  if (!(per_vertex_colors && two_sided)) out.back.clear();
  if (!(terms && two_sided)) out.back_terms.clear();
  const auto [batch_size, batches] = vertex_batches(n, pool);
  pool.run(batches, [&, batch_size = batch_size](int batch) {
    std::size_t begin = std::size_t(batch) * batch_size;
    std::size_t end = std::min(n, begin + batch_size);
    // transform_point, outcode and to_screen of each vertex, in lanes (the matrix and the
    // positions as the floats they are made of).
    static_assert(sizeof(Mat4) == 16 * sizeof(float) && sizeof(Vec3) == 3 * sizeof(float));
    frame.lanes->project_vertices(&mesh.positions.data()->x, begin, end,
                                  &frame.clip_from_world.columns[0].x, frame.viewport,
                                  out.outcode.data(), out.screen.data());
    if (per_vertex_colors)
      std::fill(out.in_use.begin() + std::ptrdiff_t(begin),
                out.in_use.begin() + std::ptrdiff_t(end), 0);
  });
}

}  // namespace phong::raster
