// The glTF metallic-roughness mapping to the Phong model (pbr.hpp; docs/lighting.md).
#include "phong/lighting/pbr.hpp"

#include "phong/lighting/light.hpp"

#include <algorithm>

namespace phong {

float shininess_from_roughness(float roughness) {
  const float alpha = roughness * roughness;
  const float alpha_squared = alpha * alpha;
  if (!(alpha_squared > 2 / (kMaxPbrShininess + 2))) return kMaxPbrShininess;
  return std::max(2 / alpha_squared - 2, kMinPbrShininess);
}

Material phong_material_from_pbr(const PbrMaterial& pbr) {
  const float metallic = std::clamp(pbr.metallic, 0.0f, 1.0f);
  const float roughness = std::clamp(pbr.roughness, 0.0f, 1.0f);
  const Color dielectric = Color{std::min(0.04f * pbr.specular_color.r, 1.0f),
                                 std::min(0.04f * pbr.specular_color.g, 1.0f),
                                 std::min(0.04f * pbr.specular_color.b, 1.0f)} *
                           pbr.specular_factor;
  const Color f0 = dielectric * (1 - metallic) + pbr.base_color * metallic;
  Material m;
  m.diffuse = pbr.base_color * (1 - metallic);
  m.ambient = m.diffuse;
  m.shininess = shininess_from_roughness(roughness);
  m.specular = f0 * ((m.shininess + 8) / 8);
  m.emissive = pbr.emissive * pbr.emissive_strength;
  return m;
}

}  // namespace phong
