// The resolve of a tile: after coverage, each pixel's samples to a colour (and the term
// images). Three forms, chosen per tile: the general one (any sample pattern, the term images),
// the specialised one (no extra images, a centred sample pattern: runs of pixels in lanes), and
// the colours drawn with coverage (Gouraud at one sample). What they share is here.
#pragma once

#include "lane_kernels.hpp"
#include "pipeline.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace phong::raster {

// A tile's buffers, kept by each worker across tiles for their capacity.
struct TileBuffers {
  std::vector<std::uint32_t> triangle;  // per sample: index into SetupStage::triangles
  std::vector<std::uint32_t>
      submission;  // per sample, in a local draw order: CoverageBuffer::submission
  std::vector<float> depth;
  std::vector<Color>
      color;  // the tile's colours before their 8-bit conversion (ColorFormat::unorm8)
  std::vector<float>
      drawn_colors;  // ColorPlanes' three planes, when colours are drawn with coverage
};

struct ResolveContext {
  const DrawContext& frame;
  const VertexStage& vertices;
  const SetupStage& setups;
  const ImageTargets& targets;
  const std::vector<std::array<int, 2>>& offsets;
  const TileBuffers& buffers;
  ColorTarget color;
  int tile_x, tile_y, tile_x1, tile_y1;
};

// A colour in 8 bits a channel (to_unorm8), and `count` pixels of one such colour from p.
using Bytes3 = std::array<std::uint8_t, 3>;
Bytes3 bytes_of(const Color& c);
// The same encoded as ImageTargets::color8_encoding says.
Bytes3 bytes_of(const Color& c, ColorEncoding encoding);
void fill_bytes(std::uint8_t* p, int count, const Bytes3& rgb);

// What the resolve found to shade in a tile, in pixel order: one entry per pixel and triangle it
// shows. Phong entries are shaded together afterwards, in SIMD lanes, in runs of one material;
// flat and Gouraud entries get their colour at once. Arrays are structures of arrays so that a
// run is contiguous lanes.
struct ShadeEntries {
  std::vector<float> position[3], normal[3], back, vertex_color[3];
  std::vector<float> color[3], terms[4][3];
  // A textured material's entries: its maps' texels, and (Phong) the reflectances they make
  // before lighting (texel_before_lighting), both by map slot.
  std::vector<float> texel[4][3], reflectance[4][3];
  // A normal-mapped material's entries (Phong): the tangent frame and the normal map's texel.
  std::vector<float> tangent[3], bitangent[3], normal_texel[3];
  // A pixel-mapped material's entries (Phong): the pixel maps' texels by PixelMap, and the
  // exponent each entry is lit with (material_at_pixel).
  std::vector<float> pixel_texel[std::size(kPixelMaps)][3], shininess;
  std::vector<float> uv[2], albedo[3];  // for the uv and albedo images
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
      for (int slot = 0; slot < 4; ++slot) grow(texel[slot][k]), grow(reflectance[slot][k]);
      grow(albedo[k]), grow(tangent[k]), grow(bitangent[k]), grow(normal_texel[k]);
      for (auto& map : pixel_texel) grow(map[k]);
      if (k < 2) grow(uv[k]);
      for (auto& term : terms) grow(term[k]);
    }
    grow(back), grow(weight), grow(view_depth), grow(shininess);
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
  void set_texels(std::size_t i, const MapTexels& texels) {
    for (MapSlot slot : kMapSlots)
      if (const auto& c = texels[slot])
        for (std::size_t k = 0; k < 3; ++k) texel[std::size_t(slot)][k][i] = (*c)[k];
  }
  void set_pixel_texels(std::size_t i, const PixelTexels& texels) {
    for (PixelMap m : kPixelMaps)
      if (const auto& c = texels[m])
        for (std::size_t k = 0; k < 3; ++k) pixel_texel[std::size_t(m)][k][i] = (*c)[k];
  }
  void set_normal_map(std::size_t i, const Vec3& t, const Vec3& b, const Color& c) {
    for (std::size_t k = 0; k < 3; ++k)
      tangent[k][i] = t[k], bitangent[k][i] = b[k], normal_texel[k][i] = c[k];
  }
  Color texel_of(MapSlot slot, std::size_t i) const {
    const auto& t = texel[std::size_t(slot)];
    return {t[0][i], t[1][i], t[2][i]};
  }
  void set_uv_and_albedo(std::size_t i, const Vec2& st, const Color& rho_d) {
    uv[0][i] = st.x, uv[1][i] = st.y;
    for (std::size_t k = 0; k < 3; ++k) albedo[k][i] = rho_d[k];
  }
  Color uv_of(std::size_t i) const { return {uv[0][i], uv[1][i], 0}; }
  Color albedo_of(std::size_t i) const { return {albedo[0][i], albedo[1][i], albedo[2][i]}; }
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
    if (runs.empty() || runs.back().material != m || runs.back().end != i)
      runs.push_back({i, i, m});
    runs.back().end = end;
  }
  void add_to_run(std::size_t i, const SurfaceMaterial* m) { add_to_run(i, m, i + 1); }
  Color color_of(std::size_t i) const { return {color[0][i], color[1][i], color[2][i]}; }
  Color term_of(int p, std::size_t i) const {
    return {terms[p][0][i], terms[p][1][i], terms[p][2][i]};
  }
  ShadedTerms terms_of(std::size_t i) const {
    return {term_of(0, i), term_of(1, i), term_of(2, i), term_of(3, i)};
  }
};

// The colour and terms of a fragment lit without the texels (flat and Gouraud: all of its maps';
// Phong: the diffuse map's under modulate), with them (textured_color). terms: needed when
// splits_textured_color says so.
void texture_lit_color(const LightingOptions& o, const MapTexels& texels, Color& color,
                       ShadedTerms* terms);

// The Phong entries of the tile, through the lighting kernel, one run of a material at a time
// (a textured material's with its entries' texels: set_texels).
// normal_form: unit for the normals of fragments (fragment_at normalised them), as_given for
// the planes' values (evaluate_surface leaves them to the kernel).
void shade_phong_entries(const DrawContext& frame, ShadeEntries& e, bool want_terms,
                         NormalForm normal_form);

// Adds a fragment of a set-up triangle to a tile's entries, as the general resolve and
// blend_tile do: one fragment of triangle `index` at (x, y), in pixels, with its weight. A Phong
// entry waits in its material's run for shade_phong_entries; a flat or Gouraud one gets its
// colour (and terms, with want_terms) at once. Returns the entry's index.
struct AddFragment {
  AddFragment(const ResolveContext& r, ShadeEntries& entries, bool want_terms, bool uv_and_albedo);
  std::size_t operator()(std::uint32_t index, double x, double y, float weight) const;

 private:
  const ResolveContext& r_;
  ShadeEntries& entries_;
  bool want_terms_, uv_and_albedo_, phong_, flat_lit_, maps_, parts_;
};

// The general resolve: each pixel's samples grouped by triangle, each group shaded once at the
// mean of its samples and weighted by its count; every term image.
void resolve_tile_general(const ResolveContext& r);
// The specialised resolve (no extra images, a sample pattern centred on the pixel, a power of
// two samples), in the shading mode of the frame; the same image as the general one.
void resolve_tile_specialised(const ResolveContext& r);
// After the general resolve: the tile's data-set images (RenderOutput: window depth, coverage,
// object and material ids) from its visibility and depth buffers, and the camera-space normals
// from the normals it wrote.
void resolve_tile_data(const ResolveContext& r);
// After the general resolve: the blended triangles binned to the tile (AlphaMode::blend), back to
// front, over its colours (docs/textures.md, "Alpha").
void blend_tile(const ResolveContext& r);
// Over no background (ImageTargets::alpha), after blend_tile: the tile's colours, made over
// black, divided by their alpha (straight alpha, as PNG and OpenEXR readers expect it).
void straight_colors(const ResolveContext& r);
// The colours cover_and_color drew into the tile's ColorPlanes, into the image.
void resolve_drawn_colors(const ResolveContext& r, const ColorPlanes& colors);

}  // namespace phong::raster
