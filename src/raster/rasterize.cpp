// One screen tile: coverage and depth per sample for every triangle binned to it (in order),
// then the resolve: each pixel's samples grouped by triangle, each group shaded once at the
// centroid of its samples, weighted by its coverage. Tiles write disjoint pixels.
#include "pipeline.hpp"

#include <limits>

namespace phong::raster {

namespace {

constexpr int kMaxSamples = 64;

struct TileBuffers {
  std::vector<std::uint32_t> triangle;  // per sample: index into SetupStage::triangles
  std::vector<float> depth;
};

// Coverage and depth of one triangle over part of a tile. kOneSample (the pixel centre only)
// is the same loop with the sample loop folded away: chosen per draw, never per pixel.
template <bool kOneSample>
void rasterize_triangle(const TriangleSetup& t, std::uint32_t index, int x0, int y0, int x1,
                        int y1, int tile_x, int tile_y,
                        const std::vector<std::array<int, 2>>& offsets, TileBuffers& buffers) {
  const int samples = kOneSample ? 1 : int(offsets.size());
  std::array<std::array<std::int64_t, 3>, kMaxSamples> offset_e;
  std::array<double, kMaxSamples> offset_z;
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < 3; ++i) offset_e[s][i] = t.a[i] * offsets[s][0] + t.b[i] * offsets[s][1];
    offset_z[s] = t.z_a * offsets[s][0] + t.z_b * offsets[s][1];
  }
  // Edge values live in scalars, not an array, so they stay in registers across the loop.
  const std::int64_t step0 = t.a[0] * kSubpixel, step1 = t.a[1] * kSubpixel,
                     step2 = t.a[2] * kSubpixel;
  const double z_step_x = t.z_a * double(kSubpixel);
  float* depth = buffers.depth.data();
  std::uint32_t* triangle = buffers.triangle.data();
  for (int py = y0; py <= y1; ++py) {
    const std::int64_t X = std::int64_t(x0) * kSubpixel, Y = std::int64_t(py) * kSubpixel;
    std::int64_t e0 = t.a[0] * X + t.b[0] * Y + t.c[0] + t.bias[0];
    std::int64_t e1 = t.a[1] * X + t.b[1] * Y + t.c[1] + t.bias[1];
    std::int64_t e2 = t.a[2] * X + t.b[2] * Y + t.c[2] + t.bias[2];
    double z_row = t.z_a * double(X) + t.z_b * double(Y) + t.z_c;
    if constexpr (kOneSample) {
      e0 += offset_e[0][0], e1 += offset_e[0][1], e2 += offset_e[0][2];
      z_row += offset_z[0];
    }
    std::size_t base = (std::size_t(py - tile_y) * kTileSize + (x0 - tile_x)) * samples;
    for (int px = x0; px <= x1; ++px) {
      if constexpr (kOneSample) {
        if ((e0 | e1 | e2) >= 0) {
          float z = float(z_row);
          if (z < depth[base]) depth[base] = z, triangle[base] = index;
        }
      } else {
        for (int s = 0; s < samples; ++s) {
          if (((e0 + offset_e[s][0]) | (e1 + offset_e[s][1]) | (e2 + offset_e[s][2])) < 0) continue;
          float z = float(z_row + offset_z[s]);
          std::size_t k = base + s;
          if (z < depth[k]) depth[k] = z, triangle[k] = index;
        }
      }
      e0 += step0, e1 += step1, e2 += step2;
      z_row += z_step_x;
      base += samples;
    }
  }
}

struct SampleGroup {
  std::uint32_t triangle;
  int count;
  int sum_x, sum_y;  // of the samples' offsets, 1/256 pixel
};

struct Accumulated {
  Color color, emissive, ambient, diffuse, specular;
  Vec3 normal;
  float depth = 0;
};

struct ResolveContext {
  const FrameContext& frame;
  const VertexStage& vertices;
  const SetupStage& setups;
  const ImageTargets& targets;
  const std::vector<std::array<int, 2>>& offsets;
  const TileBuffers& buffers;
  int tile_x, tile_y, tile_x1, tile_y1;
};

// Shades each pixel once per triangle it shows. kOneSample: the pixel centre is the only
// sample, so a pixel is its triangle's colour or the background, with no grouping or weights.
template <bool kOneSample>
void resolve_tile(const ResolveContext& r) {
  const RenderSettings& settings = r.frame.input.settings;
  const int samples = kOneSample ? 1 : int(r.offsets.size());
  const bool want_terms = settings.aovs.any_term();
  const FragmentParts parts = settings.shading == ShadingMode::phong || settings.aovs.normal
                                  ? FragmentParts::surface
                                  : FragmentParts::weights;
  const bool flat = settings.shading == ShadingMode::flat;
  std::uint32_t cached_triangle = kNoTriangle;  // flat: one colour per triangle
  Color cached_color;
  ShadedTerms cached_terms{};
  auto shade = [&](const TriangleSetup& t, double x, double y, ShadedTerms& terms, Fragment& f) {
    f = interpolate_fragment(r.frame, t, x, y, parts);
    if (flat && t.triangle == cached_triangle) {
      terms = cached_terms;
      return cached_color;
    }
    Color c = shade_fragment(r.frame, r.vertices, t, f, want_terms ? &terms : nullptr);
    if (flat) cached_triangle = t.triangle, cached_color = c, cached_terms = terms;
    return c;
  };
  const ImageTargets& out = r.targets;
  std::array<SampleGroup, kMaxSamples> groups;
  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    for (int px = r.tile_x; px <= r.tile_x1; ++px) {
      std::size_t base = (std::size_t(py - r.tile_y) * kTileSize + (px - r.tile_x)) * samples;
      if constexpr (kOneSample) {
        std::uint32_t id = r.buffers.triangle[base];
        ShadedTerms terms;
        Fragment f;
        Color c = settings.background;
        if (id != kNoTriangle) c = shade(r.setups.triangles[id], px + 0.5, py + 0.5, terms, f);
        out.color->at(px, py) = c;
        if (out.emissive) out.emissive->at(px, py) = terms.emissive;
        if (out.ambient) out.ambient->at(px, py) = terms.ambient;
        if (out.diffuse) out.diffuse->at(px, py) = terms.diffuse;
        if (out.specular) out.specular->at(px, py) = terms.specular;
        if (out.normal) out.normal->at(px, py) = {f.normal.x, f.normal.y, f.normal.z};
        if (out.depth) out.depth->at(px, py) = splat<Color>(f.view_depth);
        continue;
      }
      int group_count = 0, covered = 0;
      for (int s = 0; s < samples; ++s) {
        std::uint32_t id = r.buffers.triangle[base + s];
        if (id == kNoTriangle) continue;
        ++covered;
        int g = 0;
        while (g < group_count && groups[g].triangle != id) ++g;
        if (g == group_count) groups[group_count++] = {id, 0, 0, 0};
        groups[g].count++;
        groups[g].sum_x += r.offsets[s][0];
        groups[g].sum_y += r.offsets[s][1];
      }
      Accumulated acc;
      for (int g = 0; g < group_count; ++g) {
        const TriangleSetup& t = r.setups.triangles[groups[g].triangle];
        double x = px + double(groups[g].sum_x) / (double(groups[g].count) * kSubpixel);
        double y = py + double(groups[g].sum_y) / (double(groups[g].count) * kSubpixel);
        ShadedTerms terms{};
        Fragment f;
        Color c = shade(t, x, y, terms, f);
        float weight = float(groups[g].count);
        acc.color += weight * c;
        if (want_terms) {
          acc.emissive += weight * terms.emissive;
          acc.ambient += weight * terms.ambient;
          acc.diffuse += weight * terms.diffuse;
          acc.specular += weight * terms.specular;
        }
        acc.normal += weight * f.normal;
        acc.depth += weight * f.view_depth;
      }
      const float inv_samples = 1.0f / float(samples);
      acc.color += float(samples - covered) * settings.background;
      out.color->at(px, py) = acc.color * inv_samples;
      if (out.emissive) out.emissive->at(px, py) = acc.emissive * inv_samples;
      if (out.ambient) out.ambient->at(px, py) = acc.ambient * inv_samples;
      if (out.diffuse) out.diffuse->at(px, py) = acc.diffuse * inv_samples;
      if (out.specular) out.specular->at(px, py) = acc.specular * inv_samples;
      // Normal and depth are averaged over the covered samples only: a half-covered edge pixel
      // has the surface's depth, not half of it.
      float inv_covered = covered ? 1.0f / float(covered) : 0.0f;
      if (out.normal) {
        Vec3 n = acc.normal * inv_covered;
        out.normal->at(px, py) = {n.x, n.y, n.z};
      }
      if (out.depth) out.depth->at(px, py) = splat<Color>(acc.depth * inv_covered);
    }
  }
}

}  // namespace

void rasterize_tile(const FrameContext& frame, const VertexStage& vertices,
                    const SetupStage& setups, int tile, const ImageTargets& targets) {
  const RenderSettings& settings = frame.input.settings;
  static thread_local std::vector<std::array<int, 2>> offsets;
  static thread_local int offsets_for = 0;
  if (offsets_for != settings.samples) {
    offsets = sample_offsets(settings.samples);
    offsets_for = settings.samples;
  }
  const int samples = int(offsets.size());
  const int tile_x = (tile % setups.tiles_x) * kTileSize;
  const int tile_y = (tile / setups.tiles_x) * kTileSize;
  const int tile_x1 = std::min(tile_x + kTileSize, frame.viewport.width) - 1;
  const int tile_y1 = std::min(tile_y + kTileSize, frame.viewport.height) - 1;

  static thread_local TileBuffers buffers;
  const std::size_t tile_samples = std::size_t(kTileSize) * kTileSize * samples;
  buffers.triangle.assign(tile_samples, kNoTriangle);
  buffers.depth.assign(tile_samples, 1.0f);  // glClearDepth(1) with GL_LESS

  for (std::uint32_t index : setups.bins[tile]) {
    const TriangleSetup& t = setups.triangles[index];
    int x0 = std::max(t.min_x, tile_x), x1 = std::min(t.max_x, tile_x1);
    int y0 = std::max(t.min_y, tile_y), y1 = std::min(t.max_y, tile_y1);
    if (x0 > x1 || y0 > y1) continue;
    if (samples == 1)
      rasterize_triangle<true>(t, index, x0, y0, x1, y1, tile_x, tile_y, offsets, buffers);
    else
      rasterize_triangle<false>(t, index, x0, y0, x1, y1, tile_x, tile_y, offsets, buffers);
  }

  const ResolveContext context{frame, vertices, setups, targets, offsets, buffers, tile_x, tile_y,
                                tile_x1, tile_y1};
  if (samples == 1)
    resolve_tile<true>(context);
  else
    resolve_tile<false>(context);
}

}  // namespace phong::raster
