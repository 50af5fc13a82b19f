// One screen tile: coverage and depth per sample for every triangle binned to it (in order),
// then the resolve (resolve.hpp). Tiles write disjoint pixels.
#include "coverage.hpp"
#include "resolve.hpp"

#include <algorithm>

namespace phong::raster {

namespace {

// How many places of a bin ahead rasterize_tile fetches a triangle's data.
constexpr std::size_t kPrefetchAhead = 4;

void prefetch_triangle(const SetupStage::Chunk& chunk, std::uint32_t place,
                       std::size_t plane_stride) {
  const char* setup = reinterpret_cast<const char*>(&chunk.triangles[place]);
  for (std::size_t offset = 0; offset < sizeof(TriangleSetup); offset += 64)
    __builtin_prefetch(setup + offset);
  __builtin_prefetch(setup + sizeof(TriangleSetup) - 1);  // the line its end crosses into
  const char* planes = reinterpret_cast<const char*>(chunk.planes + place * plane_stride);
  __builtin_prefetch(planes);
  __builtin_prefetch(planes + plane_stride * sizeof(float) - 1);
}

// Whether no triangle was binned to the tile.
bool tile_is_empty(const SetupStage& setups, int tile) {
  for (int c = 0; c < setups.chunk_count; ++c)
    if (!setups.chunks[std::size_t(c)].bin(tile).empty()) return false;
  return true;
}

// Pixels [x0, x1] x [y0, y1] of the colour image (float or 8 bits) as the background.
void write_background(const Color& background, const ImageTargets& targets, int x0, int y0, int x1,
                      int y1) {
  const auto width = std::size_t(x1 - x0 + 1);
  if (Image* image = targets.color) {
    for (int y = y0; y <= y1; ++y) std::fill_n(&image->at(x0, y), width, background);
    return;
  }
  std::array<std::uint8_t, 3 * kTileSize> row;
  fill_bytes(row.data(), int(width), bytes_of(background, targets.color8_encoding));
  for (int y = y0; y <= y1; ++y)
    copy_past_cache(targets.color8->row(y) + 3 * std::size_t(x0), row.data(), 3 * width);
  end_copies_past_cache();
}

}  // namespace

void rasterize_tile(const DrawContext& frame, const VertexStage& vertices, const SetupStage& setups,
                    int tile, const ImageTargets& targets) {
  const RenderSettings& settings = frame.input.settings;
  const std::vector<std::array<int, 2>>& offsets = frame.offsets;
  const int samples = int(offsets.size());
  const int tile_x = (tile % setups.tiles_x) * kTileSize;
  const int tile_y = (tile / setups.tiles_x) * kTileSize;
  const int tile_x1 = std::min(tile_x + kTileSize, frame.viewport.width) - 1;
  const int tile_y1 = std::min(tile_y + kTileSize, frame.viewport.height) - 1;

  // Gouraud at one sample with no extra images: a sample's colour is its triangle's planes at
  // the pixel centre, so the coverage kernel writes it at once and there is no resolve pass.
  const bool srgb8 = targets.color8 && targets.color8_encoding == ColorEncoding::srgb;
  // The general resolve's, with blend_tile and straight_colors.
  const bool alpha = frame.alpha_tests || frame.blends || targets.alpha;
  const bool draw_colors = settings.shading == ShadingMode::gouraud && samples == 1 &&
                           !settings.aovs.any() && !frame.samples_maps && !srgb8 && !alpha;
  // The specialised resolve needs the samples centred on the pixel, and a whole pixel of one
  // triangle to weigh exactly what one sample does (a power of two: (S c) / S == c).
  int sum_x = 0, sum_y = 0;
  for (const auto& offset : offsets) sum_x += offset[0], sum_y += offset[1];
  const bool centred =
      sum_x == samples * int(kSubpixel) / 2 && sum_y == samples * int(kSubpixel) / 2;
  // Textured frames take it in Phong shading, whose texels meet the colour in the kernel's runs,
  // and in flat and Gouraud where the texel only multiplies the colour (no terms to keep).
  const bool simple =
      centred && (samples & (samples - 1)) == 0 && !settings.aovs.any() && !alpha &&
      (!frame.samples_maps || settings.shading == ShadingMode::phong || !frame.keeps_terms);
  // A tile no triangle touches (the background around a model) is the background, written at
  // once: no buffers to clear, no resolve. Where those resolves would write exactly that: the
  // specialised one and the drawn colours' give an uncovered pixel the background itself (the
  // general one at several samples averages it over them) and have no extra images.
  if ((draw_colors || simple) && tile_is_empty(setups, tile)) {
    write_background(settings.background, targets, tile_x, tile_y, tile_x1, tile_y1);
    return;
  }

  static thread_local TileBuffers buffers;
  const std::size_t tile_samples = std::size_t(kTileSize) * kTileSize * samples;
  // Padded: a group of lanes may reach past the tile's last pixel.
  if (!draw_colors) buffers.triangle.assign(tile_samples + kMaxLanes, kNoTriangle);
  buffers.depth.resize(tile_samples + kMaxLanes);
  frame.lanes->fill(buffers.depth.data(), buffers.depth.size(), kClearDepth);
  ColorPlanes drawn{};
  if (draw_colors) {
    // Not cleared: only the pixels a triangle won are read (resolve_drawn_colors).
    const std::size_t plane = tile_samples + kMaxLanes;
    buffers.drawn_colors.resize(3 * plane);
    for (std::size_t k = 0; k < 3; ++k) drawn.channel[k] = buffers.drawn_colors.data() + k * plane;
    drawn.first_plane = 1 + frame.planes.color;
  }
  const RasterLanes& lanes = *frame.lanes;
  static thread_local LanePattern pattern;
  pattern = lane_pattern(lanes.lanes, offsets.data(), samples);
  // In a local draw order, each sample's triangle's number in the mesh breaks depth ties. Not
  // cleared: it is read only where a triangle was drawn (CoverageBuffer).
  std::uint32_t* submission = nullptr;
  if (frame.submission) {
    buffers.submission.resize(tile_samples + kMaxLanes);
    submission = buffers.submission.data();
  }
  const CoverageBuffer coverage{
      buffers.triangle.data(), buffers.depth.data(), tile_x, tile_y, samples, &pattern, submission};

  TriangleSetup fitted;
  for (int c = 0; c < setups.chunk_count; ++c) {
    const SetupStage::Chunk& chunk = setups.chunks[std::size_t(c)];
    const std::span<const std::uint32_t> bin = chunk.bin(tile);
    for (std::size_t k = 0; k < bin.size(); ++k) {
      // Setup wrote these triangles long before (megabytes of them for a large mesh), and a
      // bin's places skip about: fetch the setup and planes of the one a few places on while
      // this one is drawn, or each triangle begins with a wait on memory.
      if (k + kPrefetchAhead < bin.size())
        prefetch_triangle(chunk, bin[k + kPrefetchAhead], setups.plane_stride);
      const std::uint32_t place = bin[k];
      const TriangleSetup& t = chunk.triangles[place];
      const std::uint32_t id = SetupStage::id_of(c, place);
      const SurfaceMaterial* alpha_material = alpha ? &frame.input.materials[t.material] : nullptr;
      if (alpha_material && alpha_material->alpha.mode == AlphaMode::blend)
        continue;  // drawn by blend_tile
      int x0 = std::max(t.min_x, tile_x), x1 = std::min(t.max_x, tile_x1);
      int y0 = std::max(t.min_y, tile_y), y1 = std::min(t.max_y, tile_y1);
      if (x0 > x1 || y0 > y1) continue;
      // A triangle larger than a tile: only its part here, trivially rejected or with the edges
      // it is wholly inside dropped (fit_to_tile_part). Not for the many small ones that cross
      // a tile's border: for them the test costs more than it saves.
      const bool large = t.max_x - t.min_x >= kTileSize || t.max_y - t.min_y >= kTileSize;
      if (large && !fit_to_tile_part(t, x0, y0, x1, y1, frame.viewport, fitted)) continue;
      const TriangleSetup& part = large ? fitted : t;
      const std::uint32_t in_mesh = frame.submission ? frame.submission[t.triangle] : 0;
      if (alpha_material && alpha_material->alpha.mode == AlphaMode::mask) {
        const AlphaTest test{frame, *alpha_material, chunk.planes + place * setups.plane_stride};
        cover_by_sample(part, id, in_mesh, x0, y0, x1, y1, coverage, offsets, &test);
      } else if (draw_colors)
        lanes.cover_and_color(part, chunk.planes + place * setups.plane_stride, in_mesh, x0, y0, x1,
                              y1, coverage, drawn);
      else
        lanes.cover(part, id, in_mesh, x0, y0, x1, y1, coverage);
    }
  }

  // Float colours go straight into the image; 8-bit ones through the tile buffer, converted below,
  // except where resolve_drawn_colors or the specialised resolve writes the bytes itself.
  ColorTarget color{nullptr, kTileSize, tile_x, tile_y};
  if (targets.color) {
    color = {&targets.color->at(tile_x, tile_y), std::size_t(targets.color->width), tile_x, tile_y};
  } else if (!draw_colors) {
    buffers.color.resize(std::size_t(kTileSize) * kTileSize);
    color.pixels = buffers.color.data();
  }
  const ResolveContext context{frame, vertices, setups, targets, offsets, buffers,
                               color, tile_x,   tile_y, tile_x1, tile_y1};
  if (draw_colors)
    resolve_drawn_colors(context, drawn);
  else if (simple)
    resolve_tile_specialised(context);
  else
    resolve_tile_general(context);
  if (frame.blends) blend_tile(context);
  if (targets.alpha) straight_colors(context);
  if (settings.aovs.any_data() || settings.aovs.camera_normal) resolve_tile_data(context);

  if (targets.color8 && !draw_colors && (!simple || srgb8)) {
    static_assert(sizeof(Color) == 3 * sizeof(float));
    const auto width = std::size_t(tile_x1 - tile_x + 1);
    std::array<std::uint8_t, 3 * kTileSize> row;
    for (int py = tile_y; py <= tile_y1; ++py) {
      const auto* floats = reinterpret_cast<const float*>(&color.at(tile_x, py));
      if (srgb8)
        to_srgb8(floats, row.data(), 3 * width);
      else
        to_unorm8(floats, row.data(), 3 * width);
      copy_past_cache(targets.color8->row(py) + 3 * std::size_t(tile_x), row.data(), 3 * width);
    }
  }
  if (targets.color8) end_copies_past_cache();
}

}  // namespace phong::raster
