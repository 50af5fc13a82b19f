// One screen tile: coverage and depth per sample for every triangle binned to it (in order),
// then the resolve: each pixel's samples grouped by triangle, each group shaded once at the
// centroid of its samples, weighted by its coverage. Tiles write disjoint pixels.
#include "coverage.hpp"
#include "pipeline.hpp"
#include "planes.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace phong::raster {

using PHONG_SIMD_TARGET::offset_from_origin;
using PHONG_SIMD_TARGET::plane_at;

namespace {

// The end of the run of equal triangle ids that starts at ids[begin]: the first index up to
// last + 1 whose id differs. Four ids at a time: a run's length is hard to predict, so the
// one-at-a-time loop was a fifth of the Phong resolve, most of it a branch missed per run.
int run_end(const std::uint32_t* ids, int begin, int last) {
  const std::uint32_t id = ids[begin];
  int end = begin + 1;
#if defined(__SSE2__)
  const __m128i wanted = _mm_set1_epi32(int(id));
  for (; end + 4 <= last + 1; end += 4) {
    const __m128i four = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids + end));
    const int same = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(four, wanted)));
    if (same != 0xf) return end + __builtin_ctz(~unsigned(same));
  }
#endif
  while (end <= last && ids[end] == id) ++end;
  return end;
}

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

struct TileBuffers {
  std::vector<std::uint32_t> triangle;  // per sample: index into SetupStage::triangles
  std::vector<std::uint32_t> submission;  // per sample, in a local draw order: CoverageBuffer::submission
  std::vector<float> depth;
  std::vector<Color> color;  // the tile's colours before their 8-bit conversion (ColorFormat::unorm8)
  std::vector<float> drawn_colors;  // ColorPlanes' three planes, when colours are drawn with coverage
};

// Coverage and depth of one triangle for the sample counts the lane kernels do not take (those
// that do not divide the lane count), one sample at a time, with the same edge and depth
// formulas (covers, window_depth) and depth test (ties as CoverageBuffer::submission says).
void rasterize_triangle_by_sample(const TriangleSetup& t, std::uint32_t index,
                                  std::uint32_t submission, int x0, int y0, int x1, int y1,
                                  const CoverageBuffer& buffer,
                                  const std::vector<std::array<int, 2>>& offsets) {
  const int samples = buffer.samples;
  for (int py = y0; py <= y1; ++py) {
    std::size_t k = (std::size_t(py - buffer.tile_y) * kTileSize + (x0 - buffer.tile_x)) * samples;
    for (int px = x0; px <= x1; ++px) {
      for (int s = 0; s < samples; ++s, ++k) {
        const std::int64_t X = std::int64_t(px) * kSubpixel + offsets[s][0];
        const std::int64_t Y = std::int64_t(py) * kSubpixel + offsets[s][1];
        if (!covers(t, X, Y)) continue;
        const float z = window_depth(t, X, Y);
        const bool tie_won =
            buffer.submission && PHONG_SIMD_TARGET::wins_depth_tie(z, buffer.depth[k], submission,
                                                                   buffer.submission[k]);
        if (!(PHONG_SIMD_TARGET::depth_is_less(z, buffer.depth[k]) || tie_won)) continue;
        buffer.depth[k] = z;
        buffer.triangle[k] = index;
        if (buffer.submission) buffer.submission[k] = submission;
      }
    }
  }
}

#if defined(__SSE2__)
// group_samples for four samples without a branch per sample: each sample's id is compared
// with all four at once, giving every sample the count and offset sums of the samples that
// share its id; a sample leads its group where no earlier sample has that id. The leaders are
// written in sample order, so the groups are those of the loop below, in the same order.
int group_four_samples(const std::uint32_t* ids, const std::vector<std::array<int, 2>>& offsets,
                       std::array<SampleGroup, kMaxSamples>& groups) {
  const __m128i id = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids));
  const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
  __m128i count = _mm_setzero_si128(), sum_x = count, sum_y = count, follows = count;
  auto each = [&](auto t) {
    const __m128i same = _mm_cmpeq_epi32(id, _mm_shuffle_epi32(id, t.value * 0x55));
    count = _mm_sub_epi32(count, same);  // same is -1 where equal
    sum_x = _mm_add_epi32(sum_x, _mm_and_si128(same, _mm_set1_epi32(offsets[t.value][0])));
    sum_y = _mm_add_epi32(sum_y, _mm_and_si128(same, _mm_set1_epi32(offsets[t.value][1])));
    // A sample after t with t's id is not the first of its group.
    const __m128i after_t = _mm_cmpgt_epi32(lane, _mm_set1_epi32(t.value));
    follows = _mm_or_si128(follows, _mm_and_si128(same, after_t));
  };
  each(std::integral_constant<int, 0>{}), each(std::integral_constant<int, 1>{});
  each(std::integral_constant<int, 2>{}), each(std::integral_constant<int, 3>{});
  const __m128i background = _mm_cmpeq_epi32(id, _mm_set1_epi32(int(kNoTriangle)));
  const __m128i not_leading = _mm_or_si128(follows, background);
  const int leads = ~_mm_movemask_ps(_mm_castsi128_ps(not_leading)) & 0xf;
  alignas(16) std::int32_t counts[4], xs[4], ys[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(counts), count);
  _mm_store_si128(reinterpret_cast<__m128i*>(xs), sum_x);
  _mm_store_si128(reinterpret_cast<__m128i*>(ys), sum_y);
  int group_count = 0;
  for (int s = 0; s < 4; ++s) {  // every sample written, the next place taken only by a leader
    groups[std::size_t(group_count)] = {ids[s], counts[s], xs[s], ys[s]};
    group_count += (leads >> s) & 1;
  }
  return group_count;
}
#endif

}  // namespace

int group_samples(const std::uint32_t* ids, const std::vector<std::array<int, 2>>& offsets,
                  std::array<SampleGroup, kMaxSamples>& groups) {
#if defined(__SSE2__)
  if (offsets.size() == 4) return group_four_samples(ids, offsets, groups);
#endif
  return group_samples_one_by_one(ids, offsets, groups);
}

int group_samples_one_by_one(const std::uint32_t* ids,
                             const std::vector<std::array<int, 2>>& offsets,
                             std::array<SampleGroup, kMaxSamples>& groups) {
  int group_count = 0;
  for (std::size_t s = 0; s < offsets.size(); ++s) {
    const std::uint32_t id = ids[s];
    if (id == kNoTriangle) continue;
    int g = 0;
    while (g < group_count && groups[g].triangle != id) ++g;
    if (g == group_count) groups[group_count++] = {id, 0, 0, 0};
    groups[g].count++;
    groups[g].sum_x += offsets[s][0];
    groups[g].sum_y += offsets[s][1];
  }
  return group_count;
}

namespace {

using Bytes3 = std::array<std::uint8_t, 3>;
Bytes3 bytes_of(const Color& c) { return {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b)}; }

// `count` pixels of one colour from p, 16 pixels (48 bytes) a copy: byte by byte, the
// background of a model's tiles was an eighth of the Phong resolve's samples (the bunny).
void fill_bytes(std::uint8_t* p, int count, const Bytes3& rgb) {
  if (count >= 16) {
    std::array<std::uint8_t, 48> sixteen;
    for (std::size_t i = 0; i < 16; ++i) std::copy_n(rgb.data(), 3, &sixteen[3 * i]);
    for (; count >= 16; count -= 16, p += 48) std::copy_n(sixteen.data(), 48, p);
  }
  for (; count > 0; --count, p += 3) std::copy_n(rgb.data(), 3, p);
}

// What the resolve found to shade in a tile, in pixel order: one entry per pixel and triangle it
// shows. Phong entries are shaded together afterwards, in SIMD lanes, in runs of one material;
// flat and Gouraud entries get their colour at once. Arrays are structures of arrays so that a
// run is contiguous lanes.
struct ShadeEntries {
  std::vector<float> position[3], normal[3], back, vertex_color[3];
  std::vector<float> color[3], terms[4][3];
  std::vector<float> weight, view_depth;
  struct Run {
    std::size_t begin, end;
    const SurfaceMaterial* material;
  };
  std::vector<Run> runs;
  std::size_t count = 0;

  // Room for n entries, and for the lanes a kernel writes past the last one.
  void reserve(std::size_t n) {
    auto grow = [n](std::vector<float>& v) {
      if (v.size() < n + kMaxLanes) v.resize(n + kMaxLanes);
    };
    for (int k = 0; k < 3; ++k) {
      grow(position[k]), grow(normal[k]), grow(vertex_color[k]), grow(color[k]);
      for (auto& term : terms) grow(term[k]);
    }
    grow(back), grow(weight), grow(view_depth);
    count = 0;
    runs.clear();
  }

  std::size_t add(const Fragment& f, Facing facing, float w) {
    std::size_t i = count++;
    for (std::size_t k = 0; k < 3; ++k) {
      position[k][i] = f.position[k];
      normal[k][i] = f.normal[k];
      vertex_color[k][i] = f.vertex_color[k];
    }
    back[i] = facing == Facing::back ? 1.0f : 0.0f;
    weight[i] = w;
    view_depth[i] = f.view_depth;
    return i;
  }
  void set_color(std::size_t i, const Color& c, const ShadedTerms* t) {
    for (std::size_t k = 0; k < 3; ++k) color[k][i] = c[k];
    if (t) {
      const Color* parts[4] = {&t->emissive, &t->ambient, &t->diffuse, &t->specular};
      for (int p = 0; p < 4; ++p)
        for (std::size_t k = 0; k < 3; ++k) terms[p][k][i] = (*parts[p])[k];
    }
  }
  // Phong: entries [i, end) wait for the kernel, in the run of their material.
  void add_to_run(std::size_t i, const SurfaceMaterial* m, std::size_t end) {
    if (runs.empty() || runs.back().material != m || runs.back().end != i) runs.push_back({i, i, m});
    runs.back().end = end;
  }
  void add_to_run(std::size_t i, const SurfaceMaterial* m) { add_to_run(i, m, i + 1); }
  Color color_of(std::size_t i) const { return {color[0][i], color[1][i], color[2][i]}; }
  Color term_of(int p, std::size_t i) const {
    return {terms[p][0][i], terms[p][1][i], terms[p][2][i]};
  }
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
  ColorTarget color;
  int tile_x, tile_y, tile_x1, tile_y1;
};

// The Phong entries of the tile, through the lighting kernel, one run of a material at a time.
// normal_form: unit for the normals of fragments (fragment_at normalised them), as_given for
// the planes' values (evaluate_surface leaves them to the kernel).
void shade_phong_entries(const FrameContext& frame, ShadeEntries& e, bool want_terms,
                         NormalForm normal_form) {
  const DrawInput& in = frame.input;
  for (const ShadeEntries::Run& run : e.runs) {
    const std::size_t b = run.begin;
    PointArrays points;
    points.normal_form = normal_form;
    ShadedArrays out;
    float* terms[4][3];
    for (int k = 0; k < 3; ++k) {
      points.position[k] = e.position[k].data() + b;
      points.normal[k] = e.normal[k].data() + b;
      out.color[k] = e.color[k].data() + b;
      for (int p = 0; p < 4; ++p) terms[p][k] = e.terms[p][k].data() + b;
    }
    if (takes_vertex_colors(*run.material, in.mesh))
      for (int k = 0; k < 3; ++k) points.color[k] = e.vertex_color[k].data() + b;
    points.back = e.back.data() + b;
    if (want_terms) out.terms = terms;
    frame.kernel->shade_points(points, run.end - b, frame.eye(), run.material->material, in.lights, in.lighting, out);
  }
}

// Shades each pixel once per triangle it shows. kOneSample: the pixel centre is the only
// sample, so a pixel is its triangle's colour or the background, with no grouping or weights.
template <bool kOneSample>
void resolve_tile(const ResolveContext& r) {
  const RenderSettings& settings = r.frame.input.settings;
  const int samples = kOneSample ? 1 : int(r.offsets.size());
  const bool want_terms = settings.aovs.any_term();
  const bool phong = settings.shading == ShadingMode::phong;
  const bool flat_lit = lights_triangles(r.frame);  // flat colours from light_kept_triangles

  static thread_local ShadeEntries entries;
  static thread_local std::vector<std::uint32_t> first_entry, entry_count;
  const int width = r.tile_x1 - r.tile_x + 1, height = r.tile_y1 - r.tile_y + 1;
  entries.reserve(std::size_t(width) * height * samples);
  first_entry.resize(std::size_t(kTileSize) * kTileSize);
  entry_count.resize(std::size_t(kTileSize) * kTileSize);

  // One fragment of triangle t at (x, y), with its coverage weight.
  auto add = [&](std::uint32_t index, double x, double y, float weight) {
    const TriangleSetup& t = r.setups.triangle(index);
    Fragment f = fragment_at(r.frame, t, r.setups.planes(index), float(x), float(y));
    std::size_t i = entries.add(f, t.facing, weight);
    if (phong) {
      entries.add_to_run(i, f.material);
      return;
    }
    if (flat_lit) {
      entries.set_color(i, r.setups.flat_color[t.triangle],
                        want_terms ? &r.setups.flat_terms[t.triangle] : nullptr);
      return;
    }
    ShadedTerms terms{};
    Color c = shade_fragment(r.frame, r.vertices, t, f, want_terms ? &terms : nullptr);
    entries.set_color(i, c, want_terms ? &terms : nullptr);
  };

  std::array<SampleGroup, kMaxSamples> groups;
  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    for (int px = r.tile_x; px <= r.tile_x1; ++px) {
      const std::size_t pixel = std::size_t(py - r.tile_y) * kTileSize + (px - r.tile_x);
      const std::size_t base = pixel * samples;
      first_entry[pixel] = std::uint32_t(entries.count);
      if constexpr (kOneSample) {
        std::uint32_t id = r.buffers.triangle[base];
        if (id != kNoTriangle) add(id, px + 0.5, py + 0.5, 1.0f);
      } else {
        const int group_count = group_samples(&r.buffers.triangle[base], r.offsets, groups);
        for (int g = 0; g < group_count; ++g)
          add(groups[g].triangle, groups[g].mean_x(px), groups[g].mean_y(py), float(groups[g].count));
      }
      entry_count[pixel] = std::uint32_t(entries.count) - first_entry[pixel];
    }
  }

  if (phong) shade_phong_entries(r.frame, entries, want_terms, NormalForm::unit);

  const ImageTargets& out = r.targets;
  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    for (int px = r.tile_x; px <= r.tile_x1; ++px) {
      const std::size_t pixel = std::size_t(py - r.tile_y) * kTileSize + (px - r.tile_x);
      const std::size_t first = first_entry[pixel], count = entry_count[pixel];
      if constexpr (kOneSample) {
        if (count == 0) {
          r.color.at(px, py) = settings.background;
          if (out.emissive) out.emissive->at(px, py) = {};
          if (out.ambient) out.ambient->at(px, py) = {};
          if (out.diffuse) out.diffuse->at(px, py) = {};
          if (out.specular) out.specular->at(px, py) = {};
          if (out.normal) out.normal->at(px, py) = {};
          if (out.depth) out.depth->at(px, py) = {};
          continue;
        }
        r.color.at(px, py) = entries.color_of(first);
        if (out.emissive) out.emissive->at(px, py) = entries.term_of(0, first);
        if (out.ambient) out.ambient->at(px, py) = entries.term_of(1, first);
        if (out.diffuse) out.diffuse->at(px, py) = entries.term_of(2, first);
        if (out.specular) out.specular->at(px, py) = entries.term_of(3, first);
        if (out.normal)
          out.normal->at(px, py) = {entries.normal[0][first], entries.normal[1][first],
                                    entries.normal[2][first]};
        if (out.depth) out.depth->at(px, py) = splat<Color>(entries.view_depth[first]);
        continue;
      }
      Accumulated acc;
      int covered = 0;
      for (std::size_t i = first; i < first + count; ++i) {
        float weight = entries.weight[i];
        covered += int(weight);
        acc.color += weight * entries.color_of(i);
        if (want_terms) {
          acc.emissive += weight * entries.term_of(0, i);
          acc.ambient += weight * entries.term_of(1, i);
          acc.diffuse += weight * entries.term_of(2, i);
          acc.specular += weight * entries.term_of(3, i);
        }
        acc.normal += weight * Vec3{entries.normal[0][i], entries.normal[1][i], entries.normal[2][i]};
        acc.depth += weight * entries.view_depth[i];
      }
      const float inv_samples = 1.0f / float(samples);
      acc.color += float(samples - covered) * settings.background;
      r.color.at(px, py) = acc.color * inv_samples;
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

// A pixel whose samples show more than one triangle (or a triangle and the background), in the
// multi-sample resolve: its entries and how many of its samples are covered.
struct MixedPixel {
  std::uint32_t pixel;  // in the colour target (the image, or the tile's colours and bytes)
  std::uint32_t first_entry, entry_count;
  int covered;
};
inline constexpr std::uint32_t kMixedPixel = 0xfffffffeu;

// For `pixels` pixels of a row of the visibility buffer (`samples` ids each): the triangle all
// of a pixel's samples show, or kMixedPixel. No branch per sample: the loop that compared and
// branched on each sample had nearly half of the 4-sample Gouraud resolve's samples, most of
// them on its branch (perf, the built-in scene; docs/performance.md, session 9).
void whole_pixel_ids(const std::uint32_t* ids, int samples, int pixels, std::uint32_t* out) {
  int p = 0;  // the pixels the SSE2 loops leave go through the plain one
#if defined(__SSE2__)
  if (samples == 4) {
    // Four pixels at a time: their ids transposed so that each register holds one sample of
    // each pixel, compared with the first sample's.
    const __m128i mixed = _mm_set1_epi32(int(kMixedPixel));
    for (; p + 4 <= pixels; p += 4, ids += 16) {
      const __m128i* four = reinterpret_cast<const __m128i*>(ids);
      const __m128i p0 = _mm_loadu_si128(four), p1 = _mm_loadu_si128(four + 1);
      const __m128i p2 = _mm_loadu_si128(four + 2), p3 = _mm_loadu_si128(four + 3);
      const __m128i low01 = _mm_unpacklo_epi32(p0, p1), high01 = _mm_unpackhi_epi32(p0, p1);
      const __m128i low23 = _mm_unpacklo_epi32(p2, p3), high23 = _mm_unpackhi_epi32(p2, p3);
      const __m128i s0 = _mm_unpacklo_epi64(low01, low23), s1 = _mm_unpackhi_epi64(low01, low23);
      const __m128i s2 = _mm_unpacklo_epi64(high01, high23), s3 = _mm_unpackhi_epi64(high01, high23);
      const __m128i same = _mm_and_si128(_mm_cmpeq_epi32(s0, s1),
                                         _mm_and_si128(_mm_cmpeq_epi32(s0, s2), _mm_cmpeq_epi32(s0, s3)));
      const __m128i id = _mm_or_si128(_mm_and_si128(same, s0), _mm_andnot_si128(same, mixed));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + p), id);
    }
  } else if (samples % 4 == 0) {
    const __m128i zero = _mm_setzero_si128();
    for (; p < pixels; ++p, ids += samples) {
      const __m128i first = _mm_set1_epi32(int(ids[0]));
      __m128i differ = zero;
      for (int s = 0; s < samples; s += 4)
        differ = _mm_or_si128(differ, _mm_xor_si128(first, _mm_loadu_si128(
                                                               reinterpret_cast<const __m128i*>(ids + s))));
      const bool same = _mm_movemask_epi8(_mm_cmpeq_epi32(differ, zero)) == 0xffff;
      out[p] = same ? ids[0] : kMixedPixel;
    }
  }
#endif
  for (; p < pixels; ++p, ids += samples) {
    std::uint32_t differ = 0;
    for (int s = 1; s < samples; ++s) differ |= ids[s] ^ ids[0];
    out[p] = differ == 0 ? ids[0] : kMixedPixel;
  }
}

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
  const FrameContext& frame = r.frame;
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
  auto material_of = [&](const TriangleSetup& t) {
    return &in.materials[t.material];
  };
  const float inv_samples = 1.0f / float(samples);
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
  SurfaceOutputs surface{1 + layout.normal, 1 + layout.position, colors ? 1 + layout.color : -1,
                         {}, {}, {}};
  for (std::size_t k = 0; k < 3; ++k) {
    surface.normal[k] = entries.normal[k].data();
    surface.position[k] = entries.position[k].data();
    surface.color[k] = entries.vertex_color[k].data();
  }
  // The values of the row's runs so far, in one call (the normals are normalised later, in the
  // lighting kernel).
  auto evaluate_row_runs = [&](int py) {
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
  const bool bytes = r.targets.color8 != nullptr;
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
        acc += float(groups[g].count) * lit;
      } else if constexpr (kMode == ShadingMode::flat) {
        acc += float(groups[g].count) * flat_color(r.setups.triangle(id));
      } else {
        const TriangleSetup& t = r.setups.triangle(id);
        const std::size_t i = entries.count++;
        const int p = 1 + layout.position, nrm = 1 + layout.normal;
        for (int k = 0; k < 3; ++k) {
          entries.position[k][i] = plane_at(planes, p + k, dx, dy) * w;
          entries.normal[k][i] = plane_at(planes, nrm + k, dx, dy);  // normalised in the kernel
          if (colors) entries.vertex_color[k][i] = plane_at(planes, 1 + layout.color + k, dx, dy) * w;
        }
        entries.back[i] = t.facing == Facing::back ? 1.0f : 0.0f;
        entries.weight[i] = float(groups[g].count);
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
        const PlaneOutput outputs[3] = {{c, true, channel[0]}, {c + 1, true, channel[1]},
                                        {c + 2, true, channel[2]}};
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
        entries.count += std::size_t(n);
      }
      px = end;
    }
    evaluate_row_runs(py);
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

// The colours cover_and_color drew into the tile's ColorPlanes, into the image: a pixel no
// triangle won (its depth still the clear value) shows the background. 8-bit images are
// written by the lanes, float ones here.
void resolve_drawn_colors(const ResolveContext& r, const ColorPlanes& colors) {
  const Color background = r.frame.input.settings.background;
  const int width = r.tile_x1 - r.tile_x + 1;
  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    const std::size_t first = std::size_t(py - r.tile_y) * kTileSize;
    if (Image8* image = r.targets.color8) {
      r.frame.lanes->drawn_row_to_unorm8(r.buffers.depth.data(), colors, first, kClearDepth, background,
                                         width, image->row(py) + 3 * std::size_t(r.tile_x));
      continue;
    }
    const float* depth = r.buffers.depth.data() + first;
    const float *red = colors.channel[0] + first, *green = colors.channel[1] + first,
                *blue = colors.channel[2] + first;
    Color* row = &r.color.at(r.tile_x, py);
    for (int i = 0; i < width; ++i)
      row[i] = depth[i] < kClearDepth ? Color{red[i], green[i], blue[i]} : background;
  }
}

// Whether no triangle was binned to the tile.
bool tile_is_empty(const SetupStage& setups, int tile) {
  for (int c = 0; c < setups.chunk_count; ++c)
    if (!setups.chunks[std::size_t(c)].bin(tile).empty()) return false;
  return true;
}

// Pixels [x0, x1] x [y0, y1] of the colour image (float or 8 bits) as the background.
void write_background(const Color& background, const ImageTargets& targets, int x0, int y0,
                      int x1, int y1) {
  const auto width = std::size_t(x1 - x0 + 1);
  if (Image* image = targets.color) {
    for (int y = y0; y <= y1; ++y) std::fill_n(&image->at(x0, y), width, background);
    return;
  }
  std::array<std::uint8_t, 3 * kTileSize> row;
  fill_bytes(row.data(), int(width), bytes_of(background));
  for (int y = y0; y <= y1; ++y)
    copy_past_cache(targets.color8->row(y) + 3 * std::size_t(x0), row.data(), 3 * width);
  end_copies_past_cache();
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

  // Gouraud at one sample with no extra images: a sample's colour is its triangle's planes at
  // the pixel centre, so the coverage kernel writes it at once and there is no resolve pass.
  const bool draw_colors = settings.shading == ShadingMode::gouraud && samples == 1 && !settings.aovs.any();
  // The specialised resolve needs the samples centred on the pixel, and a whole pixel of one
  // triangle to weigh exactly what one sample does (a power of two: (S c) / S == c).
  int sum_x = 0, sum_y = 0;
  for (const auto& offset : offsets) sum_x += offset[0], sum_y += offset[1];
  const bool centred = sum_x == samples * int(kSubpixel) / 2 && sum_y == samples * int(kSubpixel) / 2;
  const bool simple = centred && (samples & (samples - 1)) == 0 && !settings.aovs.any();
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
  const bool in_lanes = lanes.covers_samples(samples);
  static thread_local LanePattern pattern;
  if (in_lanes) pattern = lane_pattern(lanes.lanes, offsets.data(), samples);
  // In a local draw order, each sample's triangle's number in the mesh breaks depth ties. Not
  // cleared: it is read only where a triangle was drawn (CoverageBuffer).
  std::uint32_t* submission = nullptr;
  if (frame.submission) {
    buffers.submission.resize(tile_samples + kMaxLanes);
    submission = buffers.submission.data();
  }
  const CoverageBuffer coverage{buffers.triangle.data(), buffers.depth.data(), tile_x, tile_y,
                                samples, &pattern, submission};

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
      int x0 = std::max(t.min_x, tile_x), x1 = std::min(t.max_x, tile_x1);
      int y0 = std::max(t.min_y, tile_y), y1 = std::min(t.max_y, tile_y1);
      if (x0 > x1 || y0 > y1) continue;
      // A triangle larger than a tile: only its part here, trivially rejected or with the edges
      // it is wholly inside dropped (fit_to_tile_part). Not for the many small ones that cross
      // a tile's border: for them the test cost more than it saved (measured).
      const bool large = t.max_x - t.min_x >= kTileSize || t.max_y - t.min_y >= kTileSize;
      if (large && !fit_to_tile_part(t, x0, y0, x1, y1, frame.viewport, fitted)) continue;
      const TriangleSetup& part = large ? fitted : t;
      const std::uint32_t in_mesh = frame.submission ? frame.submission[t.triangle] : 0;
      if (draw_colors)
        lanes.cover_and_color(part, chunk.planes + place * setups.plane_stride, in_mesh, x0, y0,
                              x1, y1, coverage, drawn);
      else if (in_lanes)
        lanes.cover(part, id, in_mesh, x0, y0, x1, y1, coverage);
      else
        rasterize_triangle_by_sample(part, id, in_mesh, x0, y0, x1, y1, coverage, offsets);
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
  const ResolveContext context{frame, vertices, setups, targets, offsets, buffers, color,
                                tile_x,  tile_y,   tile_x1, tile_y1};
  if (draw_colors)
    resolve_drawn_colors(context, drawn);
  else if (simple && settings.shading == ShadingMode::phong)
    resolve_tile_simple<ShadingMode::phong>(context);
  else if (simple && settings.shading == ShadingMode::gouraud)
    resolve_tile_simple<ShadingMode::gouraud>(context);
  else if (simple && settings.shading == ShadingMode::flat)
    resolve_tile_simple<ShadingMode::flat>(context);
  else if (samples == 1)
    resolve_tile<true>(context);
  else
    resolve_tile<false>(context);

  if (targets.color8 && !draw_colors && !simple) {
    static_assert(sizeof(Color) == 3 * sizeof(float));
    const auto width = std::size_t(tile_x1 - tile_x + 1);
    std::array<std::uint8_t, 3 * kTileSize> row;
    for (int py = tile_y; py <= tile_y1; ++py) {
      to_unorm8(reinterpret_cast<const float*>(&color.at(tile_x, py)), row.data(), 3 * width);
      copy_past_cache(targets.color8->row(py) + 3 * std::size_t(tile_x), row.data(), 3 * width);
    }
  }
  if (targets.color8) end_copies_past_cache();
}

}  // namespace phong::raster
