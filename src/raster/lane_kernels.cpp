// The rasterizer's lane kernels for one instruction set (see lane_kernels.hpp). Compiled once
// per target with PHONG_SIMD_TARGET naming its namespace and PHONG_SIMD_LANES its width; the
// scalar target uses 4 lanes of the baseline SSE2. Built with -ffp-contract=off: each lane must
// round exactly as the scalar paths do, and does, calling the same formulas (project.hpp,
// planes.hpp, coverage.hpp) with vectors.
//
// Everything here lives in the target's namespace, the formulas' headers included: code
// compiled for AVX-512 must never become the copy that other files link to. What it calls of
// shared headers with plain types (std::array's operator[], ...) is inlined, the kernels being
// optimised in every build, and the test simd_kernel_symbols fails on any copy left. One file
// of over 400 lines because the build compiles one source per target and the table at its end
// (kRasterLanes) gathers its kernels.
#include "lane_kernels.hpp"
#include "coverage.hpp"
#include "phong/image/unorm8_rule.hpp"
#include "phong/math/lanes.hpp"
#include "phong/texture/sample_lanes.hpp"
#include "pipeline.hpp"
#include "planes.hpp"
#include "project.hpp"
#include "uv_footprint.hpp"

#include <algorithm>
#include <utility>

#ifndef PHONG_SIMD_LANES
#define PHONG_SIMD_LANES 1
#endif

namespace phong::raster::PHONG_SIMD_TARGET {

namespace {

constexpr int kN = PHONG_SIMD_LANES < 4 ? 4 : PHONG_SIMD_LANES;
static_assert(kN <= kMaxLanes);

using Vectors = simd::PHONG_SIMD_TARGET::LaneVectors<kN>;
using Int32s = Vectors::Int32;
using Uint32s = Vectors::Uint32;
using Int64s = Vectors::Int64;
using Floats = Vectors::Float;
using Doubles = Vectors::Double;
using Bytes = Vectors::Bytes;

template <class V>
V load(const void* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
void store(void* p, const V& v) {
  __builtin_memcpy(p, &v, sizeof v);
}

Int32s iota() {
  Int32s v;
  for (int j = 0; j < kN; ++j) v[j] = j;
  return v;
}

bool any_lane(Int32s mask) { return any(simd::PHONG_SIMD_TARGET::Mask<kN>{mask}); }

// A pixel centre's offset from the planes' origin in float (planes.hpp), for a group of lanes'
// columns and for a row.
Floats plane_dx(const float* planes, const Int32s& pixel_x) {
  return offset_from_origin(pixel_centre<Floats>(pixel_x), planes[0]);
}
float plane_dy(const float* planes, int pixel_y) {
  return offset_from_origin(pixel_centre<float>(pixel_y), planes[1]);
}

template <class V>
V select(const Int32s& mask, const V& yes, const V& no) {
  return V((Int32s(yes) & mask) | (Int32s(no) & ~mask));
}

// The edge tests in lanes of `Edges` (32-bit when the triangle is small enough for every value
// to fit, 64-bit otherwise: TriangleSetup::narrow_edges), the depth in double as
// window_depth evaluates it, the depth test and the writes masked per lane. kColor (one sample
// per pixel only): the samples that pass take the triangle's colour, not its id. kTies: depth
// ties go to the triangle first in the mesh (CoverageBuffer::submission). kSplit: more samples
// a pixel than lanes, each pixel's in several groups (LanePattern); else one group a step.
template <class Edges, class Edge, bool kColor, bool kTies, bool kSplit>
void cover_rows(const TriangleSetup& t, std::uint32_t id, std::uint32_t submission,
                const float* planes, int x0, int y0, int x1, int y1, const CoverageBuffer& buffer,
                const ColorPlanes* colors) {
  static_assert(!(kColor && kSplit));
  const LanePattern& pattern = *buffer.pattern;
  // Read once: the stores below could alias the pattern.
  constexpr int kGroupSlots = kSplit ? (kMaxPatternEntries + kN - 1) / kN : 1;
  const int groups = kSplit ? pattern.groups : 1;
  const int group_pixels = pattern.pixels;
  const std::size_t step_entries = std::size_t(pattern.entries);
  Edges lane_offset[kGroupSlots][3];
  Doubles lane_x[kGroupSlots], lane_y[kGroupSlots];
  Int32s first_room[kGroupSlots];  // pixels left in the row, per lane
  for (int g = 0; g < groups; ++g) {
    const std::size_t first = std::size_t(g) * kN;
    const Int32s lane_dx = load<Int32s>(pattern.dx.data() + first);
    const Int32s lane_dy = load<Int32s>(pattern.dy.data() + first);
    const Edges dx = __builtin_convertvector(lane_dx, Edges);
    const Edges dy = __builtin_convertvector(lane_dy, Edges);
    for (int i = 0; i < 3; ++i) lane_offset[g][i] = Edge(t.a[i]) * dx + Edge(t.b[i]) * dy;
    lane_x[g] = __builtin_convertvector(lane_dx, Doubles);
    lane_y[g] = __builtin_convertvector(lane_dy, Doubles);
    first_room[g] = (x1 - x0) - load<Int32s>(pattern.pixel.data() + first);
  }
  Edge group_step[3], row_step[3], row[3];
  const std::int64_t X0 = std::int64_t(x0) * kSubpixel, Y0 = std::int64_t(y0) * kSubpixel;
  for (int i = 0; i < 3; ++i) {
    group_step[i] = Edge(t.a[i] * kSubpixel * group_pixels);
    row_step[i] = Edge(t.b[i] * kSubpixel);
    row[i] = Edge(edge_at(t, std::size_t(i), X0, Y0));
  }
  const Uint32s triangle_id = Uint32s{} + id;
  const Uint32s own_submission = Uint32s{} + submission;
  const int samples = buffer.samples;
  // What changes from one step to the next is stepped where the step is exact: the edges
  // (integers: one value per edge, added to the lanes' offsets), the lanes' room to the row's
  // end and, for the colour planes, the pixel centres in float (whole numbers and a half below
  // 2^23), so every value is the one the direct formula gives (plane_dx). The samples' X in
  // double is made again, and the edges are not stepped as whole vectors: as loop-carried
  // vectors of 8 doubles or 8 64-bit integers they go through memory on AVX2.
  const Floats centre_step = Floats{} + float(group_pixels);
  const Floats first_centre = pixel_centre<Floats>(load<Int32s>(pattern.pixel.data()) + x0);
  // The colour planes (1/w, then red, green, blue over w), where they and their outputs are,
  // read once: the stores through the channels could alias the ColorPlanes they come from.
  constexpr int kColorPlanes = kColor ? 4 : 0;
  std::array<const float*, kColorPlanes> colour_plane{};
  std::array<float*, kColorPlanes> channel_of{};
  for (int k = 0; k < kColorPlanes; ++k) {
    colour_plane[std::size_t(k)] = planes + 2 + 3 * (k == 0 ? 0 : colors->first_plane + k - 1);
    if (k > 0) channel_of[std::size_t(k)] = colors->channel[k - 1];
  }
  std::array<float, kColorPlanes> dy_term{};  // per row: the planes' b dy (plane_value)
  for (int py = y0; py <= y1; ++py) {
    Edge e[3] = {row[0], row[1], row[2]};
    for (int i = 0; i < 3; ++i) row[i] += row_step[i];
    Doubles depth_y[kGroupSlots];
    Int32s room[kGroupSlots];
    for (int g = 0; g < groups; ++g) {
      depth_row_term(t, double(std::int64_t(py) * kSubpixel) + lane_y[g], depth_y[g]);
      room[g] = first_room[g];
    }
    if constexpr (kColor) {
      const float offset_y = plane_dy(planes, py);
      for (std::size_t k = 0; k < kColorPlanes; ++k) dy_term[k] = colour_plane[k][1] * offset_y;
    }
    Floats centre = first_centre;
    std::size_t base =
        (std::size_t(py - buffer.tile_y) * kTileSize + std::size_t(x0 - buffer.tile_x)) * samples;
    for (int px = x0; px <= x1; px += group_pixels, base += step_entries) {
      const Edge step_e[3] = {e[0], e[1], e[2]};
      for (int i = 0; i < 3; ++i) e[i] += group_step[i];
      const Floats group_centre = centre;
      centre += centre_step;
      for (int g = 0; g < groups; ++g) {
        const Edges e0 = step_e[0] + lane_offset[g][0], e1 = step_e[1] + lane_offset[g][1],
                    e2 = step_e[2] + lane_offset[g][2];
        const Int32s room_here = room[g];
        room[g] -= group_pixels;
        Int32s inside;
        if constexpr (sizeof(Edge) == sizeof(std::int32_t))
          inside = (e0 | e1 | e2 | room_here) >= 0;  // one sign test: the edges and the row's end
        else
          inside = __builtin_convertvector((e0 | e1 | e2) >= 0, Int32s) & (room_here >= 0);
        if (!any_lane(inside)) continue;
        const std::size_t at = base + std::size_t(g) * kN;
        const Doubles x = double(std::int64_t(px) * kSubpixel) + lane_x[g];
        const Floats z = window_depth_at<Floats>(t, x, depth_y[g]);
        float* depth = buffer.depth + at;
        const Floats old_z = load<Floats>(depth);
        Int32s nearer = inside & depth_is_less(z, old_z);
        if constexpr (kTies) {
          std::uint32_t* owner = buffer.submission + at;
          const Uint32s old_owner = load<Uint32s>(owner);
          nearer |= inside & wins_depth_tie(z, old_z, own_submission, old_owner);
          store(owner, select(nearer, own_submission, old_owner));
        }
        store(depth, select(nearer, z, old_z));
        if constexpr (kColor) {
          // plane_at's a dx + b dy + c, in its order, with b dy taken per row.
          const Floats offset_x = offset_from_origin(group_centre, planes[0]);
          auto plane_here = [&](std::size_t k) {
            return plane_value(colour_plane[k], offset_x, dy_term[k]);
          };
          const Floats w = 1.0f / plane_here(0);
          for (std::size_t k = 1; k < kColorPlanes; ++k) {
            float* channel = channel_of[k] + at;
            store(channel, select(nearer, plane_here(k) * w, load<Floats>(channel)));
          }
        } else {
          std::uint32_t* triangle = buffer.triangle + at;
          store(triangle, select(nearer, triangle_id, load<Uint32s>(triangle)));
        }
      }
    }
  }
}

// The kernel for the triangle's edges (narrow_edges), the buffer (ties by submission) and the
// pattern (a pixel's samples split over groups).
template <bool kColor, bool kSplit>
void cover_with(const TriangleSetup& t, std::uint32_t id, std::uint32_t submission,
                const float* planes, int x0, int y0, int x1, int y1, const CoverageBuffer& buffer,
                const ColorPlanes* colors) {
  const bool ties = buffer.submission != nullptr;
  if (t.narrow_edges && !ties)
    cover_rows<Int32s, std::int32_t, kColor, false, kSplit>(t, id, submission, planes, x0, y0, x1,
                                                            y1, buffer, colors);
  else if (t.narrow_edges)
    cover_rows<Int32s, std::int32_t, kColor, true, kSplit>(t, id, submission, planes, x0, y0, x1,
                                                           y1, buffer, colors);
  else if (!ties)
    cover_rows<Int64s, std::int64_t, kColor, false, kSplit>(t, id, submission, planes, x0, y0, x1,
                                                            y1, buffer, colors);
  else
    cover_rows<Int64s, std::int64_t, kColor, true, kSplit>(t, id, submission, planes, x0, y0, x1,
                                                           y1, buffer, colors);
}

void cover(const TriangleSetup& t, std::uint32_t id, std::uint32_t submission, int x0, int y0,
           int x1, int y1, const CoverageBuffer& buffer) {
  if (buffer.pattern->groups > 1)
    cover_with<false, true>(t, id, submission, nullptr, x0, y0, x1, y1, buffer, nullptr);
  else
    cover_with<false, false>(t, id, submission, nullptr, x0, y0, x1, y1, buffer, nullptr);
}

void cover_and_color(const TriangleSetup& t, const float* planes, std::uint32_t submission, int x0,
                     int y0, int x1, int y1, const CoverageBuffer& buffer,
                     const ColorPlanes& colors) {
  cover_with<true, false>(t, 0, submission, planes, x0, y0, x1, y1, buffer, &colors);
}

// Byte i of the packed RGB of kN pixels: byte i % 3 of pixel i / 3's 32-bit r | g << 8 | b << 16
// (the last kN bytes of the vector are not used).
constexpr int rgb_byte(int i) { return i < 3 * kN ? i / 3 * 4 + i % 3 : 0; }
template <std::size_t... I>
Bytes pack_rgb(const Uint32s& pixels, std::index_sequence<I...>) {
  const Bytes bytes = Bytes(pixels);
  return __builtin_shufflevector(bytes, bytes, rgb_byte(int(I))...);
}

// kN pixels' red, green and blue in 8 bits (unorm8_scaled, then truncated), 3 bytes a pixel
// in the first 3 kN bytes.
Bytes rgb_unorm8(const Floats (&rgb)[3]) {
  Uint32s pixels{};
  for (int k = 0; k < 3; ++k)
    pixels |= Uint32s(__builtin_convertvector(unorm8_scaled(rgb[k]), Int32s)) << (8 * k);
  return pack_rgb(pixels, std::make_index_sequence<4 * kN>{});
}

void drawn_row_to_unorm8(const float* depth, const ColorPlanes& colors, std::size_t first,
                         float clear_depth, const Color& background, int count, std::uint8_t* out) {
  // Each group's vector is stored whole (its unused end written over by the next group) into
  // the row's bytes here, which then go to the image past the cache.
  std::uint8_t row[3 * kTileSize + 4 * kMaxLanes];
  for (int j = 0; j < count; j += kN) {
    const Int32s drawn = load<Floats>(depth + first + j) < clear_depth;
    Floats rgb[3];
    for (int k = 0; k < 3; ++k)
      rgb[k] = select(drawn, load<Floats>(colors.channel[k] + first + j), Floats{} + background[k]);
    store(row + 3 * std::size_t(j), rgb_unorm8(rgb));
  }
  copy_past_cache(out, row, 3 * std::size_t(count));
}

void evaluate_planes(const float* planes, const PlaneOutput* outputs, int output_count, int x,
                     int y, int count) {
  const float dy = plane_dy(planes, y);
  const Int32s lane = iota();
  for (int j = 0; j < count; j += kN) {
    const Floats dx = plane_dx(planes, lane + (x + j));
    const Floats w = 1.0f / plane_at(planes, 0, dx, dy);
    for (int k = 0; k < output_count; ++k) {
      Floats value = plane_at(planes, outputs[k].plane, dx, dy);
      if (outputs[k].over_w) value *= w;
      store(outputs[k].values + j, value);
    }
  }
}

template <bool kColors>
void evaluate_surface_with(const SurfaceRun* runs, int run_count, int y,
                           const SurfaceOutputs& out) {
  // Read once: the stores could alias `out` and the runs.
  const int normal_plane = out.normal_plane, position_plane = out.position_plane;
  const int color_plane = out.color_plane;
  float* const normal[3] = {out.normal[0], out.normal[1], out.normal[2]};
  float* const position[3] = {out.position[0], out.position[1], out.position[2]};
  float* const color[3] = {out.color[0], out.color[1], out.color[2]};
  const Int32s lane = iota();
  for (int r = 0; r < run_count; ++r) {
    const SurfaceRun run = runs[r];
    const float* const planes = run.planes;
    const float dy = plane_dy(planes, y);
    for (int j = 0; j < run.count; j += kN) {
      const std::size_t at = run.first_entry + std::size_t(j);
      const Floats dx = plane_dx(planes, lane + (run.x + j));
      const Floats w = 1.0f / plane_at(planes, 0, dx, dy);
      // The normals first: they need no 1/w, so they are made while its division runs.
      for (int k = 0; k < 3; ++k) store(normal[k] + at, plane_at(planes, normal_plane + k, dx, dy));
      for (int k = 0; k < 3; ++k)
        store(position[k] + at, plane_at(planes, position_plane + k, dx, dy) * w);
      if constexpr (kColors)
        for (int k = 0; k < 3; ++k)
          store(color[k] + at, plane_at(planes, color_plane + k, dx, dy) * w);
    }
  }
}

void evaluate_surface(const SurfaceRun* runs, int run_count, int y, const SurfaceOutputs& out) {
  if (out.color_plane >= 0)
    evaluate_surface_with<true>(runs, run_count, y, out);
  else
    evaluate_surface_with<false>(runs, run_count, y, out);
}

void planes_to_unorm8(const float* planes, int first_plane, int x, int y, int count,
                      std::uint8_t* out) {
  const float dy = plane_dy(planes, y);
  const Int32s lane = iota();
  for (int j = 0; j < count; j += kN) {
    const Floats dx = plane_dx(planes, lane + (x + j));
    const Floats w = 1.0f / plane_at(planes, 0, dx, dy);
    Floats rgb[3];
    for (int k = 0; k < 3; ++k) rgb[k] = plane_at(planes, first_plane + k, dx, dy) * w;
    // Stored whole: the unused end is written over by the next group or the next run.
    store(out + 3 * std::size_t(j), rgb_unorm8(rgb));
  }
}

void colors_to_unorm8(const float* const (&channel)[3], int count, std::uint8_t* out) {
  for (int j = 0; j < count; j += kN) {
    const Floats rgb[3] = {load<Floats>(channel[0] + j), load<Floats>(channel[1] + j),
                           load<Floats>(channel[2] + j)};
    store(out + 3 * std::size_t(j), rgb_unorm8(rgb));  // whole, as planes_to_unorm8 stores
  }
}

void fill(float* out, std::size_t count, float value) {
  const Floats values = Floats{} + value;
  std::size_t i = 0;
  for (; i + kN <= count; i += kN) store(out + i, values);
  for (; i < count; ++i) out[i] = value;
}

// project_vertices and planes_of_unclipped work a register of doubles at a time, half the target's
// lanes: at the full 16 lanes of AVX-512 their vectors of doubles, two registers each, spill to
// the stack.
constexpr int kGeometryLanes = kN / 2;
using GeometryVectors = simd::PHONG_SIMD_TARGET::LaneVectors<kGeometryLanes>;
using GeometryFloats = GeometryVectors::Float;
using GeometryDoubles = GeometryVectors::Double;

// transform_vertices' loop in lanes (RasterLanes::project_vertices): project.hpp's formulas.
void project_vertices(const float* positions, std::size_t begin, std::size_t end, const float* m,
                      const Viewport& viewport, std::uint8_t* outcode, ScreenVertex* screen) {
  constexpr int kL = kGeometryLanes;
  using VertexInts = GeometryVectors::Int32;
  using VertexWide = GeometryVectors::Int64;
  const double width = double(viewport.width), height = double(viewport.height);
  for (std::size_t first = begin; first < end; first += kL) {
    const int n = end - first < std::size_t(kL) ? int(end - first) : kL;
    float lanes[3][kL];
    for (int j = 0; j < kL; ++j) {
      // Lanes past the end repeat the last vertex; they are not stored.
      const float* q = positions + 3 * (first + std::size_t(j < n ? j : n - 1));
      for (int k = 0; k < 3; ++k) lanes[k][j] = q[k];
    }
    GeometryFloats c[4];
    clip_position(m, load<GeometryFloats>(lanes[0]), load<GeometryFloats>(lanes[1]),
                  load<GeometryFloats>(lanes[2]), c);
    const VertexInts code = outcode_of(c);
    GeometryFloats inv_w;
    GeometryDoubles x, y, z;
    window_position(c, width, height, inv_w, x, y, z);
    // Lanes outside the view volume (whose w may be 0) are snapped from 0, so that no conversion
    // is out of range; they are not stored.
    const VertexWide inside = __builtin_convertvector(code == 0, VertexWide);
    const VertexWide snapped[2] = {round_to_subpixel<VertexWide>(inside ? x : GeometryDoubles{}),
                                   round_to_subpixel<VertexWide>(inside ? y : GeometryDoubles{})};
    for (int j = 0; j < n; ++j) {
      const std::size_t v = first + std::size_t(j);
      outcode[v] = std::uint8_t(code[j]);
      if (code[j] == 0) screen[v] = ScreenVertex{snapped[0][j], snapped[1][j], z[j], inv_w[j]};
    }
  }
}

// setup_triangle of kN whole triangles at once (RasterLanes::setup_unclipped). Every value is an
// integer below 2^53, so double lanes hold the 64-bit products of the scalar setup exactly;
// the depth plane and 1/area round as the scalar code rounds, operation by operation.
int setup_unclipped(const std::uint32_t* corners, std::uint32_t first, const std::uint8_t* outcode,
                    const ScreenVertex* screen, const Viewport& viewport, bool keep_front,
                    bool keep_back, TriangleSetup* out) {
  // The corners as given, per lane: positions in 1/256 pixel (at most 2^24 in the image, as
  // the vertex stage rounds them inside the view volume) and window depth.
  Int32s x[3], y[3];
  Doubles z[3];
  Int32s whole;
  const std::uint32_t* const batch = corners + 3 * std::size_t(first);
  // Lane j's corner k, from its vertex's screen position.
  auto take = [&](int j, int k) {
    const ScreenVertex& v = screen[batch[3 * j + k]];
    x[k][j] = std::int32_t(v.x);
    y[k][j] = std::int32_t(v.y);
    z[k][j] = v.z;
  };
  int codes = 0;
  for (int v = 0; v < 3 * kN; ++v) codes |= outcode[batch[v]];
  if (codes == 0) {
    // Every corner inside the view volume, as in most batches: the lanes filled with no choice
    // per corner.
    whole = Int32s{} - 1;
    for (int j = 0; j < kN; ++j)
      for (int k = 0; k < 3; ++k) take(j, k);
  }
  for (int j = 0; j < kN && codes != 0; ++j) {
    const std::uint32_t* tri = batch + 3 * j;
    const int c0 = outcode[tri[0]], c1 = outcode[tri[1]], c2 = outcode[tri[2]];
    const bool inside = (c0 | c1 | c2) == 0;
    if (!inside && (c0 & c1 & c2) == 0) return -1;  // to be clipped: the scalar path's
    whole[j] = inside ? -1 : 0;
    for (int k = 0; k < 3; ++k) {
      if (inside) {
        take(j, k);
        continue;
      }
      // A vertex outside has no screen position; its lanes are dropped below (area 0).
      x[k][j] = y[k][j] = 0;
      z[k][j] = 0.0;
    }
  }
  // Integers below 2^53 in double lanes (lambdas returning vectors would change the ABI).
#define PHONG_AS_DOUBLES(v) __builtin_convertvector(v, Doubles)
  const Doubles area2 = PHONG_AS_DOUBLES(x[1] - x[0]) * PHONG_AS_DOUBLES(y[2] - y[0]) -
                        PHONG_AS_DOUBLES(y[1] - y[0]) * PHONG_AS_DOUBLES(x[2] - x[0]);
  const Int32s front = __builtin_convertvector(area2 < 0.0, Int32s);
  const Int32s back = __builtin_convertvector(area2 > 0.0, Int32s);
  Int32s keep = whole & ((keep_front ? front : Int32s{}) | (keep_back ? back : Int32s{}));
#define PHONG_LOWEST(a, b) ((a) < (b) ? (a) : (b))
#define PHONG_HIGHEST(a, b) ((a) > (b) ? (a) : (b))
  const Int32s min_x = PHONG_LOWEST(PHONG_LOWEST(x[0], x[1]), x[2]);
  const Int32s max_x = PHONG_HIGHEST(PHONG_HIGHEST(x[0], x[1]), x[2]);
  const Int32s min_y = PHONG_LOWEST(PHONG_LOWEST(y[0], y[1]), y[2]);
  const Int32s max_y = PHONG_HIGHEST(PHONG_HIGHEST(y[0], y[1]), y[2]);
  // As setup_triangle: the pixels whose samples the box can hold (>> is floor division).
  constexpr int kRound = int(kSubpixel) - 1;
  const Int32s first_x =
      PHONG_HIGHEST(Int32s{}, (min_x - viewport.sample_max_x + kRound) >> kSubpixelBits);
  const Int32s first_y =
      PHONG_HIGHEST(Int32s{}, (min_y - viewport.sample_max_y + kRound) >> kSubpixelBits);
  const Int32s last_x = PHONG_LOWEST(Int32s{} + (viewport.width - 1),
                                     (max_x - viewport.sample_min_x) >> kSubpixelBits);
  const Int32s last_y = PHONG_LOWEST(Int32s{} + (viewport.height - 1),
                                     (max_y - viewport.sample_min_y) >> kSubpixelBits);
  keep &= (first_x <= last_x) & (first_y <= last_y);
  if (!any_lane(keep)) return 0;
  // Clockwise corners: v0 is the first, v1 and v2 swap for a front face (clockwise_corners).
  const Int32s vx[3] = {x[0], front ? x[2] : x[1], front ? x[1] : x[2]};
  const Int32s vy[3] = {y[0], front ? y[2] : y[1], front ? y[1] : y[2]};
  const Int64s front_wide = __builtin_convertvector(front, Int64s);
  const Doubles vz[3] = {z[0], front_wide ? z[2] : z[1], front_wide ? z[1] : z[2]};
  Int32s a[3], b[3], bias[3];
  Doubles c[3];
  for (int i = 0; i < 3; ++i) {
    const int p = (i + 1) % 3, q = (i + 2) % 3;
    a[i] = vy[p] - vy[q];
    b[i] = vx[q] - vx[p];
    c[i] = -(PHONG_AS_DOUBLES(a[i]) * PHONG_AS_DOUBLES(vx[p]) +
             PHONG_AS_DOUBLES(b[i]) * PHONG_AS_DOUBLES(vy[p]));
    const Int32s top_left = (a[i] > 0) | ((a[i] == 0) & (b[i] < 0));  // the fill rule's
    bias[i] = ~top_left;  // 0 on a top or left edge, -1 elsewhere
  }
  const Doubles inv_area2 = 1.0 / (area2 < 0.0 ? -area2 : area2);
  Doubles z_plane[3];
  for (int k = 0; k < 3; ++k) {
    const Int32s* coefficient = k == 0 ? a : b;
    Doubles sum = Doubles{};
    for (int i = 0; i < 3; ++i) sum += (k == 2 ? c[i] : PHONG_AS_DOUBLES(coefficient[i])) * vz[i];
    z_plane[k] = sum * inv_area2;
  }
  // narrow_edges: every edge value within the lanes' reach fits 32 bits.
  const Doubles reach_x = PHONG_AS_DOUBLES(max_x - min_x) + double(kLaneReachX * kSubpixel);
  const Doubles reach_y = PHONG_AS_DOUBLES(max_y - min_y) + double(kLaneReachY * kSubpixel);
  Doubles largest = Doubles{};
  for (int i = 0; i < 3; ++i) {
    const Int32s abs_a = a[i] < 0 ? -a[i] : a[i], abs_b = b[i] < 0 ? -b[i] : b[i];
    const Doubles edge =
        PHONG_AS_DOUBLES(abs_a) * reach_x + PHONG_AS_DOUBLES(abs_b) * reach_y + 1.0;
    largest = largest > edge ? largest : edge;
  }
  const Int32s narrow = __builtin_convertvector(largest < double(kNarrowEdgeLimit), Int32s);
  const Int64s c_int[3] = {__builtin_convertvector(c[0], Int64s),
                           __builtin_convertvector(c[1], Int64s),
                           __builtin_convertvector(c[2], Int64s)};
#undef PHONG_AS_DOUBLES
#undef PHONG_LOWEST
#undef PHONG_HIGHEST
  int kept = 0;
  for (int j = 0; j < kN; ++j) {
    if (!keep[j]) continue;
    TriangleSetup& t = out[kept++];
    for (int i = 0; i < 3; ++i) {
      t.c[i] = c_int[i][j];
      t.a[i] = a[i][j];
      t.b[i] = b[i][j];
      t.bias[i] = std::int8_t(bias[i][j]);
    }
    t.z_a = z_plane[0][j];
    t.z_b = z_plane[1][j];
    t.z_c = z_plane[2][j];
    t.min_x = first_x[j];
    t.min_y = first_y[j];
    t.max_x = last_x[j];
    t.max_y = last_y[j];
    t.triangle = first + std::uint32_t(j);
    t.facing = front[j] ? Facing::front : Facing::back;
    t.narrow_edges = narrow[j] != 0;
  }
  return kept;
}

// setup_planes of whole triangles, a register of doubles at a time
// (RasterLanes::planes_of_unclipped). The edges at the planes' origin and the doubled area are
// integers below 2^53, exact in double; each plane's sums and products round as setup_planes rounds
// them, in the same order.

void planes_of_unclipped(const TriangleSetup* setups, int count, const std::uint32_t* corners,
                         const ScreenVertex* screen, const PlaneSources& sources, int stride,
                         float* out) {
  constexpr int kL = kGeometryLanes;
  for (int first = 0; first < count; first += kL) {
    const int n = count - first < kL ? count - first : kL;
    // The lanes are gathered into plain arrays, every element written, and loaded as vectors
    // after: vectors value-initialised and then written lane by lane were zeroed first, four
    // `rep stos` a group, a fifth of this function's time on the 1M sphere.
    double lane_a[3][kL], lane_b[3][kL], lane_edge[3][kL], lane_inv_w[3][kL], lane_area2[kL];
    std::uint32_t vertex[3][kL];  // corner i's vertex, in clockwise order (clockwise_corners)
    bool back[kL];
    for (int j = 0; j < kL; ++j) {
      // Lanes past the end repeat the last triangle; they are not stored.
      const TriangleSetup& t = setups[first + (j < n ? j : n - 1)];
      const std::uint32_t* tri = corners + 3 * std::size_t(t.triangle);
      const bool front = t.facing == Facing::front;
      back[j] = !front;
      vertex[0][j] = tri[0];
      vertex[1][j] = tri[front ? 2 : 1];
      vertex[2][j] = tri[front ? 1 : 2];
      const std::int64_t origin_x = std::int64_t(t.min_x) * kSubpixel;
      const std::int64_t origin_y = std::int64_t(t.min_y) * kSubpixel;
      for (int i = 0; i < 3; ++i) {
        lane_a[i][j] = double(t.a[i]);
        lane_b[i][j] = double(t.b[i]);
        lane_edge[i][j] = double(t.a[i] * origin_x + t.b[i] * origin_y + t.c[i]);
        lane_inv_w[i][j] = double(screen[vertex[i][j]].inv_w);
      }
      lane_area2[j] = double(t.c[0] + t.c[1] + t.c[2]);  // as corners_of_unclipped, inverted below
    }
    GeometryDoubles a[3], b[3], edge_at_origin[3], inv_w[3];
    for (int i = 0; i < 3; ++i) {
      a[i] = load<GeometryDoubles>(lane_a[i]);
      b[i] = load<GeometryDoubles>(lane_b[i]);
      edge_at_origin[i] = load<GeometryDoubles>(lane_edge[i]);
      inv_w[i] = load<GeometryDoubles>(lane_inv_w[i]);
    }
    const GeometryDoubles inv_area2 = 1.0 / load<GeometryDoubles>(lane_area2);
    float* const base = out + std::size_t(first) * std::size_t(stride);
    for (int j = 0; j < n; ++j) {
      const TriangleSetup& t = setups[first + j];
      base[std::size_t(j) * std::size_t(stride)] = float(t.min_x);
      base[std::size_t(j) * std::size_t(stride) + 1] = float(t.min_y);
    }
    // The plane through the corners' values q_i, stored as plane `index` of each triangle.
    auto plane = [&](const GeometryDoubles(&q)[3], int index) {
      GeometryFloats coefficients[3];
      plane_through(a, b, edge_at_origin, q, inv_area2, double(kSubpixel), coefficients);
      float* p = base + 2 + 3 * index;
      for (int j = 0; j < n; ++j, p += stride)
        for (int k = 0; k < 3; ++k) p[k] = coefficients[k][j];
    };
    plane(inv_w, 0);
    for (int s = 0; s < sources.slots; ++s) {
      const PlaneSources::Slot& slot = sources.slot[std::size_t(s)];
      GeometryDoubles q[3][3];  // component k at corner i
      const int components = slot.components;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < kL; ++j) {
          const float* value = (back[j] ? slot.back : slot.front) +
                               std::size_t(components) * std::size_t(vertex[i][j]);
          for (int k = 0; k < components; ++k) q[k][i][j] = double(value[k]);
        }
      for (int k = 0; k < components; ++k) {
        for (int i = 0; i < 3; ++i) q[k][i] *= inv_w[i];
        plane(q[k], slot.first_plane + k);
      }
    }
  }
}

// texels_of_runs (RasterLanes): uv_footprint.hpp's formulas over a group of kL lanes, filled
// from the runs' pixels from pixel `offset` of runs[first] on. A lane's planes are its run's:
// the origin and the planes of 1/w, u/w and v/w, laid out as a triangle's planes (0, 1, 2) so
// that the formulas read them as they read one triangle's. The lanes past `count` take the
// first run's planes at the columns after its pixel (valid values, never stored). A pixel centre at
// one of its quad's three points takes that point's uv (the scalar code reuses it: the same
// arithmetic at the same point).
template <int kL>
void texels_of_group(const TextureMap& map, const PixelRun* runs, int& first, int& offset,
                     int count, int uv_plane, int y, float* const (&out)[3]) {
  using GroupFloats = typename simd::PHONG_SIMD_TARGET::LaneVectors<kL>::Float;
  using GroupInts = typename simd::PHONG_SIMD_TARGET::LaneVectors<kL>::Int32;
  constexpr int kCoefficients = 2 + 3 * 3;
  GroupInts lane;
  for (int k = 0; k < kL; ++k) lane[k] = k;
  GroupInts column{};
  GroupFloats planes[kCoefficients]{};
  // The coefficients of the run's planes that the lanes read, in `planes`' layout.
  auto coefficient = [uv_plane](const float* p, int c) {
    if (c < 2) return p[c];
    const int plane = (c - 2) / 3, k = (c - 2) % 3;
    return p[2 + 3 * (plane == 0 ? 0 : uv_plane + plane - 1) + k];
  };
  for (int filled = 0; filled < count;) {
    const PixelRun& run = runs[first];
    const int take = std::min(run.count - offset, count - filled);
    if (filled == 0) {
      column = lane + (run.x + offset);
      if (uv_plane >= 0)
        for (int c = 0; c < kCoefficients; ++c)
          planes[c] = GroupFloats{} + coefficient(run.planes, c);
    } else {
      const GroupInts in_run = (lane >= filled) & (lane < filled + take);
      column = in_run ? lane + (run.x + offset - filled) : column;
      if (uv_plane >= 0)
        for (int c = 0; c < kCoefficients; ++c)
          planes[c] = in_run ? GroupFloats{} + coefficient(run.planes, c) : planes[c];
    }
    filled += take;
    offset += take;
    if (offset == run.count) ++first, offset = 0;
  }
  PHONG_SIMD_TARGET::FootprintOf<GroupFloats> at{};
  if (uv_plane >= 0) {
    const bool top_row = y % 2 == 0;
    const float qy = float(y - y % 2) + 0.5f, centre_y = float(y) + 0.5f;
    const GroupInts left = (column & 1) == 0;
    const auto q =
        PHONG_SIMD_TARGET::quad_uvs(planes, 1, pixel_centre<GroupFloats>(column & ~1), qy);
    PHONG_SIMD_TARGET::UvOf<GroupFloats> uv;
    if (top_row) {
      uv = {left ? q.corner.u : q.right.u, left ? q.corner.v : q.right.v};
    } else {
      const auto here =
          PHONG_SIMD_TARGET::uv_at(planes, 1, pixel_centre<GroupFloats>(column), centre_y);
      uv = {left ? q.below.u : here.u, left ? q.below.v : here.v};
    }
    at = PHONG_SIMD_TARGET::footprint(q, uv);
  }
  const auto c = PHONG_SIMD_TARGET::sample_map_at(map, at).texel;
  const int channel[3] = {map.reads_alpha ? 3 : 0, map.reads_alpha ? 3 : 1,
                          map.reads_alpha ? 3 : 2};
  if (count == kL) {
    for (int k = 0; k < 3; ++k) store(out[k], c.c[channel[k]]);
  } else {
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < count; ++i) out[k][i] = c.c[channel[k]][i];
  }
}

// Whole groups of the target's lanes, then the last pixels in the narrowest group that holds
// them.
void texels_of_runs(const TextureMap& map, const PixelRun* runs, int run_count, int uv_plane, int y,
                    float* const (&texel)[3]) {
  int total = 0;
  for (int r = 0; r < run_count; ++r) total += runs[r].count;
  float* const base[3] = {texel[0], texel[1], texel[2]};  // read once: the stores may alias
  int first = 0, offset = 0;
  for (int done = 0; done < total;) {
    const int rest = total - done;
    float* const out[3] = {base[0] + done, base[1] + done, base[2] + done};
    if (rest >= kN) {
      texels_of_group<kN>(map, runs, first, offset, kN, uv_plane, y, out);
      done += kN;
      continue;
    }
    if constexpr (kN > 4)
      if (rest <= 4) return texels_of_group<4>(map, runs, first, offset, rest, uv_plane, y, out);
    if constexpr (kN > 8)
      if (rest <= 8) return texels_of_group<8>(map, runs, first, offset, rest, uv_plane, y, out);
    return texels_of_group<kN>(map, runs, first, offset, rest, uv_plane, y, out);
  }
}

}  // namespace

extern const RasterLanes kRasterLanes;
const RasterLanes kRasterLanes{kN,
                               cover,
                               cover_and_color,
                               drawn_row_to_unorm8,
                               evaluate_planes,
                               evaluate_surface,
                               planes_to_unorm8,
                               colors_to_unorm8,
                               fill,
                               project_vertices,
                               setup_unclipped,
                               planes_of_unclipped,
                               texels_of_runs};

}  // namespace phong::raster::PHONG_SIMD_TARGET
