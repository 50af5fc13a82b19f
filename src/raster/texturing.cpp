// Texture maps in the rasterizer (texturing.hpp).
#include "texturing.hpp"

#include "lane_kernels.hpp"
#include "uv_footprint.hpp"
#include "vertex_colors.hpp"

#include <cmath>

namespace phong::raster {

namespace lanes = PHONG_SIMD_TARGET;

bool frame_samples_maps(const DrawInput& input) {
  // A normal map is drawn under Phong shading only: flat and Gouraud frames do not sample it.
  const bool phong = input.settings.shading == ShadingMode::phong;
  for (const SurfaceMaterial& m : input.materials)
    if (m.maps.reflectance_maps() || (phong && (m.maps.normal || m.maps.pixel.any()))) return true;
  return false;
}

bool frame_has_pixel_maps(const DrawInput& input) {
  if (input.settings.shading != ShadingMode::phong) return false;
  for (const SurfaceMaterial& m : input.materials)
    if (m.maps.pixel.any()) return true;
  return false;
}

namespace {

// The texel colours of the samples taken, by map (a slot or a pixel map).
template <class Texels, class Samples, class Maps>
Texels texels_of_samples(const Samples& samples, const Maps& maps) {
  Texels texels;
  for (auto map : maps)
    if (samples[map]) texels[map] = samples[map]->texel.color;
  return texels;
}

// The slot of a uv set's planes (PlaneLayout), or -1: the mesh has no such uvs and the map is
// sampled at uv (0, 0), as OpenGL samples with its default texture coordinate.
int uv_slot(const DrawContext& frame, int uv_set) {
  return uv_set == 1 ? frame.planes.second_uv : frame.planes.uv;
}

Vec2 vec2_of(const lanes::UvOf<float>& uv) { return {uv.u, uv.v}; }
lanes::UvOf<float> uv_of(const Vec2& v) { return {v.x, v.y}; }

lanes::QuadUvsOf<float> quad_uvs_at(int slot, const float* planes, float qx, float qy) {
  return lanes::quad_uvs(planes, 1 + slot, qx, qy);
}

UvFootprint footprint_of(const lanes::QuadUvsOf<float>& q, const lanes::UvOf<float>& uv) {
  const lanes::FootprintOf<float> f = lanes::footprint(q, uv);
  return {vec2_of(f.uv), vec2_of(f.d_dx), vec2_of(f.d_dy)};
}

}  // namespace

UvFootprint uv_footprint(const DrawContext& frame, const float* planes, float x, float y,
                         int uv_set) {
  const int slot = uv_slot(frame, uv_set);
  if (slot < 0) return {};
  const float qx = 2 * std::floor(x / 2) + 0.5f, qy = 2 * std::floor(y / 2) + 0.5f;
  return footprint_of(quad_uvs_at(slot, planes, qx, qy), lanes::uv_at(planes, 1 + slot, x, y));
}

void map_texels_of_runs(const DrawContext& frame, const TextureMap& map, const PixelRun* runs,
                        int run_count, int py, float* const (&texel)[3]) {
  const int slot = uv_slot(frame, map.uv_set);
  frame.lanes->texels_of_runs(map, runs, run_count, slot < 0 ? -1 : 1 + slot, py, texel);
}

void scalar_texels_of_run(const DrawContext& frame, const TextureMap& map, const float* planes,
                          int px, int py, int n, float* const (&texel)[3]) {
  const int slot = uv_slot(frame, map.uv_set);
  const bool top_row = py % 2 == 0;
  const float centre_y = float(py) + 0.5f, qy = float(py - py % 2) + 0.5f;
  lanes::QuadUvsOf<float> q{};
  for (int j = 0; j < n; ++j) {
    const int x = px + j;
    const bool left = x % 2 == 0;
    UvFootprint at{};
    if (slot >= 0) {
      // A pixel centre at one of the quad's three points has its uv already: the same
      // arithmetic at the same point.
      if (left || j == 0) q = quad_uvs_at(slot, planes, float(x - x % 2) + 0.5f, qy);
      const lanes::UvOf<float> uv =
          top_row ? (left ? q.corner : q.right)
                  : (left ? q.below : lanes::uv_at(planes, 1 + slot, float(x) + 0.5f, centre_y));
      at = footprint_of(q, uv);
    }
    const Color c = sample_map(map, at).texel.color;
    for (std::size_t k = 0; k < 3; ++k) texel[k][j] = c[k];
  }
}

MapSample sample_map(const TextureMap& map, const UvFootprint& at) {
  const lanes::MapSampleOf<float> m = lanes::sample_map_at(
      map, lanes::FootprintOf<float>{uv_of(at.uv), uv_of(at.d_dx), uv_of(at.d_dy)});
  MapSample out;
  out.st = {m.s, m.t};
  out.lod = m.lod;
  out.texel = map.reads_alpha ? Texel{{m.texel.c[3], m.texel.c[3], m.texel.c[3]}, m.texel.c[3]}
                              : Texel{{m.texel.c[0], m.texel.c[1], m.texel.c[2]}, m.texel.c[3]};
  return out;
}

PerMapSlot<bool> sampled_maps(const DrawContext& frame, const SurfaceMaterial& material) {
  PerMapSlot<bool> has;
  if (frame.samples_maps)
    for (MapSlot slot : kMapSlots) has[slot] = bool(material.maps[slot]);
  return has;
}

MapSample FootprintsAt::sample(const TextureMap& map) {
  std::optional<UvFootprint>& at = of_set_[map.uv_set == 1 ? 1 : 0];
  if (!at) at = uv_footprint(frame_, planes_, x_, y_, map.uv_set);
  return sample_map(map, *at);
}

MapSamples map_samples(const DrawContext& frame, const SurfaceMaterial& material,
                       const float* planes, float x, float y) {
  MapSamples out;
  if (!frame.samples_maps || !material.maps.any()) return out;
  FootprintsAt at(frame, planes, x, y);
  for (MapSlot slot : kMapSlots)
    if (const TextureMap& map = material.maps[slot]) out[slot] = at.sample(map);
  return out;
}

PixelMapSamples pixel_map_samples(const DrawContext& frame, const SurfaceMaterial& material,
                                  const float* planes, float x, float y) {
  PixelMapSamples out;
  if (!frame.pixel_maps || !material.maps.pixel.any()) return out;
  FootprintsAt at(frame, planes, x, y);
  for (PixelMap m : kPixelMaps)
    if (const TextureMap& map = material.maps.pixel[m]) out[m] = at.sample(map);
  return out;
}

PixelTexels texels_of(const PixelMapSamples& samples) {
  return texels_of_samples<PixelTexels>(samples, kPixelMaps);
}

std::optional<MapSample> normal_map_sample(const DrawContext& frame,
                                           const SurfaceMaterial& material, const float* planes,
                                           float x, float y) {
  if (frame.planes.tangent < 0 || !material.maps.normal) return std::nullopt;
  return FootprintsAt(frame, planes, x, y).sample(material.maps.normal);
}

float surface_alpha(const DrawContext& frame, const SurfaceMaterial& material, const float* planes,
                    float x, float y) {
  float a = material.alpha.alpha;
  // The vertex colours' alpha, where the material takes them (vertex_colors.hpp's rule).
  if (frame.planes.vertex_alpha >= 0 && takes_vertex_colors(material, frame.input.mesh)) {
    const float dx = lanes::offset_from_origin(x, planes[0]);
    const float dy = lanes::offset_from_origin(y, planes[1]);
    const float w = 1.0f / lanes::plane_at(planes, 0, dx, dy);  // as fragment_at's attributes
    a *= lanes::plane_at(planes, 1 + frame.planes.vertex_alpha, dx, dy) * w;
  }
  const TextureMap& diffuse = material.maps.diffuse;
  const TextureMap& opacity = material.maps.opacity;
  const bool diffuse_alpha = frame.samples_maps && diffuse && diffuse.texture->has_alpha();
  if (!diffuse_alpha && !opacity) return a;
  FootprintsAt at(frame, planes, x, y);
  if (diffuse_alpha) a *= at.sample(diffuse).texel.alpha;
  if (opacity) {
    const Texel t = at.sample(opacity).texel;
    a *= opacity.texture->has_alpha() ? t.alpha : t.color.r;
  }
  return a;
}

MapTexels texels_of(const MapSamples& samples) {
  return texels_of_samples<MapTexels>(samples, kMapSlots);
}

}  // namespace phong::raster

namespace phong {

Vec3 mapped_normal(const Vec3& n, const Vec3& tangent, const Vec3& bitangent, const Color& texel,
                   float strength) {
  const Vec3 t = normalize_or_zero(tangent), b = normalize_or_zero(bitangent);
  const float x = (2 * texel.r - 1) * strength, y = (2 * texel.g - 1) * strength,
              z = 2 * texel.b - 1;
  const Vec3 mapped = normalize_or_zero(x * t + y * b + z * n);
  return length(mapped) > 0 ? mapped : n;
}

std::optional<MapSlot> texel_before_lighting(MapSlot reflectance, const PerMapSlot<bool>& has,
                                             TextureRule rule) {
  if (has[reflectance] && (reflectance != MapSlot::diffuse || rule == TextureRule::reflectance))
    return reflectance;
  if (reflectance == MapSlot::ambient && has.diffuse && rule == TextureRule::reflectance)
    return MapSlot::diffuse;
  return std::nullopt;
}

namespace {

PerMapSlot<bool> slots_of(const MapTexels& texels) {
  PerMapSlot<bool> has;
  for (MapSlot slot : kMapSlots) has[slot] = texels[slot].has_value();
  return has;
}

}  // namespace

Material material_before_lighting(Material m, const MapTexels& texels, TextureRule rule) {
  const PerMapSlot<bool> has = slots_of(texels);
  for (MapSlot slot : kMapSlots)
    if (const auto from = texel_before_lighting(slot, has, rule))
      reflectance_of(m, slot) = reflectance_of(m, slot) * *texels[*from];
  return m;
}

Material material_at_pixel(Material m, const SurfaceMaterial& s, const MapTexels& texels,
                           const PixelTexels& pixel, TextureRule rule) {
  if (pixel.scales_pbr_factors() && s.pbr) {
    PbrMaterial pbr = *s.pbr;
    if (rule == TextureRule::reflectance && texels.diffuse)
      pbr.base_color = pbr.base_color * *texels.diffuse;
    if (pixel.metallic_roughness) {
      pbr.metallic *= pixel.metallic_roughness->b;
      pbr.roughness *= pixel.metallic_roughness->g;
    }
    if (pixel.specular) pbr.specular_factor *= pixel.specular->r;  // the alpha (reads_alpha)
    if (pixel.specular_color) pbr.specular_color = pbr.specular_color * *pixel.specular_color;
    const Material mapped = phong_material_from_pbr(pbr);
    m.ambient = mapped.ambient;
    m.diffuse = mapped.diffuse;
    m.specular = mapped.specular;
    m.shininess = mapped.shininess;
    if (texels.emissive) m.emissive = m.emissive * *texels.emissive;
  } else {
    m = material_before_lighting(m, texels, rule);
  }
  if (pixel.shininess) m.shininess *= pixel.shininess->r;
  if (pixel.occlusion)
    m.ambient = m.ambient * (1 + s.maps.pixel.occlusion_strength * (pixel.occlusion->r - 1));
  return m;
}

bool splits_textured_color(const LightingOptions& o, const MapTexels& texels) {
  const bool scales_terms = texels.ambient || texels.specular || texels.emissive;
  return scales_terms ||
         !(o.texturing == TextureRule::modulate && o.specular_color == SpecularColor::single);
}

Color textured_color(const Color& lit, const LightingTerms* terms, const MapTexels& texels,
                     const LightingOptions& o) {
  const Color diffuse_texel = texels.diffuse.value_or(Color{1, 1, 1});
  if (!splits_textured_color(o, texels)) return raster::modulated_color(lit, diffuse_texel, o);
  LightingTerms t = *terms;
  if (texels.ambient) t.ambient = t.ambient * *texels.ambient;
  if (texels.specular) t.specular = t.specular * *texels.specular;
  if (texels.emissive) t.emissive = t.emissive * *texels.emissive;
  Color multiplied, added;
  if (o.texturing == TextureRule::reflectance) {
    const bool ambient_by_diffuse =
        texel_before_lighting(MapSlot::ambient, slots_of(texels), o.texturing) == MapSlot::diffuse;
    multiplied = finish_color(ambient_by_diffuse ? t.ambient + t.diffuse : t.diffuse, o);
    added = finish_color(
        ambient_by_diffuse ? t.emissive + t.specular : t.emissive + t.ambient + t.specular, o);
  } else if (o.specular_color == SpecularColor::separate) {
    multiplied = finish_color(t.emissive + t.ambient + t.diffuse, o);
    added = finish_color(t.specular, o);
  } else {
    multiplied = finish_color(t.emissive + t.ambient + t.diffuse + t.specular, o);
  }
  return finish_color(multiplied * diffuse_texel + added, o);
}

}  // namespace phong
