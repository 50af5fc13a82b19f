// Setup of every triangle (clipping those that cross the frustum) and binning into tiles.
#include "parallel.hpp"
#include "pipeline.hpp"

namespace phong::raster {

namespace {

constexpr std::size_t kSetupChunk = 8192;

void setup_one(const FrameContext& frame, const VertexStage& vertices, std::uint32_t index,
               std::vector<TriangleSetup>& out, std::vector<float>& planes) {
  const auto& tri = frame.input.mesh.triangles[index];
  std::array<ClipVertex, 3> corners{ClipVertex{vertices.clip[tri[0]], {1, 0, 0}},
                                    ClipVertex{vertices.clip[tri[1]], {0, 1, 0}},
                                    ClipVertex{vertices.clip[tri[2]], {0, 0, 1}}};
  ClipPolygon polygon;
  clip_triangle(corners, polygon);
  const CullMode cull = frame.input.settings.cull;
  TriangleSetup setup;
  for (int i = 1; i + 1 < polygon.count; ++i)
    if (setup_triangle(polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1], index,
                       frame.viewport, cull, setup)) {
      out.push_back(setup);
      planes.resize(planes.size() + std::size_t(frame.planes.stride));
      setup_planes(frame, vertices, setup, planes.data() + planes.size() - frame.planes.stride);
    }
}

}  // namespace

void setup_triangles(const FrameContext& frame, const VertexStage& vertices, SetupStage& out,
                     WorkerPool& pool) {
  const std::size_t n = frame.input.mesh.triangles.size();
  int chunks = int((n + kSetupChunk - 1) / kSetupChunk);
  std::vector<std::vector<TriangleSetup>>& per_chunk = out.chunks;
  per_chunk.resize(std::size_t(chunks));
  out.chunk_planes.resize(std::size_t(chunks));
  const std::size_t stride = std::size_t(frame.planes.stride);
  pool.run(chunks, [&](int chunk) {
    std::size_t begin = std::size_t(chunk) * kSetupChunk, end = std::min(n, begin + kSetupChunk);
    per_chunk[chunk].clear();
    per_chunk[chunk].reserve(end - begin);
    out.chunk_planes[chunk].clear();
    out.chunk_planes[chunk].reserve((end - begin) * stride);
    for (std::size_t i = begin; i < end; ++i)
      setup_one(frame, vertices, std::uint32_t(i), per_chunk[chunk], out.chunk_planes[chunk]);
  });
  out.triangles.clear();
  out.planes.clear();
  std::size_t total = 0;
  for (int c = 0; c < chunks; ++c) total += per_chunk[c].size();
  out.triangles.reserve(total);
  out.planes.reserve(total * stride);
  for (int c = 0; c < chunks; ++c) {
    out.triangles.insert(out.triangles.end(), per_chunk[c].begin(), per_chunk[c].end());
    out.planes.insert(out.planes.end(), out.chunk_planes[c].begin(), out.chunk_planes[c].end());
  }

  out.tiles_x = (frame.viewport.width + kTileSize - 1) / kTileSize;
  out.tiles_y = (frame.viewport.height + kTileSize - 1) / kTileSize;
  out.bins.resize(std::size_t(out.tiles_x) * out.tiles_y);
  for (auto& bin : out.bins) bin.clear();
  for (std::size_t i = 0; i < out.triangles.size(); ++i) {
    const TriangleSetup& t = out.triangles[i];
    for (int ty = t.min_y / kTileSize; ty <= t.max_y / kTileSize; ++ty)
      for (int tx = t.min_x / kTileSize; tx <= t.max_x / kTileSize; ++tx)
        out.bins[std::size_t(ty) * out.tiles_x + tx].push_back(std::uint32_t(i));
  }
}

}  // namespace phong::raster
