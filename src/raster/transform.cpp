// Vertex stage: clip-space positions, and for Gouraud shading the lit colour of each vertex
// of the triangles that setup kept.
#include "parallel.hpp"
#include "pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <utility>

namespace phong::raster {

DrawContext make_draw_context(const DrawInput& input, DrawPurpose use) {
  const CameraView& c = input.camera;
  Mat4 clip_from_world = clip_from_view(c, input.settings.width, input.settings.height) *
                         view_from_world(c);
  const RenderSettings& s = input.settings;
  const bool all = use == DrawPurpose::probe;
  PlaneLayout layout;
  int slots = 0;
  auto take = [&](bool wanted, int& slot) {
    if (wanted) slot = slots, slots += 3;
  };
  const bool phong = s.shading == ShadingMode::phong, gouraud = s.shading == ShadingMode::gouraud;
  bool vertex_colors = false;
  for (const SurfaceMaterial& m : input.materials)
    vertex_colors |= takes_vertex_colors(m, input.mesh);
  take(all || phong, layout.position);
  take(all || phong || s.aovs.normal, layout.normal);
  take(all || gouraud || (phong && vertex_colors), layout.color);
  take(all || (gouraud && s.aovs.any_term()), layout.weights);
  layout.stride = 5 + 3 * slots;
  const Viewport viewport = sampled_viewport(s.width, s.height, sample_offsets(s.samples));
  const LightingKernel& kernel = lighting_kernel(s.simd);
  return {input, clip_from_world, viewport, eye_of(c), &kernel, &raster_lanes(kernel.target), layout, use};
}

Viewport sampled_viewport(int width, int height, const std::vector<std::array<int, 2>>& offsets) {
  Viewport viewport{width, height};
  viewport.sample_min_x = viewport.sample_min_y = int(kSubpixel);
  viewport.sample_max_x = viewport.sample_max_y = -1;
  for (const auto& [x, y] : offsets) {
    viewport.sample_min_x = std::min(viewport.sample_min_x, x);
    viewport.sample_max_x = std::max(viewport.sample_max_x, x);
    viewport.sample_min_y = std::min(viewport.sample_min_y, y);
    viewport.sample_max_y = std::max(viewport.sample_max_y, y);
  }
  return viewport;
}

namespace {

// Batches of vertices: about 8 per worker, so that the workers finish together, of at most
// kVertexBatch (the size of a worker's arrays for the lighting kernel) and at least 1024.
constexpr int kVertexBatch = 4096, kSmallestVertexBatch = 1024;

// Each vertex belongs to one material: assembly splits vertices shared across materials.
void material_of_vertices(const TriangleMesh& mesh, std::vector<std::uint32_t>& material) {
  material.assign(mesh.positions.size(), 0);
  if (mesh.triangle_materials.empty()) return;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t]) material[v] = mesh.triangle_materials[t];
}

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
      if (takes_vertex_colors(sm, mesh))
        points.color[k] = a.color[k].data() + run;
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

// Batches of n vertices (their size, and how many): about 8 per worker.
std::pair<std::size_t, int> vertex_batches(std::size_t n, const WorkerPool& pool) {
  const std::size_t per_worker = 8 * std::size_t(pool.threads());
  const std::size_t batch_size = std::clamp((n + per_worker - 1) / per_worker,
                                            std::size_t(kSmallestVertexBatch), std::size_t(kVertexBatch));
  return {batch_size, int((n + batch_size - 1) / batch_size)};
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
  const bool terms = per_vertex_colors && in.settings.aovs.any_term();
  if (per_vertex_colors) {
    // Built once per mesh: a Renderer drawing the same mesh again reuses it.
    VertexStage::MeshKey key{mesh.positions.data(), mesh.positions.size(), mesh.triangles.data(),
                             mesh.triangles.size(), mesh.triangle_materials.data(),
                             mesh.triangle_materials.size()};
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
      std::fill(out.in_use.begin() + std::ptrdiff_t(begin), out.in_use.begin() + std::ptrdiff_t(end), 0);
  });
}

void light_vertices_in_use(const DrawContext& frame, VertexStage& out, WorkerPool& pool) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const std::size_t n = mesh.positions.size();
  const bool two_sided = in.lighting.sides == Sides::two;
  const bool terms = in.settings.aovs.any_term();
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
  const bool terms = in.settings.aovs.any_term();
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

namespace phong {

Eye eye_of(const CameraView& camera) {
  return {camera.eye, normalize_or_zero(camera.eye - camera.target)};
}

Mat4 view_from_world(const CameraView& camera) {
  return look_at(camera.eye, camera.target, camera.up);
}

Mat4 clip_from_view(const CameraView& camera, int width, int height) {
  float fov = camera.fov_y_deg * std::numbers::pi_v<float> / 180;
  return perspective(fov, float(width) / float(height), camera.near, camera.far);
}

}  // namespace phong
