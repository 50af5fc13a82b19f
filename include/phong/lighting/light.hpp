// Lights, materials and the lighting rules, as plain structs (SPEC section 2).
// World space throughout. Light::direction is unit and points the way the light travels
// (a directional light's rays, a spotlight's axis s); angles are stored as cosines.
#pragma once

#include "phong/lighting/pbr.hpp"
#include "phong/math/vec.hpp"
#include "phong/texture/texture.hpp"

#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace phong {

enum class LightType { directional, point, spot };

// S = 1 / (constant + linear d + quadratic d^2); not all three may be zero. A range > 0 ends
// the light there smoothly, as KHR_lights_punctual recommends: S is multiplied by
// clamp(1 - (d / range)^4, 0, 1), so it reaches 0 at d = range.
struct Attenuation {
  float constant = 1, linear = 0, quadratic = 0;
  float range = 0;  // 0: no end
};

// How a spot's brightness falls off inside its cone. exponent (the notes, OpenGL):
// SP = cos_phi^c. blend (KHR_lights_punctual): SP = t^2 with
// t = clamp((cos_phi - cos psi) / (cos_inner - cos psi), 0, 1): full inside the inner cone, 0 at
// the cutoff.
enum class SpotFalloff { exponent, blend };

struct Light {
  LightType type = LightType::point;
  Vec3 position{};            // point and spot lights
  Vec3 direction{0, 0, -1};   // unit; directional and spot lights
  Color ambient{0, 0, 0};     // I_a
  Color diffuse{1, 1, 1};     // I_d
  Color specular{1, 1, 1};    // I_s
  Attenuation attenuation{};  // ignored for directional lights (S = 1 at infinity)
  float cos_cutoff = -1;      // spot: cos psi; -1 is psi = 180 degrees, i.e. no cone
  float spot_exponent = 0;    // spot: c >= 0; 0 is a hard-edged cone of constant brightness
  SpotFalloff spot_falloff = SpotFalloff::exponent;
  float cos_inner = 1;  // spot, blend: cos of the inner cone's angle, > cos_cutoff
};

// OpenGL's default material (OpenGL 2.1, table 6.10); the notes give none.
struct Material {
  Color ambient{0.2f, 0.2f, 0.2f};  // rho_a
  Color diffuse{0.8f, 0.8f, 0.8f};  // rho_d
  Color specular{0, 0, 0};          // rho_s
  Color emissive{0, 0, 0};          // I_e
  float shininess = 0;              // f >= 0
};

// How a material meets per-vertex colours (OBJ "v x y z r g b", PLY red/green/blue): as
// OpenGL's GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE, the colour replaces rho_a and rho_d.
enum class VertexColors { ignored, ambient_and_diffuse };

// A picture on a material: the texture, how it is sampled, and where a vertex's uv falls on it:
// s = scale.x u + cross.x v + offset.x, t = cross.y u + scale.y v + offset.y (MTL's -s and -o;
// the cross terms are a rotation's, KHR_texture_transform's).
struct TextureMap {
  std::shared_ptr<const Texture> texture;  // null: no map
  SamplerSettings sampler;
  Vec2 scale{1, 1}, offset{0, 0};
  std::string source;  // the file, for messages and `explain`
  Vec2 cross{0, 0};
  int uv_set = 0;  // 0: the mesh's uvs; 1: its second set (glTF TEXCOORD_1)
  // The map's value is the picture's alpha, given in all three colour channels (glTF's
  // specularTexture keeps its factor in alpha).
  bool reads_alpha = false;
  explicit operator bool() const { return texture != nullptr; }
  bool rotates() const { return !(cross.x == 0 && cross.y == 0); }
};

// What a map scales, one per reflectance of the equation (docs/lighting.md). diffuse (MTL
// map_Kd, a scene file's diffuse_map): its texel T scales rho_d, and rho_a when there is no
// ambient map, as LightingOptions::texturing says. ambient, specular, emissive (map_Ka, map_Ks,
// map_Ke): their texels scale rho_a, rho_s and I_e before lighting, under every rule.
enum class MapSlot { diffuse, ambient, specular, emissive };
inline constexpr MapSlot kMapSlots[] = {MapSlot::diffuse, MapSlot::ambient, MapSlot::specular,
                                        MapSlot::emissive};
constexpr const char* map_slot_name(MapSlot s) {
  switch (s) {
    case MapSlot::diffuse: return "diffuse";
    case MapSlot::ambient: return "ambient";
    case MapSlot::specular: return "specular";
    case MapSlot::emissive: return "emissive";
  }
  return "";
}

// The reflectance of a material a map slot scales: rho_d, rho_a, rho_s or I_e.
inline const Color& reflectance_of(const Material& m, MapSlot s) {
  switch (s) {
    case MapSlot::ambient: return m.ambient;
    case MapSlot::specular: return m.specular;
    case MapSlot::emissive: return m.emissive;
    case MapSlot::diffuse: break;
  }
  return m.diffuse;
}
inline Color& reflectance_of(Material& m, MapSlot s) {
  return const_cast<Color&>(reflectance_of(std::as_const(m), s));
}

// A set of one thing per map slot (the maps, their references in a file, their probes), with
// the slot as index: each rule over the slots is written once, for every kind of set.
template <class T>
struct PerMapSlot {
  T diffuse{}, ambient{}, specular{}, emissive{};
  T& operator[](MapSlot s) { return const_cast<T&>(std::as_const(*this)[s]); }
  const T& operator[](MapSlot s) const {
    switch (s) {
      case MapSlot::ambient: return ambient;
      case MapSlot::specular: return specular;
      case MapSlot::emissive: return emissive;
      case MapSlot::diffuse: break;
    }
    return diffuse;
  }
};

// normal: a tangent-space normal map (MTL norm, bump, map_Bump; a scene file's normal_map), its
// texel the normal in the vertices' tangent frame, its tilt scaled by normal_strength; applied
// under Phong shading (docs/lighting.md).
// opacity: a scalar map of the surface's alpha (MTL map_d, a scene file's alpha_map): its texel's
// alpha where its picture has one, else its first channel.
// Maps that change the material itself at a pixel, before it is lit (material_at_pixel), drawn
// under Phong shading only, as the normal map: flat and Gouraud shading light before any pixel
// exists. shininess (MTL map_Ns, a scene's shininess_map): f times the texel's red. The glTF
// maps, each scaling one of the material's metallic-roughness factors (SurfaceMaterial::pbr),
// which phong_material_from_pbr then maps at the pixel: metallic_roughness (metallicRoughness-
// Texture: metallic times blue, roughness times green), specular (KHR_materials_specular's
// specularTexture: the specular factor times its alpha, read as TextureMap::reads_alpha) and
// specular_color (its specularColorTexture: the colour times the texel). occlusion (glTF's
// occlusionTexture, a scene's occlusion_map): rho_a times 1 + occlusion_strength (red - 1).
enum class PixelMap { shininess, metallic_roughness, specular, specular_color, occlusion };
inline constexpr PixelMap kPixelMaps[] = {PixelMap::shininess, PixelMap::metallic_roughness,
                                          PixelMap::specular, PixelMap::specular_color,
                                          PixelMap::occlusion};
constexpr const char* pixel_map_name(PixelMap m) {
  switch (m) {
    case PixelMap::shininess: return "shininess";
    case PixelMap::metallic_roughness: return "metallic_roughness";
    case PixelMap::specular: return "specular_factor";
    case PixelMap::specular_color: return "specular_color";
    case PixelMap::occlusion: return "occlusion";
  }
  return "";
}
template <class T>
struct PerPixelMap {
  T shininess{}, metallic_roughness{}, specular{}, specular_color{}, occlusion{};
  T& operator[](PixelMap m) { return const_cast<T&>(std::as_const(*this)[m]); }
  const T& operator[](PixelMap m) const {
    switch (m) {
      case PixelMap::metallic_roughness: return metallic_roughness;
      case PixelMap::specular: return specular;
      case PixelMap::specular_color: return specular_color;
      case PixelMap::occlusion: return occlusion;
      case PixelMap::shininess: break;
    }
    return shininess;
  }
  // Whether one of the maps that scale the metallic-roughness factors is there.
  bool scales_pbr_factors() const {
    return bool(metallic_roughness) || bool(specular) || bool(specular_color);
  }
};
struct PixelMaps : PerPixelMap<TextureMap> {
  float occlusion_strength = 1;
  bool any() const {
    return bool(shininess) || bool(metallic_roughness) || bool(specular) || bool(specular_color) ||
           bool(occlusion);
  }
};

struct SurfaceMaps : PerMapSlot<TextureMap> {
  TextureMap normal{};
  float normal_strength = 1;
  TextureMap opacity{};
  PixelMaps pixel{};
  bool any() const {
    return bool(diffuse) || bool(ambient) || bool(specular) || bool(emissive) || bool(normal) ||
           bool(opacity) || pixel.any();
  }
  // Whether a map is sampled on the given uv set (TextureMap::uv_set).
  bool any_on_uv_set(int set) const {
    const TextureMap* all[] = {&diffuse, &ambient, &specular, &emissive, &normal, &opacity};
    for (const TextureMap* map : all)
      if (*map && map->uv_set == set) return true;
    for (PixelMap p : kPixelMaps)
      if (pixel[p] && pixel[p].uv_set == set) return true;
    return false;
  }
  // The maps of the four reflectances: their texels meet the colour in every shading.
  bool reflectance_maps() const { return bool(diffuse) || scales_terms(); }
  // Maps other than the diffuse one: they scale terms before lighting.
  bool scales_terms() const { return bool(ambient) || bool(specular) || bool(emissive); }
};

// How a surface's alpha a is used (docs/textures.md, "Alpha"): a = alpha x the vertex colours'
// alpha (TriangleMesh::vertex_alphas) x the diffuse map's texel alpha x the opacity map's texel,
// at the fragment. opaque: ignored (glTF's OPAQUE, OpenGL
// without GL_BLEND). mask: the fragment is drawn where a >= cutoff and is not there otherwise
// (glTF's MASK, OpenGL's alpha test GL_GEQUAL). blend: drawn over what is behind it with weight a
// (glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)), after the opaque surfaces, back to front,
// without writing depth.
enum class AlphaMode { opaque, mask, blend };
struct SurfaceAlpha {
  AlphaMode mode = AlphaMode::opaque;
  float alpha = 1;  // MTL d (1 - Tr), glTF baseColorFactor's fourth value, a scene's "alpha"
  float cutoff = 0.5f;
  bool operator==(const SurfaceAlpha&) const = default;
};

struct SurfaceMaterial {
  Material material;
  VertexColors vertex_colors = VertexColors::ignored;
  SurfaceMaps maps{};
  SurfaceAlpha alpha{};
  // The metallic-roughness factors a metallic-roughness map scales at each pixel (PixelMaps);
  // material is phong_material_from_pbr of them.
  std::optional<PbrMaterial> pbr{};
};

enum class SpecularModel { blinn, phong };           // max(0,h.n)^f, or max(0,r.v)^f
enum class Fresnel { none, schlick, schlick_view };  // rho_s, or Schlick with beta from l.n or v.n
enum class SpotOnAmbient { no, yes };                // A_i = 1 (the notes) or A_i = SP_i (OpenGL)
enum class ConeEdge { inclusive, exclusive };        // -l.s >= cos psi (spec) or > (Mesa)
enum class ViewerModel { local, infinite };          // v = normalize(eye - x), or constant
enum class Sides { one, two };                       // two: back faces lit with the flipped normal
enum class ColorClamp { unit, none };                // clamp the result to [0,1], or keep it
enum class FlatSource {
  centroid,
  last_vertex
};  // flat: lit at the centroid with the face
    // normal, or OpenGL's provoking vertex

// How a texel T enters the equation (docs/lighting.md). reflectance (the notes): T is part of
// the material where the equation is evaluated, rho_a T and rho_d T. modulate (OpenGL's
// GL_MODULATE): T multiplies the lit, clamped colour.
enum class TextureRule { reflectance, modulate };
// GL_LIGHT_MODEL_COLOR_CONTROL: one colour (GL_SINGLE_COLOR), or the specular term kept apart
// and added after texturing (GL_SEPARATE_SPECULAR_COLOR).
enum class SpecularColor { single, separate };

struct LightingOptions {
  SpecularModel specular = SpecularModel::blinn;
  Fresnel fresnel = Fresnel::none;
  SpotOnAmbient spot_on_ambient = SpotOnAmbient::no;
  ConeEdge cone_edge = ConeEdge::inclusive;
  ViewerModel viewer = ViewerModel::local;
  Sides sides = Sides::one;
  ColorClamp clamp = ColorClamp::unit;
  FlatSource flat = FlatSource::centroid;
  Color global_ambient{0.2f, 0.2f, 0.2f};  // I_a_global, OpenGL's default
  TextureRule texturing = TextureRule::reflectance;
  SpecularColor specular_color = SpecularColor::single;
};

// Where the equation is evaluated (the notes' "Gouraud interpolation" and "Phong interpolation").
enum class ShadingMode {
  flat,     // once per triangle: at its centroid, with its geometric normal
  gouraud,  // at each vertex; the clamped colours are interpolated
  phong,    // at each pixel, from interpolated position, normal and material
};

// Named sets of rules; docs/lighting.md lists them side by side.
enum class Profile {
  notes,   // the lecture notes: spot not on ambient, local viewer
  opengl,  // OpenGL 2.1 section 2.14: spot on ambient, infinite viewer
  mesa,    // Mesa's implementation of OpenGL: as opengl, but a strict > at the cone edge
};

LightingOptions profile_options(Profile profile);

// cos of an angle given in degrees, exact at 0, 90 and 180 so that cone tests at those cutoffs
// are exact ties rather than rounding accidents.
float cos_deg(float degrees);
// The angle in degrees of a cosine (cos_deg's inverse, in double): how a stored cone is written
// back to a scene file.
double degrees_of_cos(float cosine);

// Checks what a single field's range cannot: returns the reason a light is unusable, if any.
// The scene loader reports these at the field's place; library users can call them directly.
std::optional<std::string> find_attenuation_problem(const Attenuation& k);
std::optional<std::string> find_light_problem(const Light& light);

}  // namespace phong
