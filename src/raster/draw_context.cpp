// One draw's constants (DrawContext): the camera's matrices, the viewport and its sample extent,
// which attribute planes the frame interpolates, and the SIMD target's kernels.
#include "pipeline.hpp"
#include "texturing.hpp"
#include "vertex_colors.hpp"

#include <algorithm>
#include <numbers>

namespace phong::raster {

DrawContext make_draw_context(const DrawInput& input, DrawPurpose use) {
  const CameraView& c = input.camera;
  Mat4 clip_from_world =
      clip_from_view(c, input.settings.width, input.settings.height) * view_from_world(c);
  const RenderSettings& s = input.settings;
  const bool all = use == DrawPurpose::probe;
  PlaneLayout layout;
  int slots = 0;
  auto take = [&](bool wanted, int& slot, int planes = 3) {
    if (wanted) slot = slots, slots += planes;
  };
  const bool phong = s.shading == ShadingMode::phong, gouraud = s.shading == ShadingMode::gouraud;
  bool vertex_colors = false;
  for (const SurfaceMaterial& m : input.materials)
    vertex_colors |= takes_vertex_colors(m, input.mesh);
  take(all || phong, layout.position);
  take(all || phong || s.aovs.normal || s.aovs.camera_normal, layout.normal);
  take(all || gouraud || (phong && vertex_colors), layout.color);
  const bool maps = frame_samples_maps(input);
  bool scales_terms = false;  // a map other than a diffuse one: its texel meets only its term
  for (const SurfaceMaterial& m : input.materials)
    scales_terms = scales_terms || m.maps.scales_terms();
  const bool parts = maps && (scales_terms || splits_textured_color(input.lighting));
  const bool keeps_terms = s.aovs.any_term() || (parts && !phong);
  take(all || (gouraud && keeps_terms), layout.weights);
  // Alpha: where a material is not opaque, its fragments are tested or blended (SurfaceAlpha).
  bool any_mask = false, any_blend = false, opacity_maps = false;
  for (const SurfaceMaterial& m : input.materials) {
    any_mask = any_mask || m.alpha.mode == AlphaMode::mask;
    any_blend = any_blend || m.alpha.mode == AlphaMode::blend;
    opacity_maps = opacity_maps || (m.alpha.mode != AlphaMode::opaque && m.maps.opacity);
  }
  take((all || maps || opacity_maps || s.aovs.uv) && !input.mesh.uvs.empty(), layout.uv, 2);
  take((all || any_mask || any_blend) && !input.mesh.vertex_alphas.empty(), layout.vertex_alpha, 1);
  bool second_set = false;  // a map on the second uv set
  for (const SurfaceMaterial& m : input.materials)
    second_set = second_set || m.maps.any_on_uv_set(1);
  take((all || ((maps || opacity_maps) && second_set)) && !input.mesh.second_uvs.empty(),
       layout.second_uv, 2);
  // A normal map needs the vertices' tangent frames, from their normals and uvs.
  bool normal_maps = false;
  for (const SurfaceMaterial& m : input.materials) normal_maps = normal_maps || bool(m.maps.normal);
  const std::size_t vertices = input.mesh.positions.size();
  if (phong && normal_maps && input.mesh.uvs.size() == vertices &&
      input.mesh.normals.size() == vertices) {
    take(true, layout.tangent);
    take(true, layout.bitangent);
  }
  layout.stride = 5 + 3 * slots;
  std::vector<std::array<int, 2>> offsets = sample_offsets(s.samples);
  const Viewport viewport = sampled_viewport(s.width, s.height, offsets);
  const LightingKernel& kernel = lighting_kernel(s.simd);
  DrawContext frame{
      input, clip_from_world, viewport, eye_of(c), &kernel, &raster_lanes(kernel.target), layout,
      use};
  frame.samples_maps = maps;
  frame.keeps_terms = keeps_terms;
  frame.alpha_tests = any_mask;
  frame.blends = any_blend;
  frame.pixel_maps = frame_has_pixel_maps(input);
  frame.offsets = std::move(offsets);
  return frame;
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

}  // namespace phong::raster

namespace phong {

Eye eye_of(const CameraView& camera) {
  return {camera.eye, normalize_or_zero(camera.eye - camera.target)};
}

Mat4 view_from_world(const CameraView& camera) {
  return look_at(camera.eye, camera.target, camera.up);
}

Mat4 clip_from_view(const CameraView& camera, int width, int height) {
  const float aspect = float(width) / float(height);
  if (camera.projection == Projection::orthographic)
    return orthographic(camera.ortho_height, aspect, camera.near, camera.far);
  float fov = camera.fov_y_deg * std::numbers::pi_v<float> / 180;
  return perspective(fov, aspect, camera.near, camera.far);
}

}  // namespace phong
