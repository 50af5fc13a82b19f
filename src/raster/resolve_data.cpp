// The data-set images of a tile (resolve_tile_data, resolve.hpp): what a pixel's samples cover
// and show, read from the visibility and depth buffers the tile's coverage wrote, rather than
// shaded, and the general resolve's normals turned into eye space.
#include "resolve.hpp"
#include "sample_groups.hpp"

#include <algorithm>
#include <array>

namespace phong::raster {

namespace {

// 1 + the object (or instance) owning mesh triangle `triangle`: first holds each one's first
// triangle.
std::uint32_t id_of_owner(std::span<const std::uint32_t> first, std::uint32_t triangle) {
  if (first.empty()) return 1;
  const auto owner = std::upper_bound(first.begin(), first.end(), triangle);
  return std::uint32_t(owner - first.begin());  // first[0] is 0: at least 1
}

// The value most of a pixel's samples show (0, the background, not counted), of equal counts
// the one seen first; 0 where none. Pixels show few distinct values: a short list is searched.
std::uint32_t most_shown(const std::array<std::uint32_t, kMaxSamples>& values, int samples) {
  std::array<std::uint32_t, kMaxSamples> distinct, counts;
  int n = 0;
  for (int k = 0; k < samples; ++k) {
    if (values[std::size_t(k)] == 0) continue;
    int i = 0;
    while (i < n && distinct[std::size_t(i)] != values[std::size_t(k)]) ++i;
    if (i == n) distinct[std::size_t(n)] = values[std::size_t(k)], counts[std::size_t(n++)] = 0;
    ++counts[std::size_t(i)];
  }
  std::uint32_t best = 0, best_count = 0;
  for (int i = 0; i < n; ++i)
    if (counts[std::size_t(i)] > best_count)
      best = distinct[std::size_t(i)], best_count = counts[std::size_t(i)];
  return best;
}

}  // namespace

void resolve_tile_data(const ResolveContext& r) {
  const ImageTargets& out = r.targets;
  const DrawInput& in = r.frame.input;
  if (out.camera_normal) {
    // The normal image's rotation into eye space: look_at's rows, applied to the average of
    // the covered samples' normals (a background pixel's zero stays zero).
    const Mat4 eye_from_world = view_from_world(in.camera);
    for (int py = r.tile_y; py <= r.tile_y1; ++py)
      for (int px = r.tile_x; px <= r.tile_x1; ++px) {
        const Color& n = out.normal->at(px, py);
        const Vec4 e = eye_from_world * Vec4{n.r, n.g, n.b, 0};
        out.camera_normal->at(px, py) = {e.x, e.y, e.z};
      }
  }
  if (!in.settings.aovs.any_data()) return;
  const int samples = int(r.offsets.size());
  std::array<std::uint32_t, kMaxSamples> objects{}, instances{}, materials{};
  for (int py = r.tile_y; py <= r.tile_y1; ++py)
    for (int px = r.tile_x; px <= r.tile_x1; ++px) {
      const std::size_t base =
          (std::size_t(py - r.tile_y) * kTileSize + std::size_t(px - r.tile_x)) * samples;
      const std::uint32_t* ids = &r.buffers.triangle[base];
      const float* depth = &r.buffers.depth[base];
      int covered = 0;
      float depth_sum = 0;
      for (int k = 0; k < samples; ++k) {
        const auto s = std::size_t(k);
        objects[s] = instances[s] = materials[s] = 0;
        if (ids[k] == kNoTriangle) continue;
        ++covered;
        depth_sum += depth[k];
        const TriangleSetup& t = r.setups.triangle(ids[k]);
        // In a local draw order, t.triangle is its place in that order.
        const std::uint32_t in_mesh =
            r.frame.submission ? r.frame.submission[t.triangle] : t.triangle;
        if (out.object_id) objects[s] = id_of_owner(in.object_first_triangle, in_mesh);
        if (out.instance_id) instances[s] = id_of_owner(in.instance_first_triangle, in_mesh);
        materials[s] = t.material + 1;
      }
      if (out.window_depth)
        out.window_depth->at(px, py) =
            splat<Color>(covered ? depth_sum / float(covered) : kClearDepth);
      if (out.coverage) out.coverage->at(px, py) = splat<Color>(float(covered) / float(samples));
      if (out.object_id) out.object_id->at(px, py) = most_shown(objects, samples);
      if (out.instance_id) out.instance_id->at(px, py) = most_shown(instances, samples);
      if (out.material_id) out.material_id->at(px, py) = most_shown(materials, samples);
    }
}

}  // namespace phong::raster
