// Vertex lighting: the lit colour of each vertex of the triangles that setup kept (Gouraud, and
// flat shading from the provoking vertex), and of each kept triangle lit once at its centroid
// (flat shading), through the lighting kernel in runs of one material.
#include "parallel.hpp"
#include "pipeline.hpp"
#include "vertex_batches.hpp"
#include "vertex_colors.hpp"

#include <algorithm>
#include <span>

namespace phong::raster {

namespace {

// One batch's vertices as arrays, for the lighting kernel.
struct VertexArrays {
  std::vector<float> position[3], normal[3], color[3], back, lit[3], terms[4][3];
};

// The lit colours of n points (at most kVertexBatch) whose positions, normals, back flags and
// (where the material takes them) colours are in a's arrays, through the lighting kernel in
// runs of one material: point i's material is material_of(i), and its colour (and terms) go
// to lit(i) (and terms(i)).
template <class MaterialOf, class Lit, class Terms>
void light_points(const DrawContext& frame, std::size_t n, MaterialOf&& material_of,
                  VertexArrays& a, bool with_terms, Lit&& lit, Terms&& terms) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  float* term_arrays[4][3];
  for (std::size_t run = 0; run < n;) {
    const std::uint32_t material = material_of(run);
    std::size_t run_end = run + 1;
    while (run_end < n && material_of(run_end) == material) ++run_end;
    const SurfaceMaterial& sm = in.materials[material];
    PointArrays points;
    ShadedArrays out;
    for (int k = 0; k < 3; ++k) {
      points.position[k] = a.position[k].data() + run;
      points.normal[k] = a.normal[k].data() + run;
      if (takes_vertex_colors(sm, mesh)) points.color[k] = a.color[k].data() + run;
      out.color[k] = a.lit[k].data() + run;
      for (int p = 0; p < 4; ++p) term_arrays[p][k] = a.terms[p][k].data() + run;
    }
    points.back = a.back.data() + run;
    if (with_terms) out.terms = term_arrays;
    frame.kernel->shade_points(points, run_end - run, frame.eye(), sm.material, in.lights,
                               in.lighting, out);
    run = run_end;
  }
  for (std::size_t i = 0; i < n; ++i) {
    lit(i, Color{a.lit[0][i], a.lit[1][i], a.lit[2][i]});
    if (with_terms)
      terms(i, ShadedTerms{{a.terms[0][0][i], a.terms[0][1][i], a.terms[0][2][i]},
                           {a.terms[1][0][i], a.terms[1][1][i], a.terms[1][2][i]},
                           {a.terms[2][0][i], a.terms[2][1][i], a.terms[2][2][i]},
                           {a.terms[3][0][i], a.terms[3][1][i], a.terms[3][2][i]}});
  }
}

// The lit colours of the vertices listed in `vertex` (a batch's, in order, at most
// kVertexBatch; their values at the same places of a's arrays), front or back facing, into
// lit[v] (and terms[v]) for each listed v.
void light_vertices(const DrawContext& frame, const std::vector<std::uint32_t>& vertex_material,
                    std::span<const std::uint32_t> vertex, Facing facing, VertexArrays& a,
                    Color* lit, ShadedTerms* terms) {
  std::fill_n(a.back.begin(), vertex.size(), facing == Facing::back ? 1.0f : 0.0f);
  light_points(
      frame, vertex.size(), [&](std::size_t i) { return vertex_material[vertex[i]]; }, a,
      terms != nullptr, [&](std::size_t i, const Color& c) { lit[vertex[i]] = c; },
      [&](std::size_t i, const ShadedTerms& t) { terms[vertex[i]] = t; });
}

// A worker's arrays for the lighting kernel, kVertexBatch points long.
VertexArrays& batch_arrays() {
  static thread_local VertexArrays a;
  if (a.back.size() < std::size_t(kVertexBatch)) {
    for (int k = 0; k < 3; ++k) {
      a.position[k].resize(kVertexBatch), a.normal[k].resize(kVertexBatch);
      a.color[k].resize(kVertexBatch), a.lit[k].resize(kVertexBatch);
      for (auto& term : a.terms) term[k].resize(kVertexBatch);
    }
    a.back.resize(kVertexBatch);
  }
  return a;
}

}  // namespace

void light_vertices_in_use(const DrawContext& frame, VertexStage& out, WorkerPool& pool) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const std::size_t n = mesh.positions.size();
  const bool two_sided = in.lighting.sides == Sides::two;
  const bool terms = frame.keeps_terms;
  const auto [batch_size, batches] = vertex_batches(n, pool);
  pool.run(batches, [&, batch_size = batch_size](int batch) {
    std::size_t begin = std::size_t(batch) * batch_size;
    std::size_t end = std::min(n, begin + batch_size);
    VertexArrays& a = batch_arrays();
    static thread_local std::vector<std::uint32_t> in_use;
    in_use.reserve(kVertexBatch);  // once per thread: it keeps its capacity
    in_use.clear();
    for (std::size_t v = begin; v < end; ++v)
      if (out.in_use[v]) in_use.push_back(std::uint32_t(v));
    const bool colors = !mesh.colors.empty();
    for (std::size_t i = 0; i < in_use.size(); ++i) {
      const std::uint32_t v = in_use[i];
      for (std::size_t k = 0; k < 3; ++k) {
        a.position[k][i] = mesh.positions[v][k];
        a.normal[k][i] = mesh.normals[v][k];
        if (colors) a.color[k][i] = mesh.colors[v][k];
      }
    }
    light_vertices(frame, out.vertex_material, in_use, Facing::front, a, out.front.data(),
                   terms ? out.front_terms.data() : nullptr);
    if (two_sided)
      light_vertices(frame, out.vertex_material, in_use, Facing::back, a, out.back.data(),
                     terms ? out.back_terms.data() : nullptr);
  });
}

void light_kept_triangles(const DrawContext& frame, SetupStage& out, WorkerPool& pool) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const bool terms = frame.keeps_terms;
  out.flat_color.resize(mesh.triangles.size());
  if (terms) out.flat_terms.resize(mesh.triangles.size());
  // By chunk: a mesh triangle is set up by one chunk, its pieces one after another.
  pool.run(out.chunk_count, [&](int c) {
    const std::span<const TriangleSetup> setups = out.chunks[std::size_t(c)].setups();
    VertexArrays& a = batch_arrays();
    static thread_local std::vector<const TriangleSetup*> batch;  // the first setup of each
    batch.reserve(kVertexBatch);
    batch.clear();
    auto light_batch = [&] {
      light_points(
          frame, batch.size(), [&](std::size_t i) { return batch[i]->material; }, a, terms,
          [&](std::size_t i, const Color& color) { out.flat_color[batch[i]->triangle] = color; },
          [&](std::size_t i, const ShadedTerms& t) { out.flat_terms[batch[i]->triangle] = t; });
      batch.clear();
    };
    for (std::size_t s = 0; s < setups.size(); ++s) {
      if (s > 0 && setups[s].triangle == setups[s - 1].triangle) continue;
      const FlatPoint point = flat_point(mesh, setups[s].triangle);  // as shade_fragment has it
      const std::size_t i = batch.size();
      for (std::size_t k = 0; k < 3; ++k) {
        a.position[k][i] = point.position[k];
        a.normal[k][i] = point.normal[k];
        a.color[k][i] = point.color[k];
      }
      a.back[i] = setups[s].facing == Facing::back ? 1.0f : 0.0f;
      batch.push_back(&setups[s]);
      if (batch.size() == std::size_t(kVertexBatch)) light_batch();
    }
    if (!batch.empty()) light_batch();
  });
}

}  // namespace phong::raster
