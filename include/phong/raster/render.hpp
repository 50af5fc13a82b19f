// The CPU rasterizer: draws a world-space triangle mesh with a look-at perspective camera and
// evaluates the lighting function per triangle, vertex or pixel (ShadingMode). OpenGL's
// conventions throughout: pixel centres at +0.5, counter-clockwise front faces, depth test
// GL_LESS, homogeneous clipping, perspective-correct interpolation. Image row 0 is the top.
// The image is identical, bit for bit, for every thread count.
#pragma once

#include "phong/image/image.hpp"
#include "phong/lighting/evaluate.hpp"
#include "phong/lighting/kernel.hpp"
#include "phong/mesh/mesh.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

namespace phong {

// A look-at camera; fov_y_deg is read under the perspective projection, ortho_height (world
// units the image spans vertically) under the orthographic one.
struct CameraView {
  Vec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
  float fov_y_deg = 45;
  float near = 0.1f, far = 100;
  Projection projection = Projection::perspective;
  float ortho_height = 2;
};

enum class CullMode { none, back, front };

// Extra images, one per term of the equation, so a student sees what each contributes.
// uv: the interpolated texture coordinates (s, t, 0); albedo: rho_d where it is drawn, the
// diffuse map's texel and vertex colours in it. The data-set images (RenderOutput) besides.
struct AovSelection {
  bool emissive = false, ambient = false, diffuse = false, specular = false;
  bool normal = false, depth = false, uv = false, albedo = false;
  bool window_depth = false, coverage = false, object_id = false, instance_id = false,
       material_id = false;
  bool camera_normal = false;
  bool any_term() const { return emissive || ambient || diffuse || specular; }
  bool any_id() const { return object_id || instance_id || material_id; }
  // The images resolve_tile_data writes after the tile's resolve.
  bool any_data() const { return window_depth || coverage || any_id(); }
  bool any() const {
    return any_term() || normal || depth || uv || albedo || any_data() || camera_normal;
  }
};

// The AOVs by the names the command line and the bindings use.
inline constexpr const char* kAovNames =
    "emissive, ambient, diffuse, specular, normal, depth, uv, albedo, window_depth, coverage, "
    "object_id, instance_id, material_id, camera_normal";
// Turns on the AOV called name; false (and nothing changed) for a name that is not in kAovNames.
bool select_aov(AovSelection& selection, std::string_view name);

// The widest and tallest image, in pixels: up to it the rasterizer's edge coefficients fit 32
// bits (2^24 sub-pixels a side: src/raster/pipeline.hpp). The one limit on a side: scene files,
// --size, Python and the page check it (check_render_overrides,
// phong/frontend/render_overrides.hpp) and their messages quote it.
inline constexpr int kMaxImageSide = 65536;

// How the colour image is kept: linear float (RenderOutput::color), or 8 bits a channel as an
// 8-bit PNG stores them (RenderOutput::color8: to_unorm8 of the float value, the same bits):
// a quarter of the float image's memory traffic, and what an OpenGL RGBA8 framebuffer holds),
// or 8 bits sRGB-encoded (RenderOutput::color8: srgb8_of_linear of the float value, as an sRGB
// PNG stores it and as OpenGL's GL_FRAMEBUFFER_SRGB writes an sRGB framebuffer).
enum class ColorFormat { linear_float, unorm8, srgb8 };

struct RenderSettings {
  int width = 640, height = 480;  // each 1 to kMaxImageSide (the front ends check it)
  int samples = 1;                // per pixel; 1 is the pixel centre
  Color background{};
  ShadingMode shading = ShadingMode::phong;
  CullMode cull = CullMode::none;
  AovSelection aovs{};
  int threads = 0;  // 0: default_render_threads
  // The instruction set of the lighting kernels: automatic is PHONG_SIMD if set, else the widest
  // the processor runs. Images are identical for every target (docs/performance.md).
  SimdTarget simd = SimdTarget::automatic;
  ColorFormat color_format = ColorFormat::linear_float;
  // No background: RenderOutput::alpha is each pixel's coverage by the surfaces (the blended ones
  // by their alpha), and the colour is the surfaces' alone, straight (not multiplied by alpha;
  // 0 where nothing was drawn). `background` is not used.
  bool transparent_background = false;
  // The memory a band of a frame's triangle setups may take. A frame whose setups would take
  // more than twice this (estimated: one setup per mesh triangle, per two with culling) is set
  // up and drawn in bands of tile rows, one after the other, each within it; a smaller frame is
  // one band (the pass that sizes the bands costs about one setup of the mesh). The image is
  // the same for any value (docs/design.md, "Bands").
  std::size_t setup_memory = std::size_t(64) << 20;
};

// The scene as the rasterizer sees it. The mesh is in world space with unit vertex normals;
// triangle_materials (one per triangle, or empty: material 0) index `materials`.
struct DrawInput {
  const TriangleMesh& mesh;
  std::span<const SurfaceMaterial> materials;
  std::span<const Light> lights;
  LightingOptions lighting;
  CameraView camera;
  RenderSettings settings;
  // For the object_id image: object i owns triangles [first[i], first[i + 1]) (World's
  // object_first_triangle); empty: the whole mesh is object 1. The same for instance_id
  // (World's instance_first_triangle).
  std::span<const std::uint32_t> object_first_triangle = {};
  std::span<const std::uint32_t> instance_first_triangle = {};
};

struct RenderStats {
  int threads = 0;  // the frame's worker threads, the caller among them
  std::size_t triangles_in = 0;
  // After clipping (a clipped triangle counts its pieces), culling and dropping what covers no
  // sample (a box with none; a small triangle between samples).
  std::size_t triangles_drawn = 0;
  double seconds_vertices = 0, seconds_setup = 0, seconds_raster = 0;
  SimdTarget simd = SimdTarget::automatic;  // the lighting kernel the frame used
  // The mesh's triangles were drawn in an order with more locality than its own (the same
  // image: docs/design.md, "Draw order").
  bool local_order = false;
  int bands = 1;           // of tile rows, set up and drawn one after the other (setup_memory)
  bool cancelled = false;  // stopped by its StopCheck before every tile was drawn
};

struct RenderOutput {
  Image color;    // with ColorFormat::linear_float, else empty
  Image8 color8;  // with ColorFormat::unorm8 or srgb8, else empty
  // Present when selected: each light's terms summed, as the colour would be without the others;
  // normal is the world-space shading normal (not remapped); depth is eye-space distance along
  // the view axis (0 where nothing was drawn). Normal, depth, uv, albedo and window depth are
  // averages over the pixel's covered samples; the one-channel images hold their value in all
  // three channels.
  std::optional<Image> emissive, ambient, diffuse, specular, normal, depth, uv, albedo;
  // The data-set images. window_depth: the depth test's [0, 1] (1, the clear depth, where nothing
  // was drawn); coverage: the fraction of the pixel's samples a triangle covers; camera_normal:
  // the normal image turned into eye space (OpenGL's axes: x right, y up, z towards the viewer).
  std::optional<Image> window_depth, coverage, camera_normal;
  // object_id, instance_id and material_id: 1 + the index of the object, of the instance
  // (DrawInput::object_first_triangle, instance_first_triangle) and of the material
  // (DrawInput::materials) of the triangle that covers most of the pixel's samples (of equal
  // counts, the one its first such sample shows), 0 where nothing was drawn.
  std::optional<IdImage> object_id, instance_id, material_id;
  // With RenderSettings::transparent_background: the colour's alpha, in all three channels.
  std::optional<Image> alpha;
  RenderStats stats;
};

// Each AOV's name (as kAovNames has them), its flag and its image: what the command line and
// the bindings list.
// What an AOV's pixels hold: three channels, one value (in all three), or a whole-number id.
enum class AovValues { three, one, id };
struct AovSlot {
  const char* name;
  bool AovSelection::*selected;
  AovValues values;
  std::optional<Image> RenderOutput::*image = nullptr;  // three and one
  std::optional<IdImage> RenderOutput::*ids = nullptr;  // id
  bool present_in(const RenderOutput& out) const {
    return values == AovValues::id ? bool(out.*ids) : bool(out.*image);
  }
};
inline constexpr std::array<AovSlot, 14> kAovSlots{{
    {"emissive", &AovSelection::emissive, AovValues::three, &RenderOutput::emissive},
    {"ambient", &AovSelection::ambient, AovValues::three, &RenderOutput::ambient},
    {"diffuse", &AovSelection::diffuse, AovValues::three, &RenderOutput::diffuse},
    {"specular", &AovSelection::specular, AovValues::three, &RenderOutput::specular},
    {"normal", &AovSelection::normal, AovValues::three, &RenderOutput::normal},
    {"depth", &AovSelection::depth, AovValues::one, &RenderOutput::depth},
    {"uv", &AovSelection::uv, AovValues::three, &RenderOutput::uv},
    {"albedo", &AovSelection::albedo, AovValues::three, &RenderOutput::albedo},
    {"window_depth", &AovSelection::window_depth, AovValues::one, &RenderOutput::window_depth},
    {"coverage", &AovSelection::coverage, AovValues::one, &RenderOutput::coverage},
    {"object_id", &AovSelection::object_id, AovValues::id, nullptr, &RenderOutput::object_id},
    {"instance_id", &AovSelection::instance_id, AovValues::id, nullptr, &RenderOutput::instance_id},
    {"material_id", &AovSelection::material_id, AovValues::id, nullptr, &RenderOutput::material_id},
    {"camera_normal", &AovSelection::camera_normal, AovValues::three, &RenderOutput::camera_normal},
}};

// progress(done, total) is called from the calling thread, at most every 100 ms.
using ProgressCallback = std::function<void(int done, int total)>;
// stop() is called from the calling thread about every 20 ms while a frame's tiles are drawn
// (a Ctrl-C seen between them, for instance); when it returns true no more tiles are started and
// the frame ends with RenderStats::cancelled, its images incomplete.
using StopCheck = std::function<bool()>;

// Renders one frame. A Renderer keeps its buffers between frames, so drawing again (a benchmark,
// an animation, an interactive viewer) allocates nothing; render() is a one-off Renderer.
// It also keeps tables derived from a mesh's topology (the material of each vertex, the order
// its triangles are drawn in: docs/design.md, "Draw order"), recognised
// by the addresses and sizes of the mesh's triangle and material arrays: after changing those
// in place, call forget_meshes() (positions, normals, colours, lights, camera may change freely).
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The output stays valid until the next call.
  const RenderOutput& render(const DrawInput& input, const ProgressCallback& progress = {},
                             const StopCheck& stop = {});
  // The last frame's output, moved out rather than copied (the next frame allocates anew).
  RenderOutput release_output();

  void forget_meshes();

 private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

RenderOutput render(const DrawInput& input, const ProgressCallback& progress = {},
                    const StopCheck& stop = {});

// A frame of fewer samples (width x height x samples) is drawn on the calling thread alone by
// default: there a second thread's hand-offs between the frame's stages cost more than it saves
// (measured: docs/performance.md, "Threads for small frames"); 640x360 at 4 samples is under it.
inline constexpr std::int64_t kThreadedSamples = std::int64_t(1) << 20;
// The threads a frame of RenderSettings::threads 0 is drawn with: one below kThreadedSamples,
// one per hardware thread from it.
int default_render_threads(const DrawInput& input);

// The terms of the equation at a point, unclamped: emissive, ambient (the global ambient's
// included), diffuse, specular.
struct LightingTerms {
  Color emissive, ambient, diffuse, specular;
};

// The texels of a point's maps, by slot: those its material has.
using MapTexels = PerMapSlot<std::optional<Color>>;

// Which map's texel scales a reflectance (rho_a, rho_d, rho_s, I_e, by its slot) before lighting
// (docs/lighting.md): each map its own reflectance, under every rule; under the reflectance rule
// (the notes) the diffuse map's also rho_d, and rho_a when there is no ambient map, as
// GL_COLOR_MATERIAL's GL_AMBIENT_AND_DIFFUSE would. Under modulate the diffuse map's texel
// meets the lit colour instead (textured_color).
std::optional<MapSlot> texel_before_lighting(MapSlot reflectance, const PerMapSlot<bool>& has,
                                             TextureRule rule);
// The material with those texels in it: Phong shading lights each point with it.
Material material_before_lighting(Material m, const MapTexels& texels, TextureRule rule);

// The texels of a point's pixel maps (PixelMaps): those its material has.
using PixelTexels = PerPixelMap<std::optional<Color>>;
// The material a Phong pixel is lit with when its material s has pixel maps, from m (s's
// material, vertex colours applied): with a metallic-roughness map, phong_material_from_pbr of
// s.pbr with the texel's metallic and roughness (and under the reflectance rule the diffuse
// texel in the base colour, as in rho_d), the emissive texel in I_e, the other reflectance maps
// unused (their reflectances are the mapping's); else material_before_lighting. Then the
// shininess map's texel in f and the occlusion map's in rho_a. The renderer, the probe and
// `explain` call this one function.
Material material_at_pixel(Material m, const SurfaceMaterial& s, const MapTexels& texels,
                           const PixelTexels& pixel, TextureRule rule);

// The normal a tangent-space normal map gives at a point (docs/lighting.md): the texel's
// (2 T - 1) in the frame of the unit normal n and the interpolated tangent and bitangent (made
// unit), its x and y scaled by strength, made unit. Phong shading lights the point with it.
Vec3 mapped_normal(const Vec3& n, const Vec3& tangent, const Vec3& bitangent, const Color& texel,
                   float strength);

// The colour of a point lit without the texels of `texels`, with them (docs/lighting.md): flat
// and Gouraud light before any pixel exists, and OpenGL's GL_MODULATE multiplies the lit colour.
// lit: the lit colour (clamped per the options). The ambient, specular and emissive texels (flat
// and Gouraud have them; Phong put them in before lighting) scale their terms. Then, with one
// colour (SpecularColor::single) under modulate and no such texels, the diffuse texel multiplies
// the colour. Otherwise the colour is split into a part the diffuse texel multiplies and a part
// added after, from its terms, each clamped as OpenGL clamps its primary and secondary colours:
// modulate multiplies all but the specular term; reflectance (the notes) multiplies the diffuse
// term and the ambient one when the diffuse texel scales rho_a (texel_before_lighting), and adds
// the others.
bool splits_textured_color(const LightingOptions& o,
                           const MapTexels& texels = {});  // whether textured_color reads terms
Color textured_color(const Color& lit, const LightingTerms* terms, const MapTexels& texels,
                     const LightingOptions& o);
inline Color textured_color(const Color& lit, const LightingTerms* terms,
                            const Color& diffuse_texel, const LightingOptions& o) {
  MapTexels texels;
  texels.diffuse = diffuse_texel;
  return textured_color(lit, terms, texels, o);
}

// A map at a probed pixel: where it was sampled, at what level of detail, and what it gave.
struct MapProbe {
  std::string source;  // the image file
  Vec2 st{};           // texture coordinates: the uv with the map's scale and offset
  float lod = 0;       // lambda: <= 0 magnifies, 1 is the first smaller level
  Texel texel{};
};

// What `phong explain` shows about one pixel centre.
struct PixelProbe {
  bool covered = false;
  std::uint32_t triangle = 0;          // index into the mesh's triangles
  std::array<float, 3> barycentric{};  // perspective-correct, of the original triangle
  Vec3 position{}, normal{};           // interpolated, world space (normal re-normalised)
  Vec2 uv{};                           // interpolated, when the mesh has texture coordinates
  Facing facing = Facing::front;
  float depth = 0;  // window depth in [0, 1]
  // Interpolated, vertex colours applied, with the texels that scale it before lighting
  // (material_before_lighting, and under Phong shading material_at_pixel).
  SurfaceMaterial material{};
  PerMapSlot<std::optional<MapProbe>> maps{};  // those the material has
  std::optional<MapProbe> normal_map;  // Phong, when the material has one (normal: the mapped)
  PerPixelMap<std::optional<MapProbe>> pixel_maps{};  // Phong: those the material has
  std::array<Color, 3> vertex_colors{};  // Gouraud: the lit, clamped colours at the vertices
  Color gouraud{};                       // Gouraud: their interpolation at the pixel (textured)
  Color flat{};                          // flat: the triangle's colour (textured)
  // The surface's alpha at the pixel centre (SurfaceAlpha; its mode is material.alpha's). The
  // probe finds the surface as the render covers it: blended triangles are not it and cut-out
  // fragments are not there; blended_in_front counts the blended triangles over it.
  float alpha = 1;
  int blended_in_front = 0;
};

PixelProbe probe_pixel(const DrawInput& input, int x, int y);

// The point the lighting sees at a probed pixel, as the renderer lit it: the probe's normal is
// normalised already and is used as it is (NormalForm::unit), so `explain` gets the pixel's bits.
inline SurfacePoint surface_point_of(const PixelProbe& probe) {
  return {probe.position, probe.normal, probe.facing, NormalForm::unit};
}

// The eye the lighting sees: the camera position (local viewer) and the constant direction
// towards the viewer (infinite viewer: from the target to the eye).
Eye eye_of(const CameraView& camera);

// Where a blended triangle comes in the order blended surfaces are drawn (docs/textures.md,
// "Alpha"), by phong and by the OpenGL reference: its centroid's distance along the view axis,
// the far first; equal ones in mesh order.
float blend_order_depth(const TriangleMesh& mesh, const CameraView& camera, std::uint32_t triangle);

// Pixel-centre-to-world helpers shared with the command line.
Mat4 view_from_world(const CameraView& camera);
Mat4 clip_from_view(const CameraView& camera, int width, int height);

}  // namespace phong
