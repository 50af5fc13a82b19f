// The rasterizer's stages and the structs they hand each other:
//   transform_vertices -> VertexStage      (outcodes, screen positions; Gouraud colours per vertex
//   in use) clip_triangle      -> ClipPolygon      (homogeneous clipping against the view frustum)
//   setup_triangle     -> TriangleSetup    (fixed-point edge functions, depth plane, bounds)
//   setup_triangles    -> SetupStage       (every triangle set up, its planes, the tiles' bins)
//   rasterize_tile                         (coverage and depth per sample, then a resolve)
// Fixed point: 8 sub-pixel bits (subpixel.hpp). The formulas live with their stage (project.hpp,
// planes.hpp, coverage.hpp, sample_groups.hpp, resolve.hpp); this header is the structs and the
// stages' entry points, over 400 lines because every stage's hand-over struct is here, in the
// order the frame runs them, so one file shows the whole pipeline.
#pragma once

#include "lane_kernels.hpp"
#include "phong/lighting/kernel.hpp"
#include "phong/raster/render.hpp"
#include "subpixel.hpp"
#include "vertex_colors.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

namespace phong::raster {

inline constexpr int kTileSize = 64;
inline constexpr std::uint32_t kNoTriangle = 0xffffffffu;

// The terms of the equation at a point, for the AOV images and textured_color.
using ShadedTerms = LightingTerms;

// A corner on screen: snapped to the 1/256-pixel grid, with its window depth and 1/w.
struct ScreenVertex {
  std::int64_t x, y;  // 1/256 pixel, image space (y down)
  double z;           // window depth [0, 1]
  float inv_w;
};

// Stage buffers every element of which is written before it is read: not zeroed when they
// grow, and first touched by the worker that fills them (in huge pages when large).
template <class T>
using StageBuffer = std::vector<T, UnfilledAllocator<T>>;

struct VertexStage {
  // Per vertex: its outcode (outside which clip planes), and where it lands on screen when
  // the outcode is 0; a triangle whose three outcodes are 0 is set up from these directly.
  // The clip positions are not kept: the few triangles to clip make their corners' again
  // (clip_position, the same bits as the vertex stage's lanes), which saves writing 16
  // bytes a vertex every frame.
  StageBuffer<std::uint8_t> outcode;
  StageBuffer<ScreenVertex> screen;  // only where the outcode is 0
  // Lit colours per vertex (Gouraud, and flat shading from the provoking vertex; back only when
  // two-sided), of the vertices in use only: those of the triangles setup kept (a sphere's
  // back half, culled, is not lit). in_use is 1 for them.
  StageBuffer<Color> front, back;
  StageBuffer<ShadedTerms> front_terms, back_terms;  // Gouraud with term AOVs
  StageBuffer<std::uint8_t> in_use;
  // Phong with a normal map: each vertex's tangent frame (tangent_frames), made each frame.
  std::vector<Vec3> tangents, bitangents;
  // The material of each vertex, kept while the mesh's arrays are the same ones (a Renderer
  // drawing one mesh frame after frame); a mesh edited in place must come with new arrays
  // or a new Renderer.
  struct MeshKey {
    const void* positions = nullptr;
    std::size_t position_count = 0;
    const void* triangles = nullptr;
    std::size_t triangle_count = 0;
    const void* materials = nullptr;
    std::size_t material_count = 0;
    bool operator==(const MeshKey&) const = default;
  };
  std::vector<std::uint32_t> vertex_material;
  MeshKey vertex_material_of;
};

// A mesh drawn in an order with more locality than its own (draw_order.cpp): local triangle k
// is mesh triangle triangle_of[k], local vertex v mesh vertex vertex_of[v]. The order and the
// copy's triangles are kept while the mesh's arrays (`of`) and its triangles and their
// materials (as they were: *_seen) stay the same; the copy's vertices are copied again every
// frame.
struct LocalOrder {
  VertexStage::MeshKey of;
  bool decided = false;  // whether the mesh `of` gets an order (in_use), once drawn twice
  bool in_use = false;
  std::vector<std::uint32_t> triangle_of, vertex_of;
  std::vector<std::array<std::uint32_t, 3>> triangles_seen;
  std::vector<std::uint32_t> materials_seen;
  TriangleMesh mesh;
};

class WorkerPool;

// The copy of `mesh` to draw instead, in `order`, or null to draw the mesh as it is (its first
// frame, a small mesh, or one whose triangles already come with locality).
const TriangleMesh* local_mesh_for(const TriangleMesh& mesh, LocalOrder& order, WorkerPool& pool);

struct ClipVertex {
  Vec4 clip;
  std::array<float, 3> weights;  // of the original triangle's three vertices
};

inline constexpr int kMaxClipVertices = 9;  // a triangle clipped by 6 planes
struct ClipPolygon {
  std::array<ClipVertex, kMaxClipVertices> vertices;
  int count = 0;
};

struct TriangleSetup {
  // E_i(X, Y) = a_i X + b_i Y + c_i, X and Y in 1/256 pixel, for the edge opposite corner i;
  // positive inside. bias_i is 0 on a top or left edge and -1 otherwise (the fill rule).
  // a_i and b_i are differences of two corners' coordinates inside the image, so they fit 32
  // bits (RenderSettings: at most kMaxImageSide pixels a side, 2^24 sub-pixels); c_i needs 64. The
  // narrow types keep the struct at 104 bytes, not 152: a dense mesh writes one per triangle
  // and every tile it touches reads it again.
  std::array<std::int64_t, 3> c;
  double z_a, z_b, z_c;  // window depth = z_a X + z_b Y + z_c
  std::array<std::int32_t, 3> a, b;
  int min_x, min_y, max_x,
      max_y;  // pixels whose samples the box can hold, inclusive, inside the image
  std::uint32_t triangle;
  // Its index into DrawInput::materials, set by setup_triangles: the resolve reads it for every
  // run of pixels, and reading it through the mesh's own array was a second dependent cache miss.
  std::uint32_t material;
  Facing facing;
  std::array<std::int8_t, 3> bias;
  // Every edge value the lane kernels compute for this triangle fits 32 bits (they step
  // through its bounds plus one group of lanes); otherwise they use 64-bit lanes.
  bool narrow_edges;
};
static_assert(sizeof(TriangleSetup) == 104);

// What setup_planes needs of a triangle besides its TriangleSetup, and the rasterizer never
// reads: kept out of TriangleSetup, which every tile the triangle touches reads again.
struct SetupCorners {
  double inv_area2;                    // 1 / (E_0 + E_1 + E_2), so lambda_i = E_i * inv_area2
  std::array<float, 3> inv_w;          // 1 / clip w at each corner
  std::array<std::uint8_t, 3> corner;  // which of the corners given to setup_triangle corner i is
  // The corners given were the mesh triangle's own vertices 0, 1, 2 (it was not clipped), so
  // corner i is vertex corner[i]; otherwise corner i's weights of the original vertices are:
  bool unclipped;
  std::array<std::array<float, 3>, 3> weights;
};

struct Viewport {
  int width, height;
  // The smallest and largest sample offset inside a pixel, in 1/256 pixel, on each axis: setup
  // bounds a triangle by the pixels whose samples its box can hold (the whole pixel by default).
  int sample_min_x = 0, sample_max_x = int(kSubpixel) - 1;
  int sample_min_y = 0, sample_max_y = int(kSubpixel) - 1;
};

// A viewport of width x height pixels whose sample extent is that of `offsets`.
Viewport sampled_viewport(int width, int height, const std::vector<std::array<int, 2>>& offsets);

// Which attributes a frame interpolates, as planes in screen space (setup_planes): a triangle's
// planes are `stride` floats: its origin (x, y in pixels), the plane of 1/w, then the planes of
// attribute/w for each slot in use (three: x, y, z or r, g, b; the uv two: s, t), three floats
// a plane; a slot is its first plane's number less one, -1 for a slot not in use.
struct PlaneLayout {
  int position = -1, normal = -1, color = -1, weights = -1, uv = -1;
  int second_uv = -1;     // a map on the second uv set (TextureMap::uv_set), when the mesh has it
  int vertex_alpha = -1;  // one plane: the vertex colours' alpha, for a material not opaque
  int tangent = -1, bitangent = -1;  // Phong with a normal map: the vertices' tangent frames
  int stride = 5;
};

// What a frame interpolates: what its shading mode and images read (render), or everything
// (the pixel probe; each plane is computed the same way whichever slots are in use).
enum class DrawPurpose { render, probe };

struct DrawContext {
  const DrawInput& input;
  Mat4 clip_from_world;
  Viewport viewport;
  Eye eye_at;
  const LightingKernel* kernel;  // the SIMD target's, for the whole frame
  const RasterLanes* lanes;      // the same target's
  PlaneLayout planes;
  DrawPurpose use;
  // A material has a texture map (frame_samples_maps): the frame interpolates uvs and takes the
  // general resolve, which samples them per pixel.
  bool samples_maps = false;
  // The vertex and triangle stages keep the equation's terms: for the term images, or for a
  // textured frame whose texel meets only part of the colour (textured_color).
  bool keeps_terms = false;
  // A material is alpha-tested (AlphaMode::mask: its triangles are covered where their alpha
  // passes) or blended (AlphaMode::blend: its triangles are left out of coverage and drawn over
  // the resolved tile, blend_tile). Either takes the general resolve.
  bool alpha_tests = false, blends = false;
  // A Phong frame's material has maps that change it per pixel (frame_has_pixel_maps): each
  // resolve samples them with the other maps and lights each entry with its own material.
  bool pixel_maps = false;
  // When the mesh is drawn in a local order: the mesh's own number of each triangle drawn, by
  // which the depth test breaks ties (of equal depth, the triangle first in the mesh wins, as
  // drawing in the mesh's order gives). Null when the mesh is drawn in its own order.
  const std::uint32_t* submission = nullptr;
  // The frame's sample pattern (sample_offsets), made once for setup and the tiles.
  std::vector<std::array<int, 2>> offsets = {};
  // Whether setup drops the small triangles that cover none of the samples (covers_no_sample):
  // not for the pixel probe, which asks about the pixel's centre, not its samples.
  bool drops_uncovering() const { return use == DrawPurpose::render; }
  const Eye& eye() const { return eye_at; }
};

DrawContext make_draw_context(const DrawInput& input, DrawPurpose use = DrawPurpose::render);

// Whether the frame lights its vertices (Gouraud, and flat shading from OpenGL's provoking
// vertex) rather than its pixels.
inline bool lights_vertices(const DrawContext& frame) {
  const DrawInput& in = frame.input;
  return in.settings.shading == ShadingMode::gouraud ||
         (in.settings.shading == ShadingMode::flat && in.lighting.flat == FlatSource::last_vertex);
}

// Whether the frame lights each triangle once: flat shading from the centroid, with the face
// normal (light_kept_triangles). The pixel probe lights its one triangle itself.
inline bool lights_triangles(const DrawContext& frame) {
  const DrawInput& in = frame.input;
  return in.settings.shading == ShadingMode::flat && in.lighting.flat == FlatSource::centroid &&
         frame.use == DrawPurpose::render;
}

// The vertices' positions on screen (and, when the frame lights its vertices, their in_use
// flags cleared for setup to set).
void transform_vertices(const DrawContext& frame, VertexStage& out, WorkerPool& pool);
// The lit colours of the vertices in use, once setup has marked them.
void light_vertices_in_use(const DrawContext& frame, VertexStage& out, WorkerPool& pool);

// Bit k set: outside clip plane k (project.hpp's outcode_of, as the vertex stage's lanes have it).
int outcode(const Vec4& clip);

void clip_triangle(const std::array<ClipVertex, 3>& triangle, ClipPolygon& out);

ScreenVertex to_screen(const Vec4& clip, const Viewport& viewport);

// False when the triangle has no area on screen or is culled. The corners on screen and their
// weights of the original triangle's vertices (null: they are its vertices 0, 1 and 2).
bool setup_triangle(const ScreenVertex& c0, const ScreenVertex& c1, const ScreenVertex& c2,
                    const std::array<std::array<float, 3>, 3>* weights, std::uint32_t triangle,
                    const Viewport& viewport, CullMode cull, TriangleSetup& out,
                    SetupCorners& corners_out);
// The order setup takes a triangle's corners in, clockwise on screen (image y down): a front
// face, counter-clockwise as OpenGL's, has its last two swapped.
constexpr std::array<std::uint8_t, 3> clockwise_corners(Facing facing) {
  return facing == Facing::front ? std::array<std::uint8_t, 3>{0, 2, 1}
                                 : std::array<std::uint8_t, 3>{0, 1, 2};
}

// The corners setup_triangle gave for t, a whole triangle of the mesh (not a clipped piece),
// again from t and the vertices: the sum of its edges' c is its doubled area, and its corner
// order is clockwise_corners of its facing.
SetupCorners corners_of_unclipped(const TriangleSetup& t, const TriangleMesh& mesh,
                                  const VertexStage& vertices);
// The same for a piece of a clipped triangle.
bool setup_triangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                    std::uint32_t triangle, const Viewport& viewport, CullMode cull,
                    TriangleSetup& out, SetupCorners& corners_out);

// Sample offsets inside a pixel, in 1/256 pixel: the centre for 1 sample, a rotated grid for 4,
// an n-rooks pattern otherwise.
std::vector<std::array<int, 2>> sample_offsets(int samples);

// The surface at a point of a set-up triangle: interpolated, perspective-correct. The material
// is referenced, not copied: flat and Gouraud pixels never read it.
struct Fragment {
  std::array<float, 3> weights{};  // of the original triangle's vertices, when interpolated
  Vec3 position, normal;           // when interpolated (normal re-normalised)
  const SurfaceMaterial* material = nullptr;
  Color vertex_color;       // Phong: the mesh's colour here, when it has colours
  Color lit;                // Gouraud: the vertices' lit colours interpolated here
  Vec2 uv;                  // when interpolated
  Vec3 tangent, bitangent;  // when interpolated (a normal map's tangent frame)
  float view_depth = 0;     // eye-space distance along the view axis
};

// Which per-vertex values a frame's attribute planes interpolate (all but the probe's weights):
// the mesh's positions, normals and colours, or for Gouraud the lit colours. The rule of
// setup_planes, and of the lane kernel's planes_of_unclipped. The vertex stage's lit colours must
// be in place (after light_vertices_in_use).
PlaneSources plane_sources(const DrawContext& frame, const VertexStage& vertices);
// Whether planes_of_unclipped can make the frame's planes: all but the probe's weights.
inline bool planes_in_lanes(const DrawContext& frame) { return frame.planes.weights < 0; }

// The planes of triangle t (frame.planes.stride floats at out), from its corners' values.
void setup_planes(const DrawContext& frame, const VertexStage& vertices, const TriangleSetup& t,
                  const SetupCorners& corners, float* out);

// The fragment at image position (x, y) in pixels (a pixel's top-left corner is its integer
// coordinates), from the triangle's planes, in float (planes.hpp): each attribute is its plane
// over the 1/w plane.
Fragment fragment_at(const DrawContext& frame, const TriangleSetup& t, const float* planes, float x,
                     float y);

// The lighting at a fragment by the frame's shading mode. terms, if not null, gets the split.
Color shade_fragment(const DrawContext& frame, const VertexStage& vertices, const TriangleSetup& t,
                     const Fragment& f, ShadedTerms* terms);

// Lighting with its terms separated (the AOVs); the sum is evaluate_lighting's, unclamped.
Color lighting_with_terms(const SurfacePoint& p, const Eye& eye, const Material& m,
                          std::span<const Light> lights, const LightingOptions& o,
                          ShadedTerms* terms);

}  // namespace phong::raster

namespace phong::raster {

// How far past the pixels they draw the lane kernels compute edge values: a group of 16 pixels
// and one more step past the last column, one row past the last. Every value within that reach
// must be below kNarrowEdgeLimit in magnitude for the 32-bit lanes (TriangleSetup::narrow_edges).
inline constexpr int kLaneReachX = 33, kLaneReachY = 2;
inline constexpr std::int64_t kNarrowEdgeLimit = std::int64_t(1) << 31;

// A triangle's edges over the samples of the part of its box in one tile, pixels [x0, x1] x
// [y0, y1] (the samples' offsets: the viewport's sample extent): false when no sample there
// is inside every edge (the box reaches the tile, the triangle does not), so the part is not
// stepped through at all. Otherwise `fitted` is the triangle with each edge that every sample
// of the part is inside made the constant 0 (inside: the test is E >= 0), and narrow_edges
// decided again for the part alone. A large triangle, whose edges need 64-bit lanes over its
// whole box, then mostly gets 32-bit ones, and only constant edges in the tiles it covers
// whole. The samples found inside are the same ones, bit for bit.
bool fit_to_tile_part(const TriangleSetup& t, int x0, int y0, int x1, int y1,
                      const Viewport& viewport, TriangleSetup& fitted);

// Where flat shading from the centroid lights a mesh triangle: its centroid and face normal
// (not unit: the equation normalises it) and, for a material that takes vertex colours, the
// mean of its vertices' colours (zero when the mesh has none). shade_fragment and
// light_kept_triangles both light it here.
struct FlatPoint {
  Vec3 position, normal;
  Color color;
};
FlatPoint flat_point(const TriangleMesh& mesh, std::uint32_t triangle);

// All set-up triangles of a frame, in chunks of consecutive mesh triangles set up and binned
// by one task each; for each screen tile, each chunk lists the triangles that may touch it.
// A tile reads the chunks in order, so its triangles come in submission order (depth ties
// resolve as OpenGL's GL_LESS does) whatever the thread count. A triangle's id is its chunk
// and its place there (chunk << 16 | place: a chunk of at most 8192 triangles clips into at most
// 7 pieces each).
struct SetupStage {
  // A chunk's setups and their planes live in its slice of the stage's shared buffers, which are
  // large enough for huge pages (a fresh process pays about 12 us per 4 KiB page it first
  // touches, which made setup most of a cold frame's geometry time); a chunk whose clipped
  // pieces outgrow its slice moves to buffers of its own. Each chunk has its own cache lines:
  // neighbouring chunks are set up at the same time by different workers, and `count` changes
  // with every triangle.
  struct alignas(64) Chunk {
    TriangleSetup* triangles = nullptr;
    float* planes = nullptr;
    std::size_t count = 0, capacity = 0;
    StageBuffer<TriangleSetup> own_triangles;  // in use only after the slice overflowed
    StageBuffer<float> own_planes;
    // When the planes wait for the lit vertices (finish_setup): the corners of the setups that
    // are pieces of clipped triangles, in place order (a whole triangle's come from its setup).
    struct PieceCorners {
      std::size_t place;
      SetupCorners corners;
    };
    std::vector<PieceCorners> clipped_corners;
    // Of the setups kept, those whose box begins in the band set up (all, with one band): each
    // setup is counted once however many bands it reaches (RenderStats::triangles_drawn).
    std::size_t beginning_here = 0;
    // In the counting pass (Bands::counting): how many of the chunk's setups reach each tile row.
    std::vector<std::uint32_t> row_setups;
    // The places in `triangles` that touch each tile: those of tile t are
    // bin_places[bin_start[t], bin_start[t + 1]).
    StageBuffer<std::uint32_t> bin_start, bin_places;

    std::span<const TriangleSetup> setups() const { return {triangles, count}; }
    std::span<const std::uint32_t> bin(int tile) const {
      return std::span(bin_places)
          .subspan(bin_start[std::size_t(tile)],
                   bin_start[std::size_t(tile) + 1] - bin_start[std::size_t(tile)]);
    }
  };
  std::vector<Chunk> chunks;  // kept between frames for their capacity
  StageBuffer<TriangleSetup> shared_triangles;
  StageBuffer<float> shared_planes;
  // The other set of shared buffers, when frames use two in turn (setup_triangles).
  StageBuffer<TriangleSetup> previous_triangles;
  StageBuffer<float> previous_planes;
  // Flat shading from the centroid: the lit colour (and terms, with term AOVs) of each mesh
  // triangle that setup kept, by its number in the mesh (light_kept_triangles).
  StageBuffer<Color> flat_color;
  StageBuffer<ShadedTerms> flat_terms;
  int chunk_count = 0;
  int tiles_x = 0, tiles_y = 0;
  std::size_t plane_stride = 0;

  // A frame whose setups would outgrow RenderSettings::setup_memory is set up and drawn in bands
  // of whole tile rows, one after the other (plan_bands): only one band's setups are held at a
  // time. Each tile sees the same setups, in the same order, as with one band.
  struct Bands {
    // Mesh triangles [16 g, 16 g + 16) are group g: a lane group of setup_in_lanes lies in one.
    static constexpr std::size_t kGroup = 16;
    static constexpr std::uint16_t kNoRow = 0xffff;
    // Band b is tile rows [first_row[b], first_row[b + 1]); one band: every row.
    std::vector<int> first_row = {0, 1 << 30};
    int current = 0;  // the band being set up
    // The pass before the bands (counting): every triangle is set up, none kept; it notes the
    // first and last tile row each group's setups reach ({kNoRow, 0}: none; culled, clipped
    // away, between samples), which the bands' passes read to skip the groups that reach none
    // of their rows, and counts each chunk's setups a tile row (Chunk::row_setups).
    bool counting = false;
    StageBuffer<std::array<std::uint16_t, 2>> group_rows;

    int count() const { return int(first_row.size()) - 1; }
    int first() const { return first_row[std::size_t(current)]; }
    int last() const { return first_row[std::size_t(current) + 1] - 1; }
    // The tiles of the current band: [first_tile, end_tile).
    int first_tile(int tiles_x) const { return first() * tiles_x; }
    int end_tile(int tiles_x, int tiles_y) const { return std::min(tiles_y, last() + 1) * tiles_x; }
  };
  Bands bands;

  static constexpr int kPlaceBits = 16;
  static std::uint32_t id_of(int chunk, std::size_t place) {
    return std::uint32_t(chunk) << kPlaceBits | std::uint32_t(place);
  }
  const TriangleSetup& triangle(std::uint32_t id) const {
    return chunks[id >> kPlaceBits].triangles[id & ((1u << kPlaceBits) - 1)];
  }
  const float* planes(std::uint32_t id) const {
    return chunks[id >> kPlaceBits].planes + (id & ((1u << kPlaceBits) - 1)) * plane_stride;
  }
  std::size_t triangle_count() const {
    std::size_t n = 0;
    for (int c = 0; c < chunk_count; ++c) n += chunks[std::size_t(c)].count;
    return n;
  }
  // The setups whose box begins in the current band (all of them, with one band).
  std::size_t triangles_beginning_here() const {
    std::size_t n = 0;
    for (int c = 0; c < chunk_count; ++c) n += chunks[std::size_t(c)].beginning_here;
    return n;
  }
};

// Setup, planes and bins of every triangle. A frame that lights its vertices needs their lit
// colours for its planes but lights only the vertices of the triangles setup keeps: then
// setup_triangles sets up and marks those vertices in use, and finish_setup makes the planes
// and bins after light_vertices_in_use. Otherwise setup_triangles does all and finish_setup
// nothing. run_geometry runs the stages in their order.
void setup_triangles(const DrawContext& frame, VertexStage& vertices, SetupStage& out,
                     WorkerPool& pool);
void finish_setup(const DrawContext& frame, const VertexStage& vertices, SetupStage& out,
                  WorkerPool& pool);

// Flat shading from the centroid (lights_triangles): each kept triangle lit once, at its
// centroid with its face normal, in the lighting kernel's lanes, into out.flat_color (and
// flat_terms). The same bits as shade_fragment gives for it (the kernel's lanes are the
// scalar equation's), which the pixel probe uses.
void light_kept_triangles(const DrawContext& frame, SetupStage& out, WorkerPool& pool);

// The vertex stage and setup of a frame; seconds of each, vertex lighting counted as vertex.
struct GeometryTimes {
  double vertices = 0, setup = 0;
};
GeometryTimes run_geometry(const DrawContext& frame, VertexStage& vertices, SetupStage& setups,
                           WorkerPool& pool);
// run_geometry in its two parts: the vertex stage once a frame (its seconds), then the setup of
// each band in turn (setups.bands.current), which lights what the band needs lit.
double run_vertex_stage(const DrawContext& frame, VertexStage& vertices, WorkerPool& pool);
GeometryTimes set_up_band(const DrawContext& frame, VertexStage& vertices, SetupStage& setups,
                          WorkerPool& pool);

// The bands a frame is set up and drawn in (setups.bands). One when the setups of every mesh
// triangle would fit RenderSettings::setup_memory; otherwise a counting pass of setup finds how
// many setups reach each tile row, and each band is as many rows as fit (at least one).
void plan_bands(const DrawContext& frame, VertexStage& vertices, SetupStage& setups,
                WorkerPool& pool);

struct ImageTargets {
  Image* color;  // one of these two, per RenderSettings::color_format
  Image8* color8;
  Image *emissive, *ambient, *diffuse, *specular, *normal, *depth, *uv,
      *albedo;  // null when not selected
  // The data-set images (resolve_tile_data); normal is made for camera_normal too.
  Image *window_depth = nullptr, *coverage = nullptr, *camera_normal = nullptr;
  IdImage *object_id = nullptr, *instance_id = nullptr, *material_id = nullptr;
  // color8's bytes: to_unorm8 of the colour (linear), or srgb8_of_linear (ColorFormat::srgb8).
  // An sRGB frame's tiles resolve to float and are encoded when done: the specialised resolves
  // and the drawn colours write linear bytes only.
  ColorEncoding color8_encoding = ColorEncoding::linear;
  // RenderSettings::transparent_background: the general resolve writes coverage here and the
  // colour over a black background, blend_tile adds its surfaces, and the tile divides the
  // colour by it (straight_colors).
  Image* alpha = nullptr;
};

// Copies n bytes of a finished 8-bit image row to `to`, its whole aligned 16-byte pieces with
// stores that bypass the cache. The frame writes each byte of its image once and reads none
// back, and an ordinary store first reads the line it writes into: for a 1080p frame, 6 MB
// read from memory for nothing. A thread ends its tile's copies with end_copies_past_cache(),
// so they are done before the frame is handed on.
void copy_past_cache(std::uint8_t* to, const std::uint8_t* from, std::size_t n);
void end_copies_past_cache();

// Where a tile's resolve writes its colours: straight into the float image, or into a tile
// buffer that is converted to 8 bits when the tile is done. Image pixel (x, y) is at
// pixels[index(x, y)].
struct ColorTarget {
  Color* pixels;
  std::size_t stride;
  int x0, y0;  // the tile's first pixel
  std::size_t index(int x, int y) const {
    return std::size_t(y - y0) * stride + std::size_t(x - x0);
  }
  Color& at(int x, int y) const { return pixels[index(x, y)]; }
};

void rasterize_tile(const DrawContext& frame, const VertexStage& vertices, const SetupStage& setups,
                    int tile, const ImageTargets& targets);

}  // namespace phong::raster
