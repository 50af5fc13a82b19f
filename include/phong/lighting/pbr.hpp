// glTF 2.0's physically based materials as the Phong model's (docs/lighting.md, "glTF
// materials"): the one mapping the glTF loader applies to every material it reads, and the
// renderer at each pixel of a metallic-roughness map (PixelMaps); public so that the
// documentation's contact sheet and the tests call the same function. Colours are linear.
#pragma once

#include "phong/math/vec.hpp"

namespace phong {

struct Material;

// A glTF material's factors (pbrMetallicRoughness, emissive, KHR_materials_emissive_strength,
// KHR_materials_specular), with the spec's defaults.
struct PbrMaterial {
  Color base_color{1, 1, 1};
  float metallic = 1, roughness = 1;
  Color emissive{0, 0, 0};
  float emissive_strength = 1;
  // KHR_materials_specular: the dielectric reflectance at normal incidence is
  // min(0.04 specular_color, 1) specular_factor.
  Color specular_color{1, 1, 1};
  float specular_factor = 1;
};

// The Blinn-Phong exponent of a roughness: with alpha = roughness^2, n = 2 / alpha^2 - 2 (the
// exponent whose lobe has the Beckmann distribution's width), within [kMinPbrShininess,
// kMaxPbrShininess]. At most 4096: a roughness of 0 would be infinite. At least 8: the
// equation's specular term has no l.n factor, so a wide lobe ends in a hard edge where l.n
// reaches 0 (n = 0 at roughness 1 lit the whole lit side with F0, a disc with a sharp rim on
// docs/images/gltf-pbr-grid.png); (h.n)^8 is down to 6% of its peak there.
inline constexpr float kMaxPbrShininess = 4096;
inline constexpr float kMinPbrShininess = 8;
float shininess_from_roughness(float roughness);

// rho_d = rho_a = base colour (1 - metallic); rho_s = F0 (n + 8) / 8 with
// F0 = mix(dielectric F0, base colour, metallic): the normalised Blinn-Phong lobe's peak, in the
// Phong model's units, where a light's intensity already stands for pi times its irradiance;
// I_e = emissive x strength; f = shininess_from_roughness(roughness).
Material phong_material_from_pbr(const PbrMaterial& pbr);

}  // namespace phong
