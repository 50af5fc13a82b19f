// glTF 2.0 materials (section 3.9), textures and samplers (3.8), and KHR_lights_punctual, in
// the Phong model's terms: the mapping is phong_material_from_pbr's, written down in
// docs/lighting.md.
#include "gltf_material.hpp"

#include "phong/lighting/pbr.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phong {

namespace gltf_detail {

namespace {

using json_detail::child_pointer;

Color color_of(const std::vector<double>& v) { return {float(v[0]), float(v[1]), float(v[2])}; }

// The spec's factor ranges, checked rather than clamped (a value outside is a broken file).
double factor_of(const Document& doc, const Json& object, const std::string& pointer,
                 std::string_view key, double fallback, double max = 1) {
  const double x = number_of(doc, object, pointer, key, fallback);
  if (!(x >= 0 && x <= max))
    doc.fail(child_pointer(pointer, key), json_detail::format_number(x) + " is outside [0, " +
                                              json_detail::format_number(max) + "]");
  return x;
}

std::vector<double> factors_of(const Document& doc, const Json& object, const std::string& pointer,
                               std::string_view key, std::vector<double> fallback, double max = 1) {
  std::vector<double> v = numbers_of(doc, object, pointer, key, fallback.size(), fallback);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] >= 0 && v[i] <= max))
      doc.fail(child_pointer(child_pointer(pointer, key), i),
               json_detail::format_number(v[i]) + " is outside [0, " +
                   json_detail::format_number(max) + "]");
  return v;
}

constexpr double kUnbounded = 3.4e38;

// Section 3.8.3 (the GL enums).
TextureWrap wrap_of(const Document& doc, const Json& sampler, const std::string& pointer,
                    std::string_view key) {
  switch (unsigned_of(doc, sampler, pointer, key, 10497)) {
    case 33071: return TextureWrap::clamp_to_edge;
    case 33648: return TextureWrap::mirrored_repeat;
    case 10497: return TextureWrap::repeat;
    default: doc.fail(child_pointer(pointer, key), "is not a glTF wrap mode");
  }
}

// phong's three filters: a mipmapped minification filter (or none given, where viewers
// mipmap) is trilinear; LINEAR bilinear; NEAREST nearest.
TextureFilter filter_of(const Document& doc, const Json& sampler, const std::string& pointer) {
  switch (unsigned_of(doc, sampler, pointer, "minFilter", 9987)) {
    case 9728: return TextureFilter::nearest;
    case 9729: return TextureFilter::bilinear;
    case 9984:
    case 9985:
    case 9986:
    case 9987: return TextureFilter::trilinear;
    default: doc.fail(child_pointer(pointer, "minFilter"), "is not a glTF filter");
  }
}

}  // namespace

std::optional<TextureMapRef> MaterialMapper::read_texture(const Json& info,
                                                          const std::string& pointer,
                                                          ColorEncoding encoding) {
  if (info.is_null()) return std::nullopt;
  if (!info.is_object()) doc_.fail(pointer, "expected a textureInfo object");
  const std::size_t texture =
      index_of(doc_, "textures", member(info, "index"), child_pointer(pointer, "index"));
  const std::string tp = child_pointer("/textures", texture);
  const Json& t = doc_.root["textures"][texture];
  std::uint64_t tex_coord = unsigned_of(doc_, info, pointer, "texCoord", 0);
  const Json& transform = member(member(info, "extensions"), "KHR_texture_transform");
  const std::string xp =
      child_pointer(child_pointer(pointer, "extensions"), "KHR_texture_transform");
  if (!transform.is_null() && transform.contains("texCoord"))
    tex_coord = unsigned_of(doc_, transform, xp, "texCoord", 0);
  if (tex_coord > 1) {
    doc_.warn(pointer, "a map on TEXCOORD_" + std::to_string(tex_coord) +
                           " is not drawn (phong draws maps on TEXCOORD_0 and TEXCOORD_1)");
    return std::nullopt;
  }
  if (!t.contains("source")) {
    doc_.warn(tp, "a texture without a source (PNG or JPEG image) is not drawn");
    return std::nullopt;
  }
  const std::size_t image = index_of(doc_, "images", t["source"], child_pointer(tp, "source"));
  const std::string ip = child_pointer("/images", image);
  const Json& img = doc_.root["images"][image];

  TextureMapRef ref;
  ref.where = doc_.name + " " + pointer;
  ref.encoding = encoding;
  ref.uv_set = int(tex_coord);
  if (t.contains("sampler")) {
    const std::size_t sampler =
        index_of(doc_, "samplers", t["sampler"], child_pointer(tp, "sampler"));
    const std::string sp = child_pointer("/samplers", sampler);
    const Json& s = doc_.root["samplers"][sampler];
    ref.sampler.wrap_s = wrap_of(doc_, s, sp, "wrapS");
    ref.sampler.wrap_t = wrap_of(doc_, s, sp, "wrapT");
    ref.sampler.filter = filter_of(doc_, s, sp);
  }
  if (!transform.is_null()) {
    if (!transform.is_object()) doc_.fail(xp, "expected an object");
    const std::vector<double> o = numbers_of(doc_, transform, xp, "offset", 2, {0, 0});
    const std::vector<double> k = numbers_of(doc_, transform, xp, "scale", 2, {1, 1});
    const double r = number_of(doc_, transform, xp, "rotation", 0);
    // uv' = T R S uv with R turning (1, 0) towards (cos r, -sin r): u' = o_u + cos k_u u +
    // sin k_v v, v' = o_v - sin k_u u + cos k_v v. That is the direction the extension's test
    // model (TextureTransformTest's arrows) and three.js take; the README's matrix turns the
    // other way. glTF's v runs down the picture and phong's t up: put v = 1 - t in and take
    // t' = 1 - v'.
    const double c = std::cos(r), s = std::sin(r);
    ref.scale = {float(c * k[0]), float(c * k[1])};
    ref.cross = {float(-s * k[1]), float(s * k[0])};
    ref.offset = {float(o[0] + s * k[1]), float(1 - o[1] - c * k[1])};
  }
  if (std::optional<std::string> uri = string_of(doc_, img, ip, "uri")) {
    const std::string up = child_pointer(ip, "uri");
    if (is_data_uri(*uri)) {
      ref.image = doc_.name + "#" + ip;
      ref.embedded =
          std::make_shared<const std::vector<std::uint8_t>>(read_uri(doc_, *uri, up, limits_));
    } else {
      ref.image = path_of_uri(doc_, *uri, up);
    }
  } else if (img.contains("bufferView")) {
    const std::size_t view =
        index_of(doc_, "bufferViews", img["bufferView"], child_pointer(ip, "bufferView"));
    std::span<const std::uint8_t> bytes = buffer_view_bytes(doc_, view);
    ref.image = doc_.name + "#" + ip;
    ref.embedded = std::make_shared<const std::vector<std::uint8_t>>(bytes.begin(), bytes.end());
  } else {
    doc_.fail(ip, "has neither a uri nor a bufferView");
  }
  return ref;
}

MeshMaterial MaterialMapper::read_material(std::size_t index) {
  const std::string mp = child_pointer("/materials", index);
  const Json& m = doc_.root["materials"][index];
  MeshMaterial out;
  out.name = name_of(m, "material " + std::to_string(index));
  PbrMaterial pbr;
  const std::string pp = child_pointer(mp, "pbrMetallicRoughness");
  const Json& p = member(m, "pbrMetallicRoughness");
  const Json& extensions = member(m, "extensions");
  const std::string ep = child_pointer(mp, "extensions");
  if (!p.is_null()) {
    if (!p.is_object()) doc_.fail(pp, "expected an object");
    const std::vector<double> base = factors_of(doc_, p, pp, "baseColorFactor", {1, 1, 1, 1});
    pbr.base_color = color_of(base);
    out.alpha.alpha = float(base[3]);
    pbr.metallic = float(factor_of(doc_, p, pp, "metallicFactor", 1));
    pbr.roughness = float(factor_of(doc_, p, pp, "roughnessFactor", 1));
    out.maps.diffuse = read_texture(member(p, "baseColorTexture"),
                                    child_pointer(pp, "baseColorTexture"), ColorEncoding::srgb);
    // Metallic in blue, roughness in green, linear (section 3.9.2).
    out.pixel_maps.metallic_roughness =
        read_texture(member(p, "metallicRoughnessTexture"),
                     child_pointer(pp, "metallicRoughnessTexture"), ColorEncoding::linear);
  }
  pbr.emissive = color_of(factors_of(doc_, m, mp, "emissiveFactor", {0, 0, 0}));
  const Json& strength = member(extensions, "KHR_materials_emissive_strength");
  if (strength.is_object())
    pbr.emissive_strength =
        float(factor_of(doc_, strength, child_pointer(ep, "KHR_materials_emissive_strength"),
                        "emissiveStrength", 1, kUnbounded));
  const Json& specular = member(extensions, "KHR_materials_specular");
  if (specular.is_object()) {
    const std::string sp = child_pointer(ep, "KHR_materials_specular");
    pbr.specular_factor = float(factor_of(doc_, specular, sp, "specularFactor", 1));
    pbr.specular_color =
        color_of(factors_of(doc_, specular, sp, "specularColorFactor", {1, 1, 1}, kUnbounded));
    // The factor in the texture's alpha, linear; the colour sRGB-encoded (the extension's spec).
    out.pixel_maps.specular =
        read_texture(member(specular, "specularTexture"), child_pointer(sp, "specularTexture"),
                     ColorEncoding::linear);
    if (out.pixel_maps.specular) out.pixel_maps.specular->reads_alpha = true;
    out.pixel_maps.specular_color =
        read_texture(member(specular, "specularColorTexture"),
                     child_pointer(sp, "specularColorTexture"), ColorEncoding::srgb);
  }
  out.material = phong_material_from_pbr(pbr);
  // With a metallic-roughness or specular map the mapping is taken at each pixel, the base
  // texture in it (material_at_pixel). Without one, a full metal's F0 is its base colour,
  // texture included: the base texture scales rho_s (rho_d is 0). Partly metallic
  // F0 = mix(0.04, base, metallic) is no product of a texel and a constant, so there the texture
  // scales rho_d alone.
  if (out.pixel_maps.scales_pbr_factors())
    out.pbr = pbr;
  else if (pbr.metallic == 1 && out.maps.diffuse)
    out.maps.specular = out.maps.diffuse;
  out.maps.emissive = read_texture(member(m, "emissiveTexture"),
                                   child_pointer(mp, "emissiveTexture"), ColorEncoding::srgb);
  if (const Json& normal = member(m, "normalTexture"); !normal.is_null()) {
    out.normal_map =
        read_texture(normal, child_pointer(mp, "normalTexture"), ColorEncoding::linear);
    if (out.normal_map)
      out.normal_map->strength =
          float(number_of(doc_, normal, child_pointer(mp, "normalTexture"), "scale", 1));
  }
  if (const Json& occlusion = member(m, "occlusionTexture"); !occlusion.is_null()) {
    // Occlusion in red, linear; rho_a x (1 + strength (red - 1)) (section 3.9.4).
    const std::string op = child_pointer(mp, "occlusionTexture");
    out.pixel_maps.occlusion = read_texture(occlusion, op, ColorEncoding::linear);
    if (out.pixel_maps.occlusion)
      out.pixel_maps.occlusion->strength = float(factor_of(doc_, occlusion, op, "strength", 1));
  }
  if (member(extensions, "KHR_materials_unlit").is_object()) {
    // Unlit: the base colour is the colour, whatever the lights (as emission).
    out.material = Material{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, pbr.base_color, 0};
    out.maps.emissive = out.maps.diffuse;
    out.maps.diffuse = out.maps.specular = std::nullopt;
    out.normal_map = std::nullopt;
    out.pixel_maps = {};
    out.pbr = std::nullopt;
  }
  const std::optional<std::string> alpha = string_of(doc_, m, mp, "alphaMode");
  if (alpha) {
    if (*alpha == "MASK")
      out.alpha.mode = AlphaMode::mask;
    else if (*alpha == "BLEND")
      out.alpha.mode = AlphaMode::blend;
    else if (*alpha != "OPAQUE")
      doc_.fail(child_pointer(mp, "alphaMode"), "\"" + *alpha + "\" is not OPAQUE, MASK or BLEND");
  }
  out.alpha.cutoff = float(factor_of(doc_, m, mp, "alphaCutoff", 0.5, kUnbounded));
  if (m.contains("doubleSided")) {
    if (!m["doubleSided"].is_boolean())
      doc_.fail(child_pointer(mp, "doubleSided"), "expected true or false");
    if (m["doubleSided"].get<bool>()) out.sides = Sides::two;
  }
  return out;
}

std::uint32_t MaterialMapper::slot_of(std::optional<std::size_t> material,
                                      std::vector<MeshMaterial>& materials) {
  if (!material) {
    if (!default_slot_) {
      default_slot_ = std::uint32_t(materials.size());
      MeshMaterial m;
      m.name = "model";
      materials.push_back(std::move(m));
    }
    return *default_slot_;
  }
  if (slots_.empty()) slots_.resize(count_of(doc_, "materials"));
  if (!slots_[*material]) {
    slots_[*material] = std::uint32_t(materials.size());
    materials.push_back(read_material(*material));
  }
  return *slots_[*material];
}

ModelLight read_punctual_light(const Document& doc, const Json& l, const std::string& pointer) {
  ModelLight out;
  out.pointer = pointer;
  out.name = name_of(l, "");
  const std::optional<std::string> type = string_of(doc, l, pointer, "type");
  Light& light = out.light;
  if (type == "directional")
    light.type = LightType::directional;
  else if (type == "point")
    light.type = LightType::point;
  else if (type == "spot")
    light.type = LightType::spot;
  else
    doc.fail(child_pointer(pointer, "type"), "expected \"directional\", \"point\" or \"spot\"");
  const Color color = color_of(numbers_of(doc, l, pointer, "color", 3, {1, 1, 1}));
  if (color.r < 0 || color.g < 0 || color.b < 0)
    doc.fail(child_pointer(pointer, "color"), "a colour channel is negative");
  const double intensity = number_of(doc, l, pointer, "intensity", 1);
  if (intensity < 0) doc.fail(child_pointer(pointer, "intensity"), "is negative");
  // candela (point, spot) or lux (directional) over pi: the radiance a white Lambertian
  // surface reflects at 1 m (or under the sun), which the equation's rho_d (n.l) I_d is.
  light.diffuse = color * float(intensity / std::numbers::pi);
  light.specular = light.diffuse;
  light.ambient = {0, 0, 0};
  if (light.type != LightType::directional) {
    light.attenuation = {0, 0, 1};
    if (l.contains("range")) {
      const double range = number_of(doc, l, pointer, "range", 0);
      if (!(range > 0)) doc.fail(child_pointer(pointer, "range"), "must be more than 0");
      light.attenuation.range = float(range);
    }
  }
  if (light.type == LightType::spot) {
    const std::string sp = child_pointer(pointer, "spot");
    const Json& spot = member(l, "spot");
    if (!spot.is_null() && !spot.is_object()) doc.fail(sp, "expected an object");
    const Json& s = spot.is_null() ? Json::object() : spot;
    const double inner = number_of(doc, s, sp, "innerConeAngle", 0);
    const double outer = number_of(doc, s, sp, "outerConeAngle", std::numbers::pi / 4);
    if (!(outer > 0 && outer <= std::numbers::pi / 2))
      doc.fail(child_pointer(sp, "outerConeAngle"), "must be in (0, pi/2]");
    if (!(inner >= 0 && inner < outer))
      doc.fail(child_pointer(sp, "innerConeAngle"), "must be in [0, outerConeAngle)");
    light.cos_cutoff = float(std::cos(outer));
    light.cos_inner = float(std::cos(inner));
    light.spot_falloff = SpotFalloff::blend;
  }
  return out;
}

}  // namespace gltf_detail

}  // namespace phong
