// The frame: vertex stage, setup and binning, then tiles on worker threads.
#include "coverage.hpp"
#include "parallel.hpp"
#include "pipeline.hpp"
#include "resolve.hpp"
#include "texturing.hpp"

#include <algorithm>
#include <chrono>

namespace phong {

using namespace raster;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct Renderer::Buffers {
  VertexStage vertices;
  SetupStage setups;
  LocalOrder order;
  RenderOutput out;
  std::unique_ptr<WorkerPool> pool;  // kept between frames; remade if the thread count changes
};

Renderer::Renderer() : buffers_(std::make_unique<Buffers>()) {}
Renderer::~Renderer() = default;

const RenderOutput& Renderer::render(const DrawInput& input, const ProgressCallback& progress,
                                     const StopCheck& stop) {
  const RenderSettings& s = input.settings;
  const int threads = s.threads > 0 ? s.threads : default_render_threads(input);
  if (!buffers_->pool || buffers_->pool->threads() != threads)
    buffers_->pool = std::make_unique<WorkerPool>(threads);
  WorkerPool& pool = *buffers_->pool;
  const TriangleMesh* local = local_mesh_for(input.mesh, buffers_->order, pool);
  const DrawInput local_input{local ? *local : input.mesh,
                              input.materials,
                              input.lights,
                              input.lighting,
                              input.camera,
                              input.settings,
                              input.object_first_triangle,
                              input.instance_first_triangle};
  DrawContext frame = make_draw_context(local_input);
  if (local) frame.submission = buffers_->order.triangle_of.data();
  RenderOutput& out = buffers_->out;
  out.stats = {};
  out.stats.threads = threads;
  out.stats.triangles_in = input.mesh.triangles.size();
  out.stats.local_order = local != nullptr;
  out.stats.simd = frame.kernel->target;

  VertexStage& vertices = buffers_->vertices;
  SetupStage& setups = buffers_->setups;
  out.stats.seconds_vertices = run_vertex_stage(frame, vertices, pool);
  auto start = std::chrono::steady_clock::now();
  plan_bands(frame, vertices, setups, pool);
  out.stats.bands = setups.bands.count();
  out.stats.seconds_setup = seconds_since(start);

  start = std::chrono::steady_clock::now();
  // Every pixel of every image is written by its tile, so reused images need no clearing.
  auto prepare = [&](Image& image) {
    if (image.width != s.width || image.height != s.height)
      image = Image::unfilled(s.width, s.height);
  };
  if (s.color_format == ColorFormat::linear_float) {
    prepare(out.color);
    out.color8 = {};
  } else {
    out.color = {};
    if (out.color8.width != s.width || out.color8.height != s.height)
      out.color8 = Image8::unfilled(s.width, s.height);
  }
  auto make = [&](bool wanted, std::optional<Image>& image) -> Image* {
    if (!wanted) {
      image.reset();
      return nullptr;
    }
    if (!image) image.emplace();
    prepare(*image);
    return &*image;
  };
  auto make_ids = [&](bool wanted, std::optional<IdImage>& image) -> IdImage* {
    if (!wanted) {
      image.reset();
      return nullptr;
    }
    if (!image || image->width != s.width || image->height != s.height)
      image = IdImage::unfilled(s.width, s.height);
    return &*image;
  };
  const bool float_color = s.color_format == ColorFormat::linear_float;
  ImageTargets targets{float_color ? &out.color : nullptr,
                       float_color ? nullptr : &out.color8,
                       make(s.aovs.emissive, out.emissive),
                       make(s.aovs.ambient, out.ambient),
                       make(s.aovs.diffuse, out.diffuse),
                       make(s.aovs.specular, out.specular),
                       make(s.aovs.normal || s.aovs.camera_normal, out.normal),
                       make(s.aovs.depth, out.depth),
                       make(s.aovs.uv, out.uv),
                       make(s.aovs.albedo, out.albedo),
                       make(s.aovs.window_depth, out.window_depth),
                       make(s.aovs.coverage, out.coverage),
                       make(s.aovs.camera_normal, out.camera_normal),
                       make_ids(s.aovs.object_id, out.object_id),
                       make_ids(s.aovs.instance_id, out.instance_id),
                       make_ids(s.aovs.material_id, out.material_id)};
  if (s.color_format == ColorFormat::srgb8) targets.color8_encoding = ColorEncoding::srgb;
  targets.alpha = make(s.transparent_background, out.alpha);
  out.stats.seconds_raster = seconds_since(start);

  const int tiles_x = (frame.viewport.width + kTileSize - 1) / kTileSize;
  const int tiles = tiles_x * ((frame.viewport.height + kTileSize - 1) / kTileSize);
  int tiles_before = 0;  // drawn in the bands before
  std::function<bool(int)> on_wait;
  auto reported = std::chrono::steady_clock::now();
  if (progress || stop)
    on_wait = [&](int done) {
      if (progress &&
          std::chrono::steady_clock::now() - reported >= std::chrono::milliseconds(100)) {
        progress(tiles_before + done, tiles);
        reported = std::chrono::steady_clock::now();
      }
      return !(stop && stop());
    };
  for (int band = 0; band < setups.bands.count() && !out.stats.cancelled; ++band) {
    setups.bands.current = band;
    const GeometryTimes geometry = set_up_band(frame, vertices, setups, pool);
    out.stats.seconds_vertices += geometry.vertices;
    out.stats.seconds_setup += geometry.setup;
    out.stats.triangles_drawn += setups.triangles_beginning_here();
    start = std::chrono::steady_clock::now();
    const int first = setups.bands.first_tile(tiles_x);
    const int end = setups.bands.end_tile(tiles_x, setups.tiles_y);
    out.stats.cancelled = !pool.run(
        end - first, [&](int k) { rasterize_tile(frame, vertices, setups, first + k, targets); },
        on_wait);
    tiles_before += end - first;
    out.stats.seconds_raster += seconds_since(start);
  }
  if (progress && !out.stats.cancelled) progress(tiles, tiles);
  if (!s.aovs.normal) out.normal.reset();  // made for camera_normal only
  return out;
}

void Renderer::forget_meshes() {
  buffers_->vertices.vertex_material_of = {};
  buffers_->order.of = {};
}

RenderOutput Renderer::release_output() {
  RenderOutput out = std::move(buffers_->out);
  buffers_->out = {};  // sizes and all: the next frame makes its images again
  return out;
}

RenderOutput render(const DrawInput& input, const ProgressCallback& progress,
                    const StopCheck& stop) {
  Renderer renderer;
  renderer.render(input, progress, stop);
  return renderer.release_output();
}

PixelProbe probe_pixel(const DrawInput& input, int x, int y) {
  DrawContext frame = make_draw_context(input, DrawPurpose::probe);
  WorkerPool inline_pool(1);
  VertexStage vertices;
  SetupStage setups;
  run_geometry(frame, vertices, setups, inline_pool);
  // The pixel centre, as a 1-sample render tests it: same fill rule, same depth test order.
  const std::int64_t X = sample_at(x, kSubpixel / 2), Y = sample_at(y, kSubpixel / 2);
  float nearest = 1.0f;
  const TriangleSetup* hit = nullptr;
  std::uint32_t hit_id = 0;
  std::vector<float> blended;  // the depths of the blended triangles covering the centre
  for (int c = 0; c < setups.chunk_count; ++c)
    for (std::size_t i = 0; i < setups.chunks[std::size_t(c)].count; ++i) {
      const TriangleSetup& t = setups.chunks[std::size_t(c)].triangles[i];
      if (x < t.min_x || x > t.max_x || y < t.min_y || y > t.max_y || !covers(t, X, Y)) continue;
      float z = window_depth(t, X, Y);
      const SurfaceMaterial& m = input.materials[t.material];
      const std::uint32_t id = SetupStage::id_of(c, i);
      if (m.alpha.mode == AlphaMode::blend) {
        blended.push_back(z);
        continue;
      }
      if (m.alpha.mode == AlphaMode::mask && !AlphaTest{frame, m, setups.planes(id)}.passes(x, y))
        continue;
      if (z < nearest) nearest = z, hit = &t, hit_id = id;
    }
  PixelProbe probe;
  probe.blended_in_front =
      int(std::count_if(blended.begin(), blended.end(), [&](float z) { return z < nearest; }));
  if (!hit) return probe;
  Fragment f = fragment_at(frame, *hit, setups.planes(hit_id), float(x) + 0.5f, float(y) + 0.5f);
  probe.covered = true;
  probe.triangle = hit->triangle;
  probe.barycentric = f.weights;
  probe.position = f.position;
  probe.normal = f.normal;
  probe.uv = f.uv;
  probe.facing = hit->facing;
  probe.depth = nearest;
  probe.material = {material_at(*f.material, input.mesh, f.vertex_color),
                    f.material->vertex_colors,
                    {},
                    f.material->alpha};
  probe.alpha =
      surface_alpha(frame, *f.material, setups.planes(hit_id), float(x) + 0.5f, float(y) + 0.5f);
  const MapSamples samples =
      map_samples(frame, *f.material, setups.planes(hit_id), float(x) + 0.5f, float(y) + 0.5f);
  const MapTexels texels = texels_of(samples);
  for (MapSlot slot : kMapSlots)
    if (const auto& sample = samples[slot])
      probe.maps[slot] =
          MapProbe{f.material->maps[slot].source, sample->st, sample->lod, sample->texel};
  const PixelMapSamples pixel_samples = pixel_map_samples(frame, *f.material, setups.planes(hit_id),
                                                          float(x) + 0.5f, float(y) + 0.5f);
  for (PixelMap m : kPixelMaps)
    if (const auto& sample = pixel_samples[m])
      probe.pixel_maps[m] =
          MapProbe{f.material->maps.pixel[m].source, sample->st, sample->lod, sample->texel};
  probe.material.material =
      frame.pixel_maps && f.material->maps.pixel.any()
          ? material_at_pixel(probe.material.material, *f.material, texels,
                              texels_of(pixel_samples), input.lighting.texturing)
          : material_before_lighting(probe.material.material, texels, input.lighting.texturing);
  if (const auto normal = normal_map_sample(frame, *f.material, setups.planes(hit_id),
                                            float(x) + 0.5f, float(y) + 0.5f)) {
    probe.normal_map =
        MapProbe{f.material->maps.normal.source, normal->st, normal->lod, normal->texel};
    probe.normal = mapped_normal(f.normal, f.tangent, f.bitangent, normal->texel.color,
                                 f.material->maps.normal_strength);
  }
  // Flat and Gouraud colours as the resolve makes them (resolve_general.cpp).
  const bool mapped = frame.samples_maps && f.material->maps.reflectance_maps();
  auto vertex_or_triangle_color = [&] {
    const bool with_terms = mapped && frame.keeps_terms;
    ShadedTerms terms{};
    Color c = shade_fragment(frame, vertices, *hit, f, with_terms ? &terms : nullptr);
    if (mapped) texture_lit_color(input.lighting, texels, c, with_terms ? &terms : nullptr);
    return c;
  };
  if (input.settings.shading == ShadingMode::gouraud) {
    const auto& tri = input.mesh.triangles[hit->triangle];
    bool back = hit->facing == Facing::back && !vertices.back.empty();
    for (int i = 0; i < 3; ++i)
      probe.vertex_colors[i] = (back ? vertices.back : vertices.front)[tri[i]];
    probe.gouraud = vertex_or_triangle_color();
  }
  if (input.settings.shading == ShadingMode::flat) probe.flat = vertex_or_triangle_color();
  return probe;
}

int default_render_threads(const DrawInput& input) {
  const RenderSettings& s = input.settings;
  const std::int64_t samples = std::int64_t(s.width) * s.height * std::max(s.samples, 1);
  return samples < kThreadedSamples ? 1 : raster::resolve_thread_count(0);
}

bool select_aov(AovSelection& selection, std::string_view name) {
  for (const AovSlot& slot : kAovSlots)
    if (name == slot.name) {
      selection.*slot.selected = true;
      return true;
    }
  return false;
}

}  // namespace phong
