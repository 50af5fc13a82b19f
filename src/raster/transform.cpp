// Vertex stage: clip-space positions, and for Gouraud shading the lit colour of every vertex.
#include "parallel.hpp"
#include "pipeline.hpp"

#include <cmath>
#include <numbers>

namespace phong::raster {

FrameContext make_frame_context(const DrawInput& input) {
  const CameraView& c = input.camera;
  Mat4 clip_from_world = clip_from_view(c, input.settings.width, input.settings.height) *
                         view_from_world(c);
  return {input, clip_from_world, {input.settings.width, input.settings.height}, eye_of(c)};
}

namespace {

constexpr int kVertexBatch = 16384;

// Each vertex belongs to one material: assembly splits vertices shared across materials.
std::vector<std::uint32_t> material_of_vertices(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> material(mesh.positions.size(), 0);
  if (mesh.triangle_materials.empty()) return material;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t]) material[v] = mesh.triangle_materials[t];
  return material;
}

}  // namespace

void transform_vertices(const FrameContext& frame, VertexStage& out, WorkerPool& pool) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const std::size_t n = mesh.positions.size();
  out.clip.resize(n);
  // Per-vertex colours: Gouraud, and flat shading from OpenGL's provoking vertex.
  const bool per_vertex_colors = in.settings.shading == ShadingMode::gouraud ||
                       (in.settings.shading == ShadingMode::flat && in.lighting.flat == FlatSource::last_vertex);
  const bool two_sided = in.lighting.sides == Sides::two;
  const bool terms = per_vertex_colors && in.settings.aovs.any_term();
  std::vector<std::uint32_t> vertex_material;
  if (per_vertex_colors) {
    vertex_material = material_of_vertices(mesh);
    out.front.resize(n);
    if (two_sided) out.back.resize(n);
    if (terms) {
      out.front_terms.resize(n);
      if (two_sided) out.back_terms.resize(n);
    }
  }
  const Eye eye = frame.eye();
  int batches = int((n + kVertexBatch - 1) / kVertexBatch);
  pool.run(batches, [&](int batch) {
    std::size_t begin = std::size_t(batch) * kVertexBatch;
    std::size_t end = std::min(n, begin + kVertexBatch);
    for (std::size_t v = begin; v < end; ++v) {
      out.clip[v] = transform_point(frame.clip_from_world, mesh.positions[v]);
      if (!per_vertex_colors) continue;
      const SurfaceMaterial& sm = in.materials[vertex_material[v]];
      Material m = sm.material;
      if (sm.vertex_colors == VertexColors::ambient_and_diffuse && !mesh.colors.empty())
        m.ambient = m.diffuse = mesh.colors[v];
      SurfacePoint p{mesh.positions[v], mesh.normals[v], Facing::front};
      out.front[v] = lighting_with_terms(p, eye, m, in.lights, in.lighting,
                                         terms ? &out.front_terms[v] : nullptr);
      out.front[v] = finish_color(out.front[v], in.lighting);
      if (two_sided) {
        p.facing = Facing::back;
        out.back[v] = finish_color(lighting_with_terms(p, eye, m, in.lights, in.lighting,
                                                       terms ? &out.back_terms[v] : nullptr),
                                   in.lighting);
      }
    }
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
