// Setup of every triangle (clipping those that cross the frustum) and binning into tiles.
#include "parallel.hpp"
#include "pipeline.hpp"

#include <algorithm>

namespace phong::raster {

namespace {

// Chunks of consecutive triangles: about 8 per worker, so that the workers finish together,
// and between these sizes (a chunk's triangles are numbered in 16 bits, up to 7 pieces each).
constexpr std::size_t kSmallestSetupChunk = 1024, kLargestSetupChunk = 8192;

void setup_one(const FrameContext& frame, const VertexStage& vertices, std::uint32_t index,
               StageBuffer<TriangleSetup>& out, StageBuffer<float>& planes) {
  const auto& tri = frame.input.mesh.triangles[index];
  const CullMode cull = frame.input.settings.cull;
  SetupCorners corners_of_last;
  auto keep = [&](bool set_up) {
    if (!set_up) {
      out.pop_back();
      return;
    }
    planes.resize(planes.size() + std::size_t(frame.planes.stride));
    setup_planes(frame, vertices, out.back(), corners_of_last,
                 planes.data() + planes.size() - frame.planes.stride);
  };
  // Most triangles lie inside the view volume: set up from the vertices' own screen positions,
  // with no polygon to build (clip_triangle would return the same three corners).
  if ((vertices.outcode[tri[0]] | vertices.outcode[tri[1]] | vertices.outcode[tri[2]]) == 0) {
    static constexpr std::array<std::array<float, 3>, 3> kCorners{
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    keep(setup_triangle({vertices.screen[tri[0]], vertices.screen[tri[1]], vertices.screen[tri[2]]},
                        kCorners, index, frame.viewport, cull, out.emplace_back(), corners_of_last));
    return;
  }
  std::array<ClipVertex, 3> corners{ClipVertex{vertices.clip[tri[0]], {1, 0, 0}},
                                    ClipVertex{vertices.clip[tri[1]], {0, 1, 0}},
                                    ClipVertex{vertices.clip[tri[2]], {0, 0, 1}}};
  auto emit = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    keep(setup_triangle(a, b, c, index, frame.viewport, cull, out.emplace_back(), corners_of_last));
  };
  ClipPolygon polygon;
  clip_triangle(corners, polygon);
  for (int i = 1; i + 1 < polygon.count; ++i)
    emit(polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1]);
}

}  // namespace

void setup_triangles(const FrameContext& frame, const VertexStage& vertices, SetupStage& out,
                     WorkerPool& pool) {
  const std::size_t n = frame.input.mesh.triangles.size();
  static_assert(kLargestSetupChunk * 7 <= (std::size_t(1) << SetupStage::kPlaceBits));
  const std::size_t per_worker = 8 * std::size_t(pool.threads());
  const std::size_t chunk_size =
      std::clamp((n + per_worker - 1) / per_worker, kSmallestSetupChunk, kLargestSetupChunk);
  const int chunks = int((n + chunk_size - 1) / chunk_size);
  out.chunk_count = chunks;
  if (out.chunks.size() < std::size_t(chunks)) out.chunks.resize(std::size_t(chunks));
  out.tiles_x = (frame.viewport.width + kTileSize - 1) / kTileSize;
  out.tiles_y = (frame.viewport.height + kTileSize - 1) / kTileSize;
  out.plane_stride = std::size_t(frame.planes.stride);
  const std::size_t tiles = std::size_t(out.tiles_x) * out.tiles_y;
  pool.run(chunks, [&](int c) {
    SetupStage::Chunk& chunk = out.chunks[std::size_t(c)];
    std::size_t begin = std::size_t(c) * chunk_size, end = std::min(n, begin + chunk_size);
    chunk.triangles.clear();
    chunk.triangles.reserve(end - begin);
    chunk.planes.clear();
    chunk.planes.reserve((end - begin) * out.plane_stride);
    for (std::size_t i = begin; i < end; ++i)
      setup_one(frame, vertices, std::uint32_t(i), chunk.triangles, chunk.planes);
    chunk.bins.resize(tiles);
    for (auto& bin : chunk.bins) bin.clear();
    for (std::size_t i = 0; i < chunk.triangles.size(); ++i) {
      const TriangleSetup& t = chunk.triangles[i];
      for (int ty = t.min_y / kTileSize; ty <= t.max_y / kTileSize; ++ty)
        for (int tx = t.min_x / kTileSize; tx <= t.max_x / kTileSize; ++tx)
          chunk.bins[std::size_t(ty) * out.tiles_x + tx].push_back(std::uint32_t(i));
    }
  });
}

}  // namespace phong::raster
