// Texture maps in the rasterizer (texturing.hpp).
#include "texturing.hpp"

#include "planes.hpp"

#include <cmath>

namespace phong::raster {

using PHONG_SIMD_TARGET::offset_from_origin;
using PHONG_SIMD_TARGET::plane_at;

bool frame_samples_maps(const DrawInput& input) {
  for (const SurfaceMaterial& m : input.materials)
    if (m.maps.any()) return true;
  return false;
}

UvFootprint uv_footprint(const DrawContext& frame, const float* planes, float x, float y) {
  const int slot = frame.planes.uv;
  if (slot < 0) return {};
  auto uv_at = [&](float px, float py) {
    const float dx = offset_from_origin(px, planes[0]), dy = offset_from_origin(py, planes[1]);
    const float w = 1 / plane_at(planes, 0, dx, dy);
    return Vec2{plane_at(planes, 1 + slot, dx, dy) * w, plane_at(planes, 2 + slot, dx, dy) * w};
  };
  // The quad's upper-left pixel centre: pixels (2i, 2j) to (2i + 1, 2j + 1) make a quad.
  const float qx = 2 * std::floor(x / 2) + 0.5f, qy = 2 * std::floor(y / 2) + 0.5f;
  const Vec2 corner = uv_at(qx, qy), right = uv_at(qx + 1, qy), below = uv_at(qx, qy + 1);
  return {uv_at(x, y),
          {right.x - corner.x, right.y - corner.y},
          {below.x - corner.x, below.y - corner.y}};
}

MapSample sample_map(const TextureMap& map, const UvFootprint& at) {
  MapSample out;
  out.st = map.coordinates_of(at.uv);
  out.lod = level_of_detail(*map.texture, at.d_dx.x * map.scale.x, at.d_dx.y * map.scale.y,
                            at.d_dy.x * map.scale.x, at.d_dy.y * map.scale.y);
  out.texel = sample_texture(*map.texture, map.sampler, out.st.x, out.st.y, out.lod);
  return out;
}

std::optional<MapSample> diffuse_texel(const DrawContext& frame, const SurfaceMaterial& material,
                                       const float* planes, float x, float y) {
  if (!frame.samples_maps || !material.maps.diffuse) return std::nullopt;
  return sample_map(material.maps.diffuse, uv_footprint(frame, planes, x, y));
}

}  // namespace phong::raster

namespace phong {

bool splits_textured_color(const LightingOptions& o) {
  return !(o.texturing == TextureRule::modulate && o.specular_color == SpecularColor::single);
}

Color textured_color(const Color& lit, const LightingTerms* terms, const Color& texel,
                     const LightingOptions& o) {
  if (!splits_textured_color(o)) return finish_color(lit * texel, o);
  const LightingTerms& t = *terms;
  Color multiplied, added;
  if (o.texturing == TextureRule::reflectance) {
    multiplied = finish_color(t.ambient + t.diffuse, o);
    added = finish_color(t.emissive + t.specular, o);
  } else {
    multiplied = finish_color(t.emissive + t.ambient + t.diffuse, o);
    added = finish_color(t.specular, o);
  }
  return finish_color(multiplied * texel + added, o);
}

}  // namespace phong
