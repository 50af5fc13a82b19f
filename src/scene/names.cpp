#include "phong/scene/scene.hpp"

#include <array>
#include <utility>

namespace phong {

namespace {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, const char*>, N>;

constexpr NameTable<Profile, 3> kProfiles{
    {{Profile::notes, "notes"}, {Profile::opengl, "opengl"}, {Profile::mesa, "mesa"}}};
constexpr NameTable<ShadingMode, 3> kShadings{{{ShadingMode::flat, "flat"},
                                               {ShadingMode::gouraud, "gouraud"},
                                               {ShadingMode::phong, "phong"}}};
constexpr NameTable<SpecularModel, 2> kSpeculars{
    {{SpecularModel::blinn, "blinn"}, {SpecularModel::phong, "phong"}}};
constexpr NameTable<Fresnel, 3> kFresnels{{{Fresnel::none, "none"},
                                           {Fresnel::schlick, "schlick"},
                                           {Fresnel::schlick_view, "schlick-view"}}};
constexpr NameTable<ViewerModel, 2> kViewers{
    {{ViewerModel::local, "local"}, {ViewerModel::infinite, "infinite"}}};
constexpr NameTable<Projection, 2> kProjections{
    {{Projection::perspective, "perspective"}, {Projection::orthographic, "orthographic"}}};
constexpr NameTable<LightType, 3> kLightTypes{{{LightType::directional, "directional"},
                                               {LightType::point, "point"},
                                               {LightType::spot, "spot"}}};

constexpr NameTable<PrimitiveKind, 5> kPrimitives{{{PrimitiveKind::plane, "plane"},
                                                   {PrimitiveKind::cube, "cube"},
                                                   {PrimitiveKind::sphere, "sphere"},
                                                   {PrimitiveKind::torus, "torus"},
                                                   {PrimitiveKind::teapot, "teapot"}}};
constexpr NameTable<CullFaces, 3> kCulls{
    {{CullFaces::none, "none"}, {CullFaces::back, "back"}, {CullFaces::front, "front"}}};
constexpr NameTable<FlatSource, 2> kFlatSources{
    {{FlatSource::centroid, "centroid"}, {FlatSource::last_vertex, "last_vertex"}}};
constexpr NameTable<TextureRule, 2> kTextureRules{
    {{TextureRule::reflectance, "reflectance"}, {TextureRule::modulate, "modulate"}}};
constexpr NameTable<TextureWrap, 3> kTextureWraps{
    {{TextureWrap::repeat, "repeat"},
     {TextureWrap::clamp_to_edge, "clamp_to_edge"},
     {TextureWrap::mirrored_repeat, "mirrored_repeat"}}};
constexpr NameTable<TextureFilter, 3> kTextureFilters{{{TextureFilter::nearest, "nearest"},
                                                       {TextureFilter::bilinear, "bilinear"},
                                                       {TextureFilter::trilinear, "trilinear"}}};
constexpr NameTable<ColorEncoding, 2> kColorEncodings{
    {{ColorEncoding::linear, "linear"}, {ColorEncoding::srgb, "srgb"}}};
constexpr NameTable<AlphaMode, 3> kAlphaModes{
    {{AlphaMode::opaque, "opaque"}, {AlphaMode::mask, "mask"}, {AlphaMode::blend, "blend"}}};

template <class E, std::size_t N>
std::optional<E> find_by_name(const NameTable<E, N>& table, std::string_view name) {
  for (const auto& [value, text] : table)
    if (name == text) return value;
  return std::nullopt;
}

template <class E, std::size_t N>
const char* find_name(const NameTable<E, N>& table, E value) {
  for (const auto& [v, text] : table)
    if (v == value) return text;
  return "?";
}

}  // namespace

std::optional<Profile> parse_profile(std::string_view s) { return find_by_name(kProfiles, s); }
std::optional<ShadingMode> parse_shading(std::string_view s) { return find_by_name(kShadings, s); }
std::optional<SpecularModel> parse_specular(std::string_view s) {
  return find_by_name(kSpeculars, s);
}
std::optional<Fresnel> parse_fresnel(std::string_view s) { return find_by_name(kFresnels, s); }
std::optional<ViewerModel> parse_viewer(std::string_view s) { return find_by_name(kViewers, s); }
std::optional<Projection> parse_projection(std::string_view s) {
  return find_by_name(kProjections, s);
}
std::optional<LightType> parse_light_type(std::string_view s) {
  return find_by_name(kLightTypes, s);
}
std::optional<PrimitiveKind> parse_primitive(std::string_view s) {
  return find_by_name(kPrimitives, s);
}
std::optional<CullFaces> parse_cull(std::string_view s) { return find_by_name(kCulls, s); }
std::optional<FlatSource> parse_flat_source(std::string_view s) {
  return find_by_name(kFlatSources, s);
}

const char* name_of(Profile v) { return find_name(kProfiles, v); }
const char* name_of(ShadingMode v) { return find_name(kShadings, v); }
const char* name_of(SpecularModel v) { return find_name(kSpeculars, v); }
const char* name_of(Fresnel v) { return find_name(kFresnels, v); }
const char* name_of(ViewerModel v) { return find_name(kViewers, v); }
const char* name_of(Projection v) { return find_name(kProjections, v); }
const char* name_of(LightType v) { return find_name(kLightTypes, v); }
const char* name_of(PrimitiveKind v) { return find_name(kPrimitives, v); }
const char* name_of(CullFaces v) { return find_name(kCulls, v); }
const char* name_of(TextureRule v) { return find_name(kTextureRules, v); }
const char* name_of(TextureWrap v) { return find_name(kTextureWraps, v); }
const char* name_of(TextureFilter v) { return find_name(kTextureFilters, v); }
const char* name_of(ColorEncoding v) { return find_name(kColorEncodings, v); }
const char* name_of(AlphaMode v) { return find_name(kAlphaModes, v); }
std::optional<TextureRule> parse_texture_rule(std::string_view s) {
  return find_by_name(kTextureRules, s);
}
std::optional<TextureWrap> parse_texture_wrap(std::string_view s) {
  return find_by_name(kTextureWraps, s);
}
std::optional<TextureFilter> parse_texture_filter(std::string_view s) {
  return find_by_name(kTextureFilters, s);
}
std::optional<ColorEncoding> parse_color_encoding(std::string_view s) {
  return find_by_name(kColorEncodings, s);
}
std::optional<AlphaMode> parse_alpha_mode(std::string_view s) {
  return find_by_name(kAlphaModes, s);
}

LightingOptions resolve(const LightingRules& rules) {
  LightingOptions o = profile_options(rules.profile);
  if (rules.specular) o.specular = *rules.specular;
  if (rules.fresnel) o.fresnel = *rules.fresnel;
  if (rules.spot_on_ambient) o.spot_on_ambient = *rules.spot_on_ambient;
  if (rules.cone_edge) o.cone_edge = *rules.cone_edge;
  if (rules.viewer) o.viewer = *rules.viewer;
  if (rules.sides) o.sides = *rules.sides;
  if (rules.clamp) o.clamp = *rules.clamp;
  if (rules.flat) o.flat = *rules.flat;
  if (rules.global_ambient) o.global_ambient = *rules.global_ambient;
  if (rules.texturing) o.texturing = *rules.texturing;
  if (rules.specular_color) o.specular_color = *rules.specular_color;
  return o;
}

LightingRules overlay(LightingRules base, const LightingRules& over, bool profile_set) {
  if (profile_set) base.profile = over.profile;
  auto take = [](auto& into, const auto& from) {
    if (from) into = from;
  };
  take(base.specular, over.specular);
  take(base.fresnel, over.fresnel);
  take(base.spot_on_ambient, over.spot_on_ambient);
  take(base.cone_edge, over.cone_edge);
  take(base.viewer, over.viewer);
  take(base.sides, over.sides);
  take(base.clamp, over.clamp);
  take(base.flat, over.flat);
  take(base.global_ambient, over.global_ambient);
  take(base.texturing, over.texturing);
  take(base.specular_color, over.specular_color);
  return base;
}

const NamedMaterial* Scene::find_material(std::string_view name) const {
  for (const NamedMaterial& m : materials)
    if (m.name == name) return &m;
  return nullptr;
}

std::string shading_names() {
  std::string out;
  for (const auto& [mode, name] : kShadings) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace phong
