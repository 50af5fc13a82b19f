// Setup of every triangle (clipping those that cross the frustum) and binning into tiles, and
// the order of the geometry stages (run_geometry).
#include "coverage.hpp"
#include "parallel.hpp"
#include "pipeline.hpp"
#include "project.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <utility>

namespace phong::raster {

namespace {

// Chunks of consecutive triangles: about 8 per worker, so that the workers finish together,
// and between these sizes (a chunk's triangles are numbered in 16 bits, up to 7 pieces each).
constexpr std::size_t kSmallestSetupChunk = 1024, kLargestSetupChunk = 8192;

// The largest setup storage (triangles and planes, one set) kept twice to use in turn.
constexpr std::size_t kMostDoubleBufferedSetup = std::size_t(64) << 20;

// Appends a chunk's setups and planes to its storage (SetupStage::Chunk), moving them to the
// chunk's own buffers when clipping makes more pieces than its slice of the shared ones holds.
class ChunkWriter {
 public:
  ChunkWriter(SetupStage::Chunk& chunk, std::size_t plane_stride)
      : chunk_(chunk), stride_(plane_stride) {}

  // The next setup's place, valid until keep() or the next call.
  TriangleSetup& next() {
    if (chunk_.count == chunk_.capacity) grow();
    return chunk_.triangles[chunk_.count];
  }
  // The next `count` setups' places, valid until the next call of next() or room().
  TriangleSetup* room(std::size_t count) {
    while (chunk_.capacity - chunk_.count < count) grow();
    return chunk_.triangles + chunk_.count;
  }
  float* next_planes() { return chunk_.planes + chunk_.count * stride_; }
  // Keeps the next setup's corners for finish_setup (a clipped piece's, which its setup cannot
  // give again).
  void keep_corners(const SetupCorners& corners) {
    chunk_.clipped_corners.push_back({chunk_.count, corners});
  }
  void keep(std::size_t count = 1) { chunk_.count += count; }

 private:
  void grow() {
    const std::size_t capacity = std::max<std::size_t>(2 * chunk_.capacity, 64);
    const bool own =
        chunk_.triangles == chunk_.own_triangles.data() && !chunk_.own_triangles.empty();
    if (!own) {
      chunk_.own_triangles.resize(capacity);
      chunk_.own_planes.resize(capacity * stride_);
      std::copy_n(chunk_.triangles, chunk_.count, chunk_.own_triangles.begin());
      std::copy_n(chunk_.planes, chunk_.count * stride_, chunk_.own_planes.begin());
    } else {
      chunk_.own_triangles.resize(capacity);  // keeps the elements it had
      chunk_.own_planes.resize(capacity * stride_);
    }
    chunk_.triangles = chunk_.own_triangles.data();
    chunk_.planes = chunk_.own_planes.data();
    chunk_.capacity = capacity;
  }

  SetupStage::Chunk& chunk_;
  std::size_t stride_;
};

// Keeps a chunk's setups to the band being set up (SetupStage::Bands) and counts those beginning
// in it; in the counting pass keeps none and notes the tile rows they reach. A frame of one band
// takes OneBand instead.
class BandFilter {
 public:
  using Bands = SetupStage::Bands;
  BandFilter(Bands& bands, SetupStage::Chunk& chunk, int tile_rows) : bands_(bands), chunk_(chunk) {
    chunk_.beginning_here = 0;
    if (bands_.counting) chunk_.row_setups.assign(std::size_t(tile_rows), 0);
  }

  // Before the chunk's triangles [begin, end) are set up (begin a multiple of kGroup).
  void start(std::size_t begin, std::size_t end) {
    if (bands_.counting)
      std::fill(
          bands_.group_rows.begin() + std::ptrdiff_t(begin / Bands::kGroup),
          bands_.group_rows.begin() + std::ptrdiff_t((end + Bands::kGroup - 1) / Bands::kGroup),
          std::array<std::uint16_t, 2>{Bands::kNoRow, 0});
  }
  // Whether any of mesh triangles [first, first + n) may have a setup in the current band.
  bool wanted(std::size_t first, std::size_t n) const {
    if (bands_.counting) return true;
    for (std::size_t g = first / Bands::kGroup; g <= (first + n - 1) / Bands::kGroup; ++g) {
      const auto [lowest, highest] = bands_.group_rows[g];
      if (lowest <= bands_.last() && highest >= bands_.first()) return true;
    }
    return false;
  }
  // Whether keeps() can say no (OneBand's never does).
  static constexpr bool filters() { return true; }
  bool keeps(const TriangleSetup& t) {
    const int first = t.min_y / kTileSize, last = t.max_y / kTileSize;
    if (bands_.counting) {
      auto& rows = bands_.group_rows[t.triangle / Bands::kGroup];
      rows[0] = std::min(rows[0], std::uint16_t(first));
      rows[1] = std::max(rows[1], std::uint16_t(last));
      for (int row = first; row <= last; ++row) ++chunk_.row_setups[std::size_t(row)];
      return false;
    }
    if (first > bands_.last() || last < bands_.first()) return false;
    chunk_.beginning_here += first >= bands_.first();
    return true;
  }
  void end() {}  // after the chunk's triangles are set up

 private:
  Bands& bands_;
  SetupStage::Chunk& chunk_;
};

// The filter of a frame drawn in one band: every setup kept and counted, so that its setup
// loop compiles to what it was before there were bands.
class OneBand {
 public:
  explicit OneBand(SetupStage::Chunk& chunk) : chunk_(chunk) {}
  void start(std::size_t, std::size_t) {}
  static constexpr bool wanted(std::size_t, std::size_t) { return true; }
  static constexpr bool filters() { return false; }
  static constexpr bool keeps(const TriangleSetup&) { return true; }
  void end() { chunk_.beginning_here = chunk_.count; }

 private:
  SetupStage::Chunk& chunk_;
};

// Marks the vertices of a triangle setup kept, for the vertex lighting. Chunks run at once on
// different workers and share vertices; each writes the same 1, as a relaxed atomic store (the
// builtin: the WebAssembly build's libc++ has no atomic_ref).
void mark_in_use(VertexStage& vertices, const std::array<std::uint32_t, 3>& tri) {
  for (std::uint32_t v : tri)
    __atomic_store_n(&vertices.in_use[v], std::uint8_t(1), __ATOMIC_RELAXED);
}

// Sets up mesh triangle `index` (its pieces, when clipped). With planes_later (the frame lights
// its vertices), the triangle's vertices are marked in use and a clipped piece's corners kept
// for finish_setup; otherwise its planes are made here.
template <class Band>
void setup_one(const DrawContext& frame, VertexStage& vertices, std::uint32_t index,
               bool planes_later, Band& band, ChunkWriter& out) {
  const auto& tri = frame.input.mesh.triangles[index];
  const CullMode cull = frame.input.settings.cull;
  const auto& materials = frame.input.mesh.triangle_materials;
  const std::uint32_t material = materials.empty() ? 0 : materials[index];
  SetupCorners corners_of_last;
  auto keep = [&](TriangleSetup& setup, bool set_up) {
    if (!set_up || (frame.drops_uncovering() && covers_no_sample(setup, frame.offsets)) ||
        !band.keeps(setup))
      return;
    setup.material = material;
    if (planes_later) {
      mark_in_use(vertices, tri);
      if (!corners_of_last.unclipped) out.keep_corners(corners_of_last);
    } else {
      setup_planes(frame, vertices, setup, corners_of_last, out.next_planes());
    }
    out.keep();
  };
  // Most triangles lie inside the view volume: set up from the vertices' own screen positions,
  // with no polygon to build (clip_triangle would return the same three corners).
  const int code0 = vertices.outcode[tri[0]], code1 = vertices.outcode[tri[1]],
            code2 = vertices.outcode[tri[2]];
  // Wholly outside one plane of the view volume (much of a height field that runs past the
  // screen): nothing to clip, as clip_triangle would find after building its corners.
  if (code0 & code1 & code2) return;
  if ((code0 | code1 | code2) == 0) {
    TriangleSetup& setup = out.next();
    keep(setup,
         setup_triangle(vertices.screen[tri[0]], vertices.screen[tri[1]], vertices.screen[tri[2]],
                        nullptr, index, frame.viewport, cull, setup, corners_of_last));
    return;
  }
  const auto& positions = frame.input.mesh.positions;
  auto clip_of = [&](std::uint32_t v) {
    return PHONG_SIMD_TARGET::clip_position(frame.clip_from_world, positions[v]);
  };
  std::array<ClipVertex, 3> corners{ClipVertex{clip_of(tri[0]), {1, 0, 0}},
                                    ClipVertex{clip_of(tri[1]), {0, 1, 0}},
                                    ClipVertex{clip_of(tri[2]), {0, 0, 1}}};
  auto emit = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    TriangleSetup& setup = out.next();
    keep(setup, setup_triangle(a, b, c, index, frame.viewport, cull, setup, corners_of_last));
  };
  ClipPolygon polygon;
  clip_triangle(corners, polygon);
  for (int i = 1; i + 1 < polygon.count; ++i)
    emit(polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1]);
}

// The planes of `count` set-up whole triangles, consecutive from `setups`, to `planes` (the
// frame's stride apart): in the lane kernel, from the frame's plane_sources, unless the frame
// wants the probe's weights.
void make_whole_planes(const DrawContext& frame, const VertexStage& vertices,
                       const PlaneSources& sources, const TriangleSetup* setups, int count,
                       float* planes) {
  const TriangleMesh& mesh = frame.input.mesh;
  const int stride = frame.planes.stride;
  if (planes_in_lanes(frame)) {
    frame.lanes->planes_of_unclipped(setups, count, mesh.triangles.data()->data(),
                                     vertices.screen.data(), sources, stride, planes);
    return;
  }
  for (int k = 0; k < count; ++k)
    setup_planes(frame, vertices, setups[k], corners_of_unclipped(setups[k], mesh, vertices),
                 planes + std::size_t(k) * std::size_t(stride));
}

// Sets up mesh triangles first to first + lanes - 1 as setup_one does, in the lane kernel
// when none of them is to be clipped (the same setups, bit for bit).
// `sources`: the frame's plane_sources, when the planes are made here (not planes_later).
template <class Band>
void setup_in_lanes(const DrawContext& frame, VertexStage& vertices, std::uint32_t first,
                    bool planes_later, const PlaneSources& sources, Band& band, ChunkWriter& out) {
  const RasterLanes& lanes = *frame.lanes;
  const TriangleMesh& mesh = frame.input.mesh;
  const CullMode cull = frame.input.settings.cull;
  TriangleSetup* place = out.room(std::size_t(lanes.lanes));
  int kept = lanes.setup_unclipped(mesh.triangles.data()->data(), first, vertices.outcode.data(),
                                   vertices.screen.data(), frame.viewport, cull != CullMode::front,
                                   cull != CullMode::back, place);
  if (kept < 0) {
    for (int k = 0; k < lanes.lanes; ++k)
      setup_one(frame, vertices, first + std::uint32_t(k), planes_later, band, out);
    return;
  }
  const bool drops = frame.drops_uncovering();
  if (drops || band.filters()) {
    int staying = 0;
    for (int k = 0; k < kept; ++k)
      if (!(drops && covers_no_sample(place[k], frame.offsets)) && band.keeps(place[k]))
        place[staying++] = place[k];
    kept = staying;
  }
  const auto& materials = mesh.triangle_materials;
  for (int k = 0; k < kept; ++k) {
    TriangleSetup& setup = place[k];
    setup.material = materials.empty() ? 0 : materials[setup.triangle];
    if (planes_later) mark_in_use(vertices, mesh.triangles[setup.triangle]);
  }
  if (!planes_later) make_whole_planes(frame, vertices, sources, place, kept, out.next_planes());
  out.keep(std::size_t(kept));
}

// Counting sort of the chunk's setups by the tiles their boxes touch, in place order.
void bin_chunk(SetupStage::Chunk& chunk, int tiles_x, std::size_t tiles) {
  chunk.bin_start.assign(tiles + 1, 0);
  auto for_each_tile = [&](const TriangleSetup& t, auto&& visit) {
    // (Bounds inside the image: not negative.)
    const unsigned tx0 = unsigned(t.min_x) / kTileSize, tx1 = unsigned(t.max_x) / kTileSize;
    const unsigned ty0 = unsigned(t.min_y) / kTileSize, ty1 = unsigned(t.max_y) / kTileSize;
    // Most triangles of a dense mesh lie in one tile: one test for them, not the loops, which
    // were most of the binning's time.
    if (tx0 == tx1 && ty0 == ty1) {
      visit(std::size_t(ty0) * std::size_t(tiles_x) + tx0);
      return;
    }
    for (unsigned ty = ty0; ty <= ty1; ++ty)
      for (unsigned tx = tx0; tx <= tx1; ++tx) visit(std::size_t(ty) * std::size_t(tiles_x) + tx);
  };
  for (const TriangleSetup& t : chunk.setups())
    for_each_tile(t, [&](std::size_t tile) { ++chunk.bin_start[tile + 1]; });
  for (std::size_t i = 0; i < tiles; ++i) chunk.bin_start[i + 1] += chunk.bin_start[i];
  chunk.bin_places.resize(chunk.bin_start[tiles]);
  // bin_start[t] runs ahead as tile t fills, up to where tile t + 1 begins; shifted back after.
  for (std::size_t i = 0; i < chunk.count; ++i)
    for_each_tile(chunk.triangles[i], [&](std::size_t tile) {
      chunk.bin_places[chunk.bin_start[tile]++] = std::uint32_t(i);
    });
  for (std::size_t i = tiles; i > 0; --i) chunk.bin_start[i] = chunk.bin_start[i - 1];
  chunk.bin_start[0] = 0;
}

}  // namespace

void setup_triangles(const DrawContext& frame, VertexStage& vertices, SetupStage& out,
                     WorkerPool& pool) {
  const bool planes_later = lights_vertices(frame);
  const std::size_t n = frame.input.mesh.triangles.size();
  const std::size_t lanes = std::size_t(frame.lanes->lanes);
  static_assert(kLargestSetupChunk * 7 <= (std::size_t(1) << SetupStage::kPlaceBits));
  const std::size_t per_worker = 8 * std::size_t(pool.threads());
  // Whole groups of SetupStage::Bands (the limits are multiples of kGroup).
  constexpr std::size_t group = SetupStage::Bands::kGroup;
  static_assert(kSmallestSetupChunk % group == 0 && kLargestSetupChunk % group == 0);
  const std::size_t chunk_size =
      (std::clamp((n + per_worker - 1) / per_worker, kSmallestSetupChunk, kLargestSetupChunk) +
       group - 1) /
      group * group;
  const int chunks = int((n + chunk_size - 1) / chunk_size);
  out.chunk_count = chunks;
  if (out.chunks.size() < std::size_t(chunks)) out.chunks.resize(std::size_t(chunks));
  out.tiles_x = (frame.viewport.width + kTileSize - 1) / kTileSize;
  out.tiles_y = (frame.viewport.height + kTileSize - 1) / kTileSize;
  out.plane_stride = std::size_t(frame.planes.stride);
  const std::size_t tiles = std::size_t(out.tiles_x) * out.tiles_y;
  // Room for a quarter more setups than triangles per chunk: culled triangles make none, most
  // others one, a triangle clipped by the view volume up to seven.
  const std::size_t slice = chunk_size + chunk_size / 4;
  // Two sets of shared buffers in turn, while they are small: a frame's setup then rewrites what
  // the tiles of the frame before last read, not lines the other cores read a moment ago, each
  // of which a write must first take back from them (a third of the setup's time on two
  // threads, none on one).
  const std::size_t setup_bytes =
      slice * std::size_t(chunks) * (sizeof(TriangleSetup) + out.plane_stride * sizeof(float));
  if (setup_bytes <= kMostDoubleBufferedSetup) {
    std::swap(out.shared_triangles, out.previous_triangles);
    std::swap(out.shared_planes, out.previous_planes);
  } else {
    out.previous_triangles = {};
    out.previous_planes = {};
  }
  out.shared_triangles.resize(slice * std::size_t(chunks));
  out.shared_planes.resize(slice * std::size_t(chunks) * out.plane_stride);
  // Large storage is filled without gaps: a chunk is set up in its worker's scratch slice and
  // its setups copied to the next free place of the shared buffers, whose pages are touched
  // only as far as setups were kept. With a slice of its own in them, each chunk's unused end
  // (most of it for a dense mesh, whose sub-pixel triangles are mostly dropped) lay in 2 MiB
  // pages that were touched anyway: the whole storage was resident. Where a chunk lands
  // depends on which finishes first; nothing reads it but through the chunk's pointers.
  const bool packed = setup_bytes > kMostDoubleBufferedSetup;
  std::atomic<std::size_t> packed_end{0};
  // Once a frame, not per batch: with planes_later they wait for the lit colours.
  const PlaneSources sources = planes_later ? PlaneSources{} : plane_sources(frame, vertices);
  pool.run(chunks, [&](int c) {
    SetupStage::Chunk& chunk = out.chunks[std::size_t(c)];
    static thread_local StageBuffer<TriangleSetup> scratch_triangles;
    static thread_local StageBuffer<float> scratch_planes;
    if (packed) {
      if (scratch_triangles.size() < slice) scratch_triangles.resize(slice);
      if (scratch_planes.size() < slice * out.plane_stride)
        scratch_planes.resize(slice * out.plane_stride);
      chunk.triangles = scratch_triangles.data();
      chunk.planes = scratch_planes.data();
    } else {
      chunk.triangles = out.shared_triangles.data() + std::size_t(c) * slice;
      chunk.planes = out.shared_planes.data() + std::size_t(c) * slice * out.plane_stride;
    }
    chunk.count = 0;
    chunk.capacity = slice;
    chunk.clipped_corners.clear();
    ChunkWriter writer(chunk, out.plane_stride);
    const std::size_t begin = std::size_t(c) * chunk_size, end = std::min(n, begin + chunk_size);
    auto set_up = [&](auto& band) {
      band.start(begin, end);
      std::size_t i = begin;
      for (; i + lanes <= end; i += lanes)
        if (band.wanted(i, lanes))
          setup_in_lanes(frame, vertices, std::uint32_t(i), planes_later, sources, band, writer);
      for (; i < end; ++i)
        if (band.wanted(i, 1))
          setup_one(frame, vertices, std::uint32_t(i), planes_later, band, writer);
      band.end();
    };
    if (out.bands.counting || out.bands.count() > 1) {
      BandFilter band(out.bands, chunk, out.tiles_y);
      set_up(band);
    } else {
      OneBand band(chunk);
      set_up(band);
    }
    // A chunk that outgrew the scratch slice stays in the buffers it moved to.
    if (packed && chunk.triangles == scratch_triangles.data()) {
      const std::size_t at = packed_end.fetch_add(chunk.count, std::memory_order_relaxed);
      TriangleSetup* triangles = out.shared_triangles.data() + at;
      float* planes = out.shared_planes.data() + at * out.plane_stride;
      std::copy_n(chunk.triangles, chunk.count, triangles);
      if (!planes_later) std::copy_n(chunk.planes, chunk.count * out.plane_stride, planes);
      chunk.triangles = triangles, chunk.planes = planes;
      chunk.capacity = chunk.count;
    }
    if (!planes_later) bin_chunk(chunk, out.tiles_x, tiles);
  });
}

void finish_setup(const DrawContext& frame, const VertexStage& vertices, SetupStage& out,
                  WorkerPool& pool) {
  if (!lights_vertices(frame)) return;
  const std::size_t tiles = std::size_t(out.tiles_x) * out.tiles_y;
  const PlaneSources sources = plane_sources(frame, vertices);  // the colours are lit now
  pool.run(out.chunk_count, [&](int c) {
    SetupStage::Chunk& chunk = out.chunks[std::size_t(c)];
    // Runs of whole triangles between the clipped pieces.
    std::size_t i = 0;
    for (const SetupStage::Chunk::PieceCorners& piece : chunk.clipped_corners) {
      make_whole_planes(frame, vertices, sources, chunk.triangles + i, int(piece.place - i),
                        chunk.planes + i * out.plane_stride);
      setup_planes(frame, vertices, chunk.triangles[piece.place], piece.corners,
                   chunk.planes + piece.place * out.plane_stride);
      i = piece.place + 1;
    }
    make_whole_planes(frame, vertices, sources, chunk.triangles + i, int(chunk.count - i),
                      chunk.planes + i * out.plane_stride);
    bin_chunk(chunk, out.tiles_x, tiles);
  });
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void plan_bands(const DrawContext& frame, VertexStage& vertices, SetupStage& setups,
                WorkerPool& pool) {
  SetupStage::Bands& bands = setups.bands;
  bands.current = 0;
  const std::size_t per_setup =
      sizeof(TriangleSetup) + std::size_t(frame.planes.stride) * sizeof(float);
  const std::size_t triangles = frame.input.mesh.triangles.size();
  const std::size_t most_setups =
      std::max<std::size_t>(frame.input.settings.setup_memory / per_setup, 1);
  // The estimate: a setup per triangle, or per two when a side is culled (a closed mesh shows
  // half its triangles). Up to twice the budget, one band and no counting pass: a frame drawn
  // again and again (a 1M-triangle sphere at 1080p, about 100 MB) took 1.14 to 1.62 times as
  // long with the counting pass and bands of 128 MiB.
  const std::size_t estimate =
      frame.input.settings.cull == CullMode::none ? triangles : (triangles + 1) / 2;
  if (estimate <= 2 * most_setups) {
    bands.first_row = {0, 1 << 30};
    bands.group_rows = {};
    return;
  }
  bands.group_rows.resize((triangles + SetupStage::Bands::kGroup - 1) / SetupStage::Bands::kGroup);
  bands.counting = true;
  setup_triangles(frame, vertices, setups, pool);
  bands.counting = false;
  std::vector<std::size_t> reaching(std::size_t(setups.tiles_y), 0);  // setups reaching each row
  for (int c = 0; c < setups.chunk_count; ++c)
    for (std::size_t row = 0; row < reaching.size(); ++row)
      reaching[row] += setups.chunks[std::size_t(c)].row_setups[row];
  // Rows are added to a band while its setups fit (a setup reaching two of its rows counted
  // twice: at most that many); a row with none never begins one.
  bands.first_row = {0};
  std::size_t in_band = 0;
  for (std::size_t row = 0; row < reaching.size(); ++row) {
    if (reaching[row] > 0 && in_band > 0 && in_band + reaching[row] > most_setups) {
      bands.first_row.push_back(int(row));
      in_band = 0;
    }
    in_band += reaching[row];
  }
  bands.first_row.push_back(setups.tiles_y);
}

double run_vertex_stage(const DrawContext& frame, VertexStage& vertices, WorkerPool& pool) {
  auto start = std::chrono::steady_clock::now();
  if (frame.planes.tangent >= 0)
    tangent_frames(frame.input.mesh, vertices.tangents, vertices.bitangents);
  transform_vertices(frame, vertices, pool);
  return seconds_since(start);
}

GeometryTimes set_up_band(const DrawContext& frame, VertexStage& vertices, SetupStage& setups,
                          WorkerPool& pool) {
  GeometryTimes times;
  // A vertex lit for an earlier band keeps its colours; only the current band's are lit.
  if (setups.bands.current > 0 && lights_vertices(frame))
    std::fill(vertices.in_use.begin(), vertices.in_use.end(), std::uint8_t(0));
  auto start = std::chrono::steady_clock::now();
  setup_triangles(frame, vertices, setups, pool);
  times.setup = seconds_since(start);
  if (lights_triangles(frame)) {
    start = std::chrono::steady_clock::now();
    light_kept_triangles(frame, setups, pool);
    times.vertices += seconds_since(start);
  }
  if (lights_vertices(frame)) {
    start = std::chrono::steady_clock::now();
    light_vertices_in_use(frame, vertices, pool);
    times.vertices += seconds_since(start);
    start = std::chrono::steady_clock::now();
    finish_setup(frame, vertices, setups, pool);
    times.setup += seconds_since(start);
  }
  return times;
}

GeometryTimes run_geometry(const DrawContext& frame, VertexStage& vertices, SetupStage& setups,
                           WorkerPool& pool) {
  const double vertex_seconds = run_vertex_stage(frame, vertices, pool);
  GeometryTimes times = set_up_band(frame, vertices, setups, pool);
  times.vertices += vertex_seconds;
  return times;
}

}  // namespace phong::raster
