// The rasterizer's stages and the structs they hand each other:
//   transform_vertices -> VertexStage      (clip positions; Gouraud colours per vertex)
//   clip_triangle      -> ClipPolygon      (homogeneous clipping against the view frustum)
//   setup_triangle     -> TriangleSetup    (fixed-point edge functions, depth plane, bounds)
//   rasterize_tile + resolve               (coverage and depth per sample, then shading)
// Fixed point: 8 sub-pixel bits, so screen positions are multiples of 1/256 pixel.
#pragma once

#include "phong/lighting/kernel.hpp"
#include "phong/raster/render.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace phong::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = std::int64_t(1) << kSubpixelBits;
inline constexpr int kTileSize = 64;
inline constexpr std::uint32_t kNoTriangle = 0xffffffffu;

// The terms of the equation at a point, for the AOV images.
struct ShadedTerms {
  Color emissive, ambient, diffuse, specular;
};

struct VertexStage {
  std::vector<Vec4> clip;            // clip_from_world * position
  std::vector<Color> front, back;    // Gouraud: lit colours (back only when two-sided)
  std::vector<ShadedTerms> front_terms, back_terms;  // Gouraud with term AOVs
  // The material of each vertex, kept while the mesh's arrays are the same ones (a Renderer
  // drawing one mesh frame after frame); a mesh edited in place must come with new arrays
  // or a new Renderer.
  struct MeshKey {
    const void *positions = nullptr;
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
  std::array<std::int64_t, 3> a, b, c, bias;
  double inv_area2;               // 1 / (E_0 + E_1 + E_2), so lambda_i = E_i * inv_area2
  double z_a, z_b, z_c;           // window depth = z_a X + z_b Y + z_c
  std::array<float, 3> inv_w;     // 1 / clip w at each corner
  std::array<std::array<float, 3>, 3> weights;  // corner i's weights of the original vertices
  int min_x, min_y, max_x, max_y; // pixel bounds, inclusive, inside the image
  std::uint32_t triangle;
  Facing facing;
};

struct Viewport {
  int width, height;
};

struct FrameContext {
  const DrawInput& input;
  Mat4 clip_from_world;
  Viewport viewport;
  Eye eye_at;
  const LightingKernel* kernel;  // the SIMD target's, for the whole frame
  const Eye& eye() const { return eye_at; }
};

FrameContext make_frame_context(const DrawInput& input);

class WorkerPool;

void transform_vertices(const FrameContext& frame, VertexStage& out, WorkerPool& pool);

void clip_triangle(const std::array<ClipVertex, 3>& triangle, ClipPolygon& out);

// False when the triangle has no area on screen or is culled.
bool setup_triangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                    std::uint32_t triangle, const Viewport& viewport, CullMode cull,
                    TriangleSetup& out);

// Sample offsets inside a pixel, in 1/256 pixel: the centre for 1 sample, a rotated grid for 4,
// an n-rooks pattern otherwise.
std::vector<std::array<int, 2>> sample_offsets(int samples);

// The surface at a point of a set-up triangle: interpolated, perspective-correct. The material
// is referenced, not copied: flat and Gouraud pixels never read it.
struct Fragment {
  std::array<float, 3> weights;  // of the original triangle's vertices
  Vec3 position, normal;         // with FragmentParts::surface
  const SurfaceMaterial* material = nullptr;
  Color vertex_color;            // interpolated, with FragmentParts::surface and vertex colours
  float view_depth = 0;          // eye-space distance along the view axis (clip w)

  // The material the lighting sees here: vertex colours replace ambient and diffuse.
  Material lit_material() const {
    Material m = material->material;
    if (material->vertex_colors == VertexColors::ambient_and_diffuse) m.ambient = m.diffuse = vertex_color;
    return m;
  }
};

// What of a fragment a shading mode reads: flat and Gouraud need only the weights (and the
// material); Phong and the normal image need the interpolated surface.
enum class FragmentParts { weights, surface };

// x, y: image position in pixels (the pixel's top-left corner is its integer coordinates).
Fragment interpolate_fragment(const FrameContext& frame, const TriangleSetup& t, double x,
                              double y, FragmentParts parts = FragmentParts::surface);

// The lighting at a fragment by the frame's shading mode. terms, if not null, gets the split.
Color shade_fragment(const FrameContext& frame, const VertexStage& vertices,
                     const TriangleSetup& t, const Fragment& f, ShadedTerms* terms);

// Lighting with its terms separated (the AOVs); the sum is evaluate_lighting's, unclamped.
Color lighting_with_terms(const SurfacePoint& p, const Eye& eye, const Material& m,
                          std::span<const Light> lights, const LightingOptions& o,
                          ShadedTerms* terms);

}  // namespace phong::raster

namespace phong::raster {

// Whether the sample at (X, Y), in 1/256 pixel, is inside t under the fill rule.
inline bool covers(const TriangleSetup& t, std::int64_t X, std::int64_t Y) {
  std::int64_t e0 = t.a[0] * X + t.b[0] * Y + t.c[0] + t.bias[0];
  std::int64_t e1 = t.a[1] * X + t.b[1] * Y + t.c[1] + t.bias[1];
  std::int64_t e2 = t.a[2] * X + t.b[2] * Y + t.c[2] + t.bias[2];
  return (e0 | e1 | e2) >= 0;
}

inline float window_depth(const TriangleSetup& t, std::int64_t X, std::int64_t Y) {
  return float(t.z_a * double(X) + t.z_b * double(Y) + t.z_c);
}

// All set-up triangles of a frame, and for each screen tile the indices of those that may
// touch it, in submission order (so depth ties resolve as OpenGL's GL_LESS does).
struct SetupStage {
  std::vector<TriangleSetup> triangles;
  std::vector<std::vector<std::uint32_t>> bins;
  int tiles_x = 0, tiles_y = 0;
  std::vector<std::vector<TriangleSetup>> chunks;  // per-chunk results, kept for their capacity
};

void setup_triangles(const FrameContext& frame, const VertexStage& vertices, SetupStage& out,
                     WorkerPool& pool);

struct ImageTargets {
  Image* color;
  Image *emissive, *ambient, *diffuse, *specular, *normal, *depth;  // null when not selected
};

void rasterize_tile(const FrameContext& frame, const VertexStage& vertices,
                    const SetupStage& setups, int tile, const ImageTargets& targets);

}  // namespace phong::raster
