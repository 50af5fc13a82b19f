// Texture maps in the rasterizer: the uv at a pixel and its footprint over the pixel's 2x2 quad,
// a map's texel there, and how a texel enters a colour by the frame's rules
// (LightingOptions::texturing and specular_color; docs/lighting.md).
#pragma once

#include "pipeline.hpp"

namespace phong::raster {

// Whether the frame samples maps: a material has one. A mesh without uvs samples every map at
// uv (0, 0), as OpenGL does with its default texture coordinate.
bool frame_samples_maps(const DrawInput& input);
// Whether a Phong frame's material has maps that change it per pixel (PixelMaps).
bool frame_has_pixel_maps(const DrawInput& input);

// The uv at a point of a triangle, and its derivatives across the 2x2 pixel quad holding the
// point's pixel, as llvmpipe takes them: the quad's right pixel centre minus its left, its lower
// minus its upper (uv per pixel). A quad pixel the triangle does not cover still has its plane
// values (the helper pixels of a GPU).
struct UvFootprint {
  Vec2 uv, d_dx, d_dy;
};
// uv_set: 0 for the mesh's uvs, 1 for its second set (TextureMap::uv_set).
UvFootprint uv_footprint(const DrawContext& frame, const float* planes, float x, float y,
                         int uv_set = 0);

// A map's texel at a footprint: its texture coordinates (the map's scale and offset applied),
// level of detail and filtered value.
struct MapSample {
  Vec2 st;
  float lod = 0;
  Texel texel;
};
MapSample sample_map(const TextureMap& map, const UvFootprint& at);

// A point's maps sampled each on its own uv set, each set's footprint taken once.
class FootprintsAt {
 public:
  FootprintsAt(const DrawContext& frame, const float* planes, float x, float y)
      : frame_(frame), planes_(planes), x_(x), y_(y) {}
  MapSample sample(const TextureMap& map);

 private:
  const DrawContext& frame_;
  const float* planes_;
  float x_, y_;
  std::optional<UvFootprint> of_set_[2];
};

// The texels of a fragment's maps, those its material has when the frame samples maps.
using MapSamples = PerMapSlot<std::optional<MapSample>>;
MapSamples map_samples(const DrawContext& frame, const SurfaceMaterial& material,
                       const float* planes, float x, float y);
MapTexels texels_of(const MapSamples& samples);
// Whether a frame's material has maps it samples, by slot.
PerMapSlot<bool> sampled_maps(const DrawContext& frame, const SurfaceMaterial& material);

// The surface's alpha at a fragment (SurfaceAlpha): the material's alpha times the diffuse
// map's texel alpha (where its picture has alpha) and the opacity map's texel, each sampled as
// the colour maps are, with the level of detail of the pixel's quad.
float surface_alpha(const DrawContext& frame, const SurfaceMaterial& material, const float* planes,
                    float x, float y);

// The texels of a fragment's pixel maps, those its material has when the frame draws them.
using PixelMapSamples = PerPixelMap<std::optional<MapSample>>;
PixelMapSamples pixel_map_samples(const DrawContext& frame, const SurfaceMaterial& material,
                                  const float* planes, float x, float y);
PixelTexels texels_of(const PixelMapSamples& samples);

// The normal map's texel at a fragment, when the frame draws its material's normal map (Phong
// shading, with the tangent frames: PlaneLayout::tangent).
std::optional<MapSample> normal_map_sample(const DrawContext& frame,
                                           const SurfaceMaterial& material, const float* planes,
                                           float x, float y);

// textured_color where the diffuse texel only multiplies (!splits_textured_color: modulate, one
// colour, no ambient, specular or emissive texels), inline for the loops over a run's pixels.
inline Color modulated_color(const Color& lit, const Color& diffuse_texel,
                             const LightingOptions& o) {
  return finish_color(lit * diffuse_texel, o);
}

// A map's texels at the centres of a row's runs of pixels (row py; each run its triangle's),
// into texel[k]: the runs' pixels one after another from texel[k][0], each value as map_samples
// has it. In the frame's SIMD lanes, filled across runs (RasterLanes::texels_of_runs).
void map_texels_of_runs(const DrawContext& frame, const TextureMap& map, const PixelRun* runs,
                        int run_count, int py, float* const (&texel)[3]);
// The same for one run (n pixels of row py from px, of the triangle of `planes`), one pixel at a
// time with the scalar sampler, a quad's uvs taken once for both of its pixels in the row: the
// reference the lanes are tested against.
void scalar_texels_of_run(const DrawContext& frame, const TextureMap& map, const float* planes,
                          int px, int py, int n, float* const (&texel)[3]);

}  // namespace phong::raster
