// Blended surfaces over a resolved tile (resolve.hpp's blend_tile): the triangles of blended
// materials are left out of coverage (rasterize_tile), then drawn here over the tile's colours,
// back to front, each tested against the opaque surfaces' depth and writing none of its own.
// Over no background, the colours are then made straight (straight_colors).
#include "coverage.hpp"
#include "resolve.hpp"
#include "texturing.hpp"

#include <algorithm>

namespace phong::raster {

namespace {

// A blended triangle binned to the tile, with where it is in the back-to-front order:
// blend_order_depth of its mesh triangle, then the mesh's order (the pieces of a clipped
// triangle share the key and keep the order setup made them in).
struct BlendedTriangle {
  float depth;
  std::uint32_t in_mesh, id;
};

bool drawn_before(const BlendedTriangle& a, const BlendedTriangle& b) {
  if (a.depth != b.depth) return a.depth > b.depth;
  if (a.in_mesh != b.in_mesh) return a.in_mesh < b.in_mesh;
  return a.id < b.id;
}

// One pixel of a blended triangle: its samples inside the triangle and in front of the opaque
// surface there, shaded once at their mean.
struct BlendedFragment {
  std::uint32_t id;
  int px, py, count;
  double x, y;
};

}  // namespace

void blend_tile(const ResolveContext& r) {
  const DrawContext& frame = r.frame;
  static thread_local std::vector<BlendedTriangle> order;
  order.clear();
  const int tile = (r.tile_y / kTileSize) * r.setups.tiles_x + r.tile_x / kTileSize;
  for (int c = 0; c < r.setups.chunk_count; ++c) {
    const SetupStage::Chunk& chunk = r.setups.chunks[std::size_t(c)];
    for (const std::uint32_t place : chunk.bin(tile)) {
      const TriangleSetup& t = chunk.triangles[place];
      if (frame.input.materials[t.material].alpha.mode != AlphaMode::blend) continue;
      const std::uint32_t in_mesh = frame.submission ? frame.submission[t.triangle] : t.triangle;
      order.push_back({blend_order_depth(frame.input.mesh, frame.input.camera, t.triangle), in_mesh,
                       SetupStage::id_of(c, place)});
    }
  }
  if (order.empty()) return;
  std::sort(order.begin(), order.end(), drawn_before);

  const int samples = int(r.offsets.size());
  static thread_local std::vector<BlendedFragment> fragments;
  fragments.clear();
  for (const BlendedTriangle& b : order) {
    const TriangleSetup& t = r.setups.triangle(b.id);
    const int x0 = std::max(t.min_x, r.tile_x), x1 = std::min(t.max_x, r.tile_x1);
    const int y0 = std::max(t.min_y, r.tile_y), y1 = std::min(t.max_y, r.tile_y1);
    for (int py = y0; py <= y1; ++py) {
      for (int px = x0; px <= x1; ++px) {
        const std::size_t base =
            (std::size_t(py - r.tile_y) * kTileSize + std::size_t(px - r.tile_x)) * samples;
        int count = 0;
        std::int64_t sum_x = 0, sum_y = 0;
        for (int s = 0; s < samples; ++s) {
          const std::int64_t X = sample_at(px, r.offsets[s][0]);
          const std::int64_t Y = sample_at(py, r.offsets[s][1]);
          if (!covers(t, X, Y)) continue;
          // GL_LESS against the opaque surfaces; blended ones write no depth.
          if (!PHONG_SIMD_TARGET::depth_is_less(window_depth(t, X, Y), r.buffers.depth[base + s]))
            continue;
          ++count, sum_x += r.offsets[s][0], sum_y += r.offsets[s][1];
        }
        if (count == 0) continue;
        const double n = double(count) * kSubpixel;
        fragments.push_back({b.id, px, py, count, px + double(sum_x) / n, py + double(sum_y) / n});
      }
    }
  }
  if (fragments.empty()) return;

  static thread_local ShadeEntries entries;
  entries.reserve(fragments.size());
  const AddFragment add(r, entries, false, false);
  for (const BlendedFragment& f : fragments) add(f.id, f.x, f.y, float(f.count));
  if (frame.input.settings.shading == ShadingMode::phong)
    shade_phong_entries(frame, entries, false, NormalForm::unit);

  // Over the tile's colour in the order drawn: each fragment covers count / samples of the pixel
  // with its alpha, as blending each sample and then averaging gives where the colour behind is
  // the same at the pixel's samples.
  const float inv_samples = 1.0f / float(samples);
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    const BlendedFragment& f = fragments[i];
    const TriangleSetup& t = r.setups.triangle(f.id);
    const float alpha = std::clamp(surface_alpha(frame, frame.input.materials[t.material],
                                                 r.setups.planes(f.id), float(f.x), float(f.y)),
                                   0.0f, 1.0f);
    const float weight = alpha * float(f.count) * inv_samples;
    Color& behind = r.color.at(f.px, f.py);
    behind = (1 - weight) * behind + weight * entries.color_of(i);
    if (Image* coverage = r.targets.alpha) {
      Color& a = coverage->at(f.px, f.py);
      a = splat<Color>(a.r + weight * (1 - a.r));
    }
  }
}

void straight_colors(const ResolveContext& r) {
  for (int py = r.tile_y; py <= r.tile_y1; ++py)
    for (int px = r.tile_x; px <= r.tile_x1; ++px) {
      const float a = r.targets.alpha->at(px, py).r;
      Color& c = r.color.at(px, py);
      c = a > 0 ? c * (1 / a) : Color{};
    }
}

}  // namespace phong::raster

namespace phong {

float blend_order_depth(const TriangleMesh& mesh, const CameraView& camera,
                        std::uint32_t triangle) {
  const auto& [i, j, k] = mesh.triangles[triangle];
  const Vec3 centroid = (mesh.positions[i] + mesh.positions[j] + mesh.positions[k]) / 3.0f;
  return dot(centroid - camera.eye, normalize_or_zero(camera.target - camera.eye));
}

}  // namespace phong
