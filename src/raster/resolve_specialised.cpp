// The specialised resolve (resolve.hpp): runs of pixels that show one triangle whole, their
// attributes from the planes in lanes, their bytes written straight from the lanes.
#include "planes.hpp"
#include "resolve.hpp"
#include "sample_groups.hpp"
#include "texturing.hpp"

#include <algorithm>
#include <cassert>

namespace phong::raster {

using PHONG_SIMD_TARGET::offset_from_origin;
using PHONG_SIMD_TARGET::plane_at;

namespace {

// A pixel whose samples show more than one triangle (or a triangle and the background), in the
// multi-sample resolve: its entries and how many of its samples are covered.
struct MixedPixel {
  std::uint32_t pixel;  // in the colour target (the image, or the tile's colours and bytes)
  std::uint32_t first_entry, entry_count;
  int covered;
};

// A piece of a Phong tile's rows, in pixel order, for an 8-bit image (resolve_tile_simple):
// `count` pixels from tile pixel `pixel` (rows of kTileSize) that show the background, or whole
// pixels of runs whose entries begin at `what`. Mixed pixels are no pieces: they are written
// after all the pieces (LoosePixels).
struct PhongPiece {
  std::uint32_t what;
  std::uint16_t pixel, count;
};
inline constexpr std::uint32_t kBackgroundPiece = 0xffffffffu;

// The colours of single pixels (the mixed ones) bound for a buffer of bytes, kept as they are
// resolved and written after everything else there in one conversion in the lanes: three
// calls of the scalar to_unorm8 per pixel were about 4% of the built-in scene's 4-sample Gouraud
// frame. Their writes are exact, so going last they also land after the whole-vector stores of
// the runs, which reach past a run's end.
struct LoosePixels {
  static constexpr std::size_t kMost = std::size_t(kTileSize) * kTileSize;
  std::array<float, kMost + kMaxLanes> channel[3];
  std::array<std::uint16_t, kMost> at;  // the pixel's place in the bytes, in pixels
  std::array<std::uint8_t, 3 * kMost + 4 * kMaxLanes> converted;
  int count = 0;

  void add(std::uint16_t pixel, const Color& c) {
    for (std::size_t k = 0; k < 3; ++k) channel[k][std::size_t(count)] = c[k];
    at[std::size_t(count++)] = pixel;
  }
  void write(const RasterLanes& lanes, std::uint8_t* bytes) {
    if (count == 0) return;
    const float* const rgb[3] = {channel[0].data(), channel[1].data(), channel[2].data()};
    lanes.colors_to_unorm8(rgb, count, converted.data());
    for (std::size_t i = 0; i < std::size_t(count); ++i)
      std::copy_n(&converted[3 * i], 3, bytes + 3 * std::size_t(at[i]));
    count = 0;
  }
};

// A row's runs that sample one map, their texels taken in one call (map_texels_of_runs: the
// lanes filled across runs, where a dense mesh's runs of a pixel or two each took a group of
// their own), into consecutive places from `out`.
struct TexelBatch {
  const TextureMap* map = nullptr;
  std::array<PixelRun, kTileSize> runs;
  int count = 0, pixels = 0;
  float* out[3] = {};

  void flush(const DrawContext& frame, int py) {
    if (count > 0) map_texels_of_runs(frame, *map, runs.data(), count, py, out);
    count = 0, pixels = 0;
  }
  // The run's texels go to texel[k][0, run.count) (taken at the next flush).
  void add(const DrawContext& frame, int py, const TextureMap& m, const PixelRun& run,
           float* const (&texel)[3]) {
    if (count > 0 && (map != &m || texel[0] != out[0] + pixels)) flush(frame, py);
    if (count == 0) {
      map = &m;
      for (int k = 0; k < 3; ++k) out[k] = texel[k];
    }
    runs[std::size_t(count++)] = run;
    pixels += run.count;
  }
};

// The common case, specialised per draw: no extra images, Phong or Gouraud, and a sample
// pattern centred on the pixel (the samples' mean offset is the centre, so a pixel whose samples
// all show one triangle is shaded there, as with one sample). Each row is cut into runs of
// pixels that show the same triangle; a run's attributes come from its planes in the lanes
// (RasterLanes::evaluate_planes), and Phong pixels go to the lighting kernel in runs of one
// material. With several samples, a pixel whose samples differ is resolved as resolve_tile
// does it: once per triangle at the mean of its samples, weighted by their count, in the same
// order of operations, so the image is the same as the general resolve's.
template <ShadingMode kMode>
void resolve_tile_simple(const ResolveContext& r) {
  const DrawContext& frame = r.frame;
  const PlaneLayout& layout = frame.planes;
  const Color background = frame.input.settings.background;
  const int samples = int(r.offsets.size());
  const std::uint32_t* visible = r.buffers.triangle.data();
  const auto evaluate = frame.lanes->evaluate_planes;
  static thread_local ShadeEntries entries;
  static thread_local std::vector<std::uint32_t> pixel_of;
  static thread_local std::vector<MixedPixel> mixed;
  const std::size_t most_entries = std::size_t(kTileSize) * kTileSize * samples;
  entries.reserve(most_entries);
  pixel_of.resize(most_entries);
  mixed.clear();
  const DrawInput& in = frame.input;
  const bool colors = layout.color >= 0;
  auto material_of = [&](const TriangleSetup& t) { return &in.materials[t.material]; };
  const float inv_samples = 1.0f / float(samples);
  // Flat and Gouraud colours with a texture meet their texel here when it only multiplies them
  // (tile.cpp sends the other textured frames to the general resolve): as texture_lit_color.
  const LightingOptions& lighting = in.lighting;
  auto textured_at = [&](const Color& lit, const TriangleSetup& t, const float* planes, float x,
                         float y) {
    const auto sample = map_samples(frame, *material_of(t), planes, x, y).diffuse;
    return sample ? textured_color(lit, nullptr, sample->texel.color, lighting) : lit;
  };
  // Flat: the triangle's colour from light_kept_triangles, or its provoking vertex's.
  const bool flat_lit = lights_triangles(frame);
  auto flat_color = [&](const TriangleSetup& t) {
    if (flat_lit) return r.setups.flat_color[t.triangle];
    Fragment f;
    f.material = material_of(t);  // all that flat shading reads of the fragment
    return shade_fragment(frame, r.vertices, t, f, nullptr);
  };
  std::array<std::uint32_t, kTileSize> row_ids;
  std::array<SampleGroup, kMaxSamples> groups;
  // A Phong row's runs, and where their values go: their entries (evaluate_surface).
  std::array<SurfaceRun, kTileSize> row_runs;
  int row_run_count = 0;
  SurfaceOutputs surface{
      1 + layout.normal, 1 + layout.position, colors ? 1 + layout.color : -1, {}, {}, {}};
  for (std::size_t k = 0; k < 3; ++k) {
    surface.normal[k] = entries.normal[k].data();
    surface.position[k] = entries.position[k].data();
    surface.color[k] = entries.vertex_color[k].data();
  }
  // The values of the row's runs so far, in one call (the normals are normalised later, in the
  // lighting kernel).
  // Phong's texels by map slot, then the normal map's (index 4) and the pixel maps' (5 on, by
  // PixelMap): taken with the row's values.
  constexpr std::size_t kFirstPixelMapBatch = 5;
  std::array<TexelBatch, kFirstPixelMapBatch + std::size(kPixelMaps)> texel_batches;
  auto evaluate_row_runs = [&](int py) {
    for (TexelBatch& b : texel_batches) b.flush(frame, py);
    if (row_run_count == 0) return;
    frame.lanes->evaluate_surface(row_runs.data(), row_run_count, py, surface);
    row_run_count = 0;
  };
  // An 8-bit image gets its bytes from here, not from the tile's float colours through
  // to_unorm8 after. Gouraud and flat write each row's bytes as its runs are resolved: a run of
  // one triangle goes from its planes to bytes in the lanes. Phong's colours come back from the
  // kernel after the whole tile, so its rows are listed as pieces in pixel order (PhongPiece)
  // and written after the kernel in that order: a run's bytes are stored whole from the lanes,
  // their end past the run written over by the next piece.
  const bool bytes =
      r.targets.color8 != nullptr && r.targets.color8_encoding == ColorEncoding::linear;
  const bool phong_bytes = kMode == ShadingMode::phong && bytes;
  std::array<std::uint8_t, 3 * kTileSize + 4 * kMaxLanes> row_bytes;
  // Laid out as the tile's float colours, which are the colour target of an 8-bit frame (rows
  // of kTileSize): pixel (x, y) at 3 r.color.index(x, y).
  static thread_local std::vector<std::uint8_t> tile_bytes;
  static thread_local std::vector<PhongPiece> pieces;
  static thread_local LoosePixels loose;
  loose.count = 0;
  if (phong_bytes) tile_bytes.resize(3 * std::size_t(kTileSize) * kTileSize + 4 * kMaxLanes);
  pieces.clear();
  // A piece that follows on from the last one (the next pixels, and for a run the next entries:
  // the runs of a covered stretch, across rows where the tile is whole) joins it, so that a
  // stretch is converted in one call, not run by run.
  auto add_piece = [&](std::uint32_t what, int px, int py, int n) {
    const auto pixel = std::uint16_t(r.color.index(px, py));
    if (!pieces.empty()) {
      PhongPiece& last = pieces.back();
      const bool backgrounds = what == kBackgroundPiece && last.what == kBackgroundPiece;
      const bool runs = what != kBackgroundPiece && last.what != kBackgroundPiece &&
                        last.what + last.count == what;
      if (last.pixel + last.count == pixel && (runs || backgrounds)) {
        last.count = std::uint16_t(last.count + n);
        return;
      }
    }
    pieces.push_back({what, pixel, std::uint16_t(n)});
  };
  auto put_bytes = [&](int px, int end, const Bytes3& rgb) {
    fill_bytes(row_bytes.data() + 3 * std::size_t(px - r.tile_x), end - px, rgb);
  };
  const Bytes3 background_bytes = bytes_of(background);

  // A flat or Gouraud row's textured runs: their colours and texels one run after another (the
  // bytes converted in one call, then copied to the runs' places: a conversion's stores reach
  // past its end, over the pixels after the run, which are written already).
  struct TexturedRow {
    struct Run {
      int px, count, at;
    };
    std::array<float, kTileSize + kMaxLanes> lit[3], texel[3];
    std::array<std::uint8_t, 3 * kTileSize + 4 * kMaxLanes> bytes;
    std::array<Run, kTileSize> runs;
    int run_count = 0, pixels = 0;
    TexelBatch batch;
  };
  static thread_local TexturedRow textured;
  textured.run_count = 0, textured.pixels = 0, textured.batch.count = 0, textured.batch.pixels = 0;
  auto finish_textured_row = [&](int py, Color* row) {
    if (textured.run_count == 0) return;
    assert(!splits_textured_color(lighting));  // the general resolve's frames (draw_context.cpp)
    textured.batch.flush(frame, py);
    float* const channel[3] = {textured.lit[0].data(), textured.lit[1].data(),
                               textured.lit[2].data()};
    for (int j = 0; j < textured.pixels; ++j) {
      const Color lit{channel[0][j], channel[1][j], channel[2][j]};
      const Color texel{textured.texel[0][std::size_t(j)], textured.texel[1][std::size_t(j)],
                        textured.texel[2][std::size_t(j)]};
      const Color c = modulated_color(lit, texel, lighting);
      for (std::size_t k = 0; k < 3; ++k) channel[k][j] = c[k];
    }
    const auto* runs = textured.runs.data();
    if (bytes) {
      const float* const rgb[3] = {channel[0], channel[1], channel[2]};
      frame.lanes->colors_to_unorm8(rgb, textured.pixels, textured.bytes.data());
      // Runs that follow on from each other in the row are one copy: a dense mesh's runs are a
      // pixel or two, and a copy each was a quarter of this resolve's time.
      for (int i = 0; i < textured.run_count;) {
        int end = i + 1, count = runs[i].count;
        for (; end < textured.run_count && runs[end].px == runs[i].px + count; ++end)
          count += runs[end].count;
        std::copy_n(&textured.bytes[3 * std::size_t(runs[i].at)], 3 * std::size_t(count),
                    row_bytes.data() + 3 * std::size_t(runs[i].px - r.tile_x));
        i = end;
      }
    } else {
      for (int i = 0; i < textured.run_count; ++i) {
        Color* run = row + (runs[i].px - r.tile_x);
        for (int j = 0; j < runs[i].count; ++j) {
          const int e = runs[i].at + j;
          run[j] = {channel[0][e], channel[1][e], channel[2][e]};
        }
      }
    }
    textured.run_count = 0, textured.pixels = 0;
  };

  // A pixel of several triangles: each group of samples at its mean position.
  auto resolve_mixed = [&](int px, int py, const std::uint32_t* ids) {
    const int group_count = group_samples(ids, r.offsets, groups);
    int covered = 0;
    for (int g = 0; g < group_count; ++g) covered += groups[g].count;
    const auto pixel = std::uint32_t(r.color.index(px, py));
    Color acc;
    for (int g = 0; g < group_count; ++g) {
      const std::uint32_t id = groups[g].triangle;
      const float* planes = r.setups.planes(id);
      const float dx = offset_from_origin(float(groups[g].mean_x(px)), planes[0]);
      const float dy = offset_from_origin(float(groups[g].mean_y(py)), planes[1]);
      const float w = 1 / plane_at(planes, 0, dx, dy);
      if constexpr (kMode == ShadingMode::gouraud) {
        const int c = 1 + layout.color;
        const Color lit{plane_at(planes, c, dx, dy) * w, plane_at(planes, c + 1, dx, dy) * w,
                        plane_at(planes, c + 2, dx, dy) * w};
        acc += float(groups[g].count) * textured_at(lit, r.setups.triangle(id), planes,
                                                    float(groups[g].mean_x(px)),
                                                    float(groups[g].mean_y(py)));
      } else if constexpr (kMode == ShadingMode::flat) {
        const TriangleSetup& t = r.setups.triangle(id);
        acc += float(groups[g].count) * textured_at(flat_color(t), t, planes,
                                                    float(groups[g].mean_x(px)),
                                                    float(groups[g].mean_y(py)));
      } else {
        const TriangleSetup& t = r.setups.triangle(id);
        const std::size_t i = entries.count++;
        const int p = 1 + layout.position, nrm = 1 + layout.normal;
        for (int k = 0; k < 3; ++k) {
          entries.position[k][i] = plane_at(planes, p + k, dx, dy) * w;
          entries.normal[k][i] = plane_at(planes, nrm + k, dx, dy);  // normalised in the kernel
          if (colors)
            entries.vertex_color[k][i] = plane_at(planes, 1 + layout.color + k, dx, dy) * w;
        }
        entries.back[i] = t.facing == Facing::back ? 1.0f : 0.0f;
        entries.weight[i] = float(groups[g].count);
        const float mx = float(groups[g].mean_x(px)), my = float(groups[g].mean_y(py));
        entries.set_texels(i, texels_of(map_samples(frame, *material_of(t), planes, mx, my)));
        if (frame.pixel_maps)
          entries.set_pixel_texels(
              i, texels_of(pixel_map_samples(frame, *material_of(t), planes, mx, my)));
        if (const auto normal = normal_map_sample(frame, *material_of(t), planes, mx, my)) {
          auto vector_at = [&](int slot) {
            return Vec3{plane_at(planes, 1 + slot, dx, dy), plane_at(planes, 2 + slot, dx, dy),
                        plane_at(planes, 3 + slot, dx, dy)} *
                   w;
          };
          entries.set_normal_map(i, vector_at(layout.tangent), vector_at(layout.bitangent),
                                 normal->texel.color);
        }
        entries.add_to_run(i, material_of(t));
        if (g == 0) mixed.push_back({pixel, std::uint32_t(i), 0, covered});
        mixed.back().entry_count++;
      }
    }
    if constexpr (kMode != ShadingMode::phong) {
      acc += float(samples - covered) * background;
      if (bytes)
        loose.add(std::uint16_t(px - r.tile_x), acc * inv_samples);
      else
        r.color.pixels[pixel] = acc * inv_samples;
    }
  };

  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    Color* row = &r.color.at(r.tile_x, py);  // row[i] is pixel tile_x + i
    const std::uint32_t* tile_row = visible + std::size_t(py - r.tile_y) * kTileSize * samples;
    const std::uint32_t* ids;  // per pixel of the row, from tile_x
    if (samples == 1) {
      ids = tile_row;
    } else {
      whole_pixel_ids(tile_row, samples, r.tile_x1 - r.tile_x + 1, row_ids.data());
      ids = row_ids.data();
    }
    ids -= r.tile_x;
    for (int px = r.tile_x; px <= r.tile_x1;) {
      const std::uint32_t id = ids[px];
      const int end = run_end(ids, px, r.tile_x1);
      const int n = end - px;
      if (id == kNoTriangle) {
        if (phong_bytes)
          add_piece(kBackgroundPiece, px, py, n), px = end;
        else if (bytes)
          put_bytes(px, end, background_bytes), px = end;
        else
          for (; px < end; ++px) row[px - r.tile_x] = background;
        continue;
      }
      if (id == kMixedPixel) {
        // The runs' whole-vector stores reach past their entries: made before these entries.
        evaluate_row_runs(py);
        for (; px < end; ++px)
          resolve_mixed(px, py, tile_row + std::size_t(px - r.tile_x) * samples);
        continue;
      }
      const float* planes = r.setups.planes(id);
      // A textured flat or Gouraud run: its colours now, its texels with the row's other
      // textured runs' (finish_textured_row).
      const TriangleSetup& run_triangle = r.setups.triangle(id);
      if (kMode != ShadingMode::phong && frame.samples_maps &&
          material_of(run_triangle)->maps.diffuse) {
        const int at = textured.pixels;
        float* const channel[3] = {&textured.lit[0][std::size_t(at)],
                                   &textured.lit[1][std::size_t(at)],
                                   &textured.lit[2][std::size_t(at)]};
        float* const texel[3] = {&textured.texel[0][std::size_t(at)],
                                 &textured.texel[1][std::size_t(at)],
                                 &textured.texel[2][std::size_t(at)]};
        if constexpr (kMode == ShadingMode::gouraud) {
          const int c = 1 + layout.color;
          const PlaneOutput outputs[3] = {
              {c, true, channel[0]}, {c + 1, true, channel[1]}, {c + 2, true, channel[2]}};
          evaluate(planes, outputs, 3, px, py, n);
        } else {
          const Color c = flat_color(run_triangle);
          for (std::size_t k = 0; k < 3; ++k) std::fill_n(channel[k], n, c[k]);
        }
        textured.batch.add(frame, py, material_of(run_triangle)->maps.diffuse, {planes, px, n},
                           texel);
        textured.runs[std::size_t(textured.run_count++)] = {px, n, at};
        textured.pixels += n;
        px = end;
        continue;
      }
      if constexpr (kMode == ShadingMode::flat) {
        const Color c = flat_color(r.setups.triangle(id));
        if (bytes) {
          put_bytes(px, end, bytes_of(c));
        } else {
          Color* run = row + (px - r.tile_x);
          for (int j = 0; j < n; ++j) run[j] = c;
        }
      } else if constexpr (kMode == ShadingMode::gouraud) {
        if (bytes) {
          frame.lanes->planes_to_unorm8(planes, 1 + layout.color, px, py, n,
                                        row_bytes.data() + 3 * std::size_t(px - r.tile_x));
          px = end;
          continue;
        }
        std::array<float, 3 * (kTileSize + kMaxLanes)> rgb;
        float* channel[3] = {rgb.data(), rgb.data() + kTileSize + kMaxLanes,
                             rgb.data() + 2 * (kTileSize + kMaxLanes)};
        const int c = 1 + layout.color;
        const PlaneOutput outputs[3] = {
            {c, true, channel[0]}, {c + 1, true, channel[1]}, {c + 2, true, channel[2]}};
        evaluate(planes, outputs, 3, px, py, n);
        Color* run = row + (px - r.tile_x);
        for (int j = 0; j < n; ++j) run[j] = {channel[0][j], channel[1][j], channel[2][j]};
      } else {
        const TriangleSetup& t = r.setups.triangle(id);
        const std::size_t i = entries.count;
        row_runs[std::size_t(row_run_count++)] = {planes, px, n, i};  // evaluated after the row
        const float back = t.facing == Facing::back ? 1.0f : 0.0f;
        std::fill_n(&entries.back[i], n, back);
        if (phong_bytes) {
          add_piece(std::uint32_t(i), px, py, n);
        } else {
          const auto first_pixel = std::uint32_t(r.color.index(px, py));
          for (int j = 0; j < n; ++j) {
            entries.weight[i + std::size_t(j)] = 0;  // the pixel's only entry
            pixel_of[i + std::size_t(j)] = first_pixel + std::uint32_t(j);
          }
        }
        entries.add_to_run(i, material_of(t), i + std::size_t(n));
        // The texels the kernel's run needs (shade_phong_entries), at the pixel centres.
        if (frame.samples_maps)
          for (MapSlot slot : kMapSlots)
            if (const TextureMap& map = material_of(t)->maps[slot]) {
              auto& channels = entries.texel[std::size_t(slot)];
              float* const texel[3] = {&channels[0][i], &channels[1][i], &channels[2][i]};
              texel_batches[std::size_t(slot)].add(frame, py, map, {planes, px, n}, texel);
            }
        if (frame.pixel_maps)
          for (PixelMap m : kPixelMaps)
            if (const TextureMap& map = material_of(t)->maps.pixel[m]) {
              auto& channels = entries.pixel_texel[std::size_t(m)];
              float* const texel[3] = {&channels[0][i], &channels[1][i], &channels[2][i]};
              texel_batches[kFirstPixelMapBatch + std::size_t(m)].add(frame, py, map,
                                                                      {planes, px, n}, texel);
            }
        // A normal map's texels and the tangent frames it turns the normals in.
        if (layout.tangent >= 0 && material_of(t)->maps.normal) {
          float* const texel[3] = {&entries.normal_texel[0][i], &entries.normal_texel[1][i],
                                   &entries.normal_texel[2][i]};
          texel_batches[4].add(frame, py, material_of(t)->maps.normal, {planes, px, n}, texel);
          const int tp = 1 + layout.tangent, bp = 1 + layout.bitangent;
          const PlaneOutput frames[6] = {
              {tp, true, &entries.tangent[0][i]},       {tp + 1, true, &entries.tangent[1][i]},
              {tp + 2, true, &entries.tangent[2][i]},   {bp, true, &entries.bitangent[0][i]},
              {bp + 1, true, &entries.bitangent[1][i]}, {bp + 2, true, &entries.bitangent[2][i]}};
          evaluate(planes, frames, 6, px, py, n);
        }
        entries.count += std::size_t(n);
      }
      px = end;
    }
    evaluate_row_runs(py);
    if constexpr (kMode != ShadingMode::phong) finish_textured_row(py, row);
    if (bytes && !phong_bytes) {
      loose.write(*frame.lanes, row_bytes.data());
      copy_past_cache(r.targets.color8->row(py) + 3 * std::size_t(r.tile_x), row_bytes.data(),
                      3 * std::size_t(r.tile_x1 - r.tile_x + 1));
    }
  }
  if constexpr (kMode == ShadingMode::phong) {
    shade_phong_entries(frame, entries, false, NormalForm::as_given);
    auto mixed_color = [&](const MixedPixel& m) {
      Color acc;
      for (std::uint32_t i = m.first_entry; i < m.first_entry + m.entry_count; ++i)
        acc += entries.weight[i] * entries.color_of(i);
      acc += float(samples - m.covered) * background;
      return acc * inv_samples;
    };
    if (!phong_bytes) {
      Color* image = r.color.pixels;
      for (std::size_t i = 0; i < entries.count; ++i)
        if (entries.weight[i] == 0) image[pixel_of[i]] = entries.color_of(i);
      for (const MixedPixel& m : mixed) image[m.pixel] = mixed_color(m);
      return;
    }
    const float* const lit[3] = {entries.color[0].data(), entries.color[1].data(),
                                 entries.color[2].data()};
    for (const PhongPiece& piece : pieces) {
      std::uint8_t* out = tile_bytes.data() + 3 * std::size_t(piece.pixel);
      if (piece.what == kBackgroundPiece) {
        fill_bytes(out, piece.count, background_bytes);
      } else {
        const float* const run[3] = {lit[0] + piece.what, lit[1] + piece.what, lit[2] + piece.what};
        frame.lanes->colors_to_unorm8(run, piece.count, out);
      }
    }
    for (const MixedPixel& m : mixed) loose.add(std::uint16_t(m.pixel), mixed_color(m));
    loose.write(*frame.lanes, tile_bytes.data());
    for (int py = r.tile_y; py <= r.tile_y1; ++py)
      copy_past_cache(r.targets.color8->row(py) + 3 * std::size_t(r.tile_x),
                      tile_bytes.data() + 3 * r.color.index(r.tile_x, py),
                      3 * std::size_t(r.tile_x1 - r.tile_x + 1));
  }
}

}  // namespace

void resolve_tile_specialised(const ResolveContext& r) {
  switch (r.frame.input.settings.shading) {
    case ShadingMode::phong: return resolve_tile_simple<ShadingMode::phong>(r);
    case ShadingMode::gouraud: return resolve_tile_simple<ShadingMode::gouraud>(r);
    case ShadingMode::flat: return resolve_tile_simple<ShadingMode::flat>(r);
  }
}

}  // namespace phong::raster
