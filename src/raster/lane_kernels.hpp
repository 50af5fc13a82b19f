// The rasterizer's inner loops in SIMD lanes, built once per instruction set like the lighting
// kernel (src/raster/CMakeLists.txt) and chosen with it: the coverage and depth of a triangle
// over a rectangle of a tile, and a triangle's planes evaluated along a run of pixels. Both are
// exact (integer edge functions; IEEE float and double with no fused multiply-add), so every
// target writes the same bits, and the same bits as the scalar code of the pixel probe.
#pragma once

#include "phong/lighting/kernel.hpp"

#include <array>
#include <cstdint>

namespace phong::raster {

struct TriangleSetup;
struct ScreenVertex;
struct Viewport;

// The widest lane count of any target: buffers the kernels write are padded by this many
// entries, because a run's last group of lanes may reach past the run's end.
inline constexpr int kMaxLanes = 16;

// The most entries one step of a row's groups of lanes holds: every sample count up to the
// renderer's 64 in groups of 4, 8 or 16 lanes.
inline constexpr int kMaxPatternEntries = 64;

// The samples the groups of lanes test, one step along a row at a time. With S samples a pixel
// and S <= lanes, a step is one group of lanes / S pixels; with more, a step is one pixel in
// ceil(S / lanes) groups. Entry k = g lanes + j (lane j of group g) is sample k % S of the
// step's pixel k / S, at (dx[k], dy[k]) from the step's first pixel corner, in 1/256 pixel; an
// entry past pixels x S (the rest of a group S does not fill) tests no sample: its pixel is
// kNoPatternPixel and its offsets 0. Made once per tile.
struct LanePattern {
  std::array<std::int32_t, kMaxPatternEntries> dx, dy, pixel;
  int pixels;   // per step
  int groups;   // per step
  int entries;  // per step: pixels x S, the visibility buffer's entries a step moves on
};
inline constexpr std::int32_t kNoPatternPixel = 1 << 20;  // past any tile row's end
LanePattern lane_pattern(int lanes, const std::array<int, 2>* offsets, int samples);

// The depth a tile's samples start at: glClearDepth(1) with GL_LESS, so no sample keeps it
// once drawn.
inline constexpr float kClearDepth = 1.0f;

// A tile's visibility buffer: per pixel (rows of kTileSize), `samples` consecutive entries.
// When the frame draws its triangles in another order than the mesh's (DrawContext::
// submission), `submission` holds, per sample, the mesh's number of the triangle there, valid
// where the depth is below kClearDepth (a triangle was drawn): a triangle also takes a sample
// of equal depth from one later in the mesh. The depth test then gives what GL_LESS gives
// drawing in the mesh's order, in any order.
struct CoverageBuffer {
  std::uint32_t* triangle;
  float* depth;
  int tile_x, tile_y;
  int samples;
  const LanePattern* pattern;
  std::uint32_t* submission = nullptr;
};

// A tile's colours drawn as coverage goes (Gouraud at one sample with no extra images: its
// shading is a plane lookup, so a sample takes its triangle's colour when it passes the depth
// test and needs no visibility buffer). Per pixel (rows of kTileSize), three planes of floats,
// padded by kMaxLanes.
struct ColorPlanes {
  float* channel[3];
  int first_plane;  // the triangle's plane of red/w (index as in PlaneLayout: 1 + color)
};

// One plane of a triangle to evaluate (index as in PlaneLayout: 0 is 1/w), divided by the 1/w
// plane (an attribute) or not (a normal, which is normalised later and needs no w).
struct PlaneOutput {
  int plane;
  bool over_w;
  float* values;
};

// Phong's outputs of evaluate_surface, the same for every run of a tile: the planes of the
// normal (not over w), the position and, when color_plane >= 0, the vertex colour (both over
// w), three each from the first named (index as in PlaneLayout: 1 + slot); a run's values go
// to each array from the run's first entry.
struct SurfaceOutputs {
  int normal_plane, position_plane, color_plane;
  float* normal[3];
  float* position[3];
  float* color[3];
};

// A run of `count` pixels of a row from x that show the triangle of `planes`, whose values go
// to the outputs' entries from `first_entry`.
struct SurfaceRun {
  const float* planes;
  int x, count;
  std::size_t first_entry;
};

// A run of `count` pixels of a row from x that show the triangle of `planes`.
struct PixelRun {
  const float* planes;
  int x, count;
};

// Where setup's attribute planes come from (planes_of_unclipped): for each slot the frame
// interpolates (PlaneLayout), its first plane and the per-vertex values, `components` floats a
// vertex: `back` for triangles facing away (two-sided Gouraud), else `front`.
struct PlaneSources {
  struct Slot {
    int first_plane;
    const float* front;
    const float* back;
    int components = 3;  // floats a vertex, one plane each: 3, or 2 for the uv
  };
  // position, normal, colour, vertex alpha, uv, second uv, tangent, bitangent
  std::array<Slot, 8> slot;
  int slots = 0;
};

struct RasterLanes {
  int lanes;
  // Coverage and depth (GL_LESS) of triangle t, drawn as `id`, over pixels [x0, x1] x [y0, y1]
  // of the buffer's tile; `submission` is its number in the mesh, when the buffer has them.
  // Any sample count from 1 to 64 (LanePattern).
  void (*cover)(const TriangleSetup& t, std::uint32_t id, std::uint32_t submission, int x0, int y0,
                int x1, int y1, const CoverageBuffer& buffer);
  // The same at one sample per pixel, writing the colour of triangle t (planes: its planes) at
  // each pixel it wins, as evaluate_planes computes it, instead of its id.
  void (*cover_and_color)(const TriangleSetup& t, const float* planes, std::uint32_t submission,
                          int x0, int y0, int x1, int y1, const CoverageBuffer& buffer,
                          const ColorPlanes& colors);
  // The colours cover_and_color drew along `count` pixels of a tile row, in 8 bits (the
  // conversion of to_unorm8) into out, 3 bytes a pixel: a pixel whose depth is still
  // clear_depth shows the background.
  void (*drawn_row_to_unorm8)(const float* depth, const ColorPlanes& colors, std::size_t first,
                              float clear_depth, const Color& background, int count,
                              std::uint8_t* out);
  // Each output's plane at the centres of pixels (x + j, y), j < count, into values[j]: what
  // fragment_at computes for one pixel. Writes up to kMaxLanes - 1 values past count.
  void (*evaluate_planes)(const float* planes, const PlaneOutput* outputs, int output_count, int x,
                          int y, int count);
  // evaluate_planes of each run of row y with the outputs of `out` (the same values), in
  // order: with no list of outputs to read and branch on per group of lanes, and one call a
  // row, not a run (a dense mesh's runs are a pixel or two). Like evaluate_planes, a run writes
  // up to kMaxLanes - 1 entries past its own, which the runs after it then write over.
  void (*evaluate_surface)(const SurfaceRun* runs, int run_count, int y, const SurfaceOutputs& out);
  // The colour of a triangle along `count` pixels of a row from (x, y): its planes first_plane
  // to first_plane + 2 over 1/w at the pixel centres, as evaluate_planes computes them, in 8
  // bits (to_unorm8's conversion), 3 bytes a pixel into out. Writes up to 4 kMaxLanes bytes
  // past the 3 count it fills.
  void (*planes_to_unorm8)(const float* planes, int first_plane, int x, int y, int count,
                           std::uint8_t* out);
  // `count` colours given as red, green and blue arrays (the lighting kernel's output), in 8
  // bits (to_unorm8's conversion), 3 bytes each into out. Reads up to kMaxLanes - 1 values past
  // count in each array and writes up to 4 kMaxLanes bytes past the 3 count it fills.
  void (*colors_to_unorm8)(const float* const (&channel)[3], int count, std::uint8_t* out);
  // out[0, count) = value, in the widest stores (a tile's depth buffer is cleared per tile: at
  // 4 samples 64 KiB, which baseline 16-byte stores took 4% of the built-in scene's frame to
  // write).
  void (*fill)(float* out, std::size_t count, float value);
  // The vertex stage of vertices [begin, end): the outcode of clip_from_world (16 floats,
  // column-major, as Mat4) times the position (three floats a vertex), and where it is 0 the
  // screen position, as transform_point, outcode and to_screen compute them, bit for bit.
  void (*project_vertices)(const float* positions, std::size_t begin, std::size_t end,
                           const float* clip_from_world, const Viewport& viewport,
                           std::uint8_t* outcode, ScreenVertex* screen);
  // setup_triangle of the `lanes` mesh triangles first, first + 1, ... (three vertex numbers
  // each in `corners`) from the vertex stage's outcodes and screen positions, with the same
  // bits: the kept ones (a face kept by culling, not empty, a sample in its box) go to out in
  // order, their `triangle` set and `material` not, and their number is returned. A triangle
  // wholly outside one plane of the view volume is dropped; when one must be clipped, -1 is
  // returned and nothing is kept (the scalar path sets the lanes' triangles up).
  int (*setup_unclipped)(const std::uint32_t* corners, std::uint32_t first,
                         const std::uint8_t* outcode, const ScreenVertex* screen,
                         const Viewport& viewport, bool keep_front, bool keep_back,
                         TriangleSetup* out);
  // setup_planes of `count` set-up whole triangles (not clipped pieces), with the same bits: the
  // planes of setups[k] go to out + k * stride. corners: the mesh's three vertex numbers a
  // triangle.
  void (*planes_of_unclipped)(const TriangleSetup* setups, int count, const std::uint32_t* corners,
                              const ScreenVertex* screen, const PlaneSources& sources, int stride,
                              float* out);

  // A map's texels at the pixel centres of runs of row y, each run of its own triangle's planes
  // (uv_plane: the plane of u/w, v/w the next, as PlaneLayout numbers them, or -1: no uvs,
  // every pixel at uv (0, 0)), as scalar_texels_of_run (texturing.hpp) computes each run's, bit
  // for bit: the uv at each pixel centre, the derivatives across its 2x2 quad, the map's
  // coordinates, level of detail and filtered texel (uv_footprint.hpp). The runs' pixels go one
  // after another, red, green and blue into texel[k][0, total), and nothing past them. A group
  // of lanes is filled across runs, each lane reading its own triangle's planes: a dense mesh's
  // runs are a pixel or two.
  void (*texels_of_runs)(const TextureMap& map, const PixelRun* runs, int run_count, int uv_plane,
                         int y, float* const (&texel)[3]);
};

// The kernels of a resolved target (what resolve_simd_target returned).
const RasterLanes& raster_lanes(SimdTarget target);

}  // namespace phong::raster
