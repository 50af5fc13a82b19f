#include "json_values.hpp"
#include "phong/report/report.hpp"

namespace phong::report {

namespace {

std::string source_of(const ObjectSpec& object) {
  if (auto* file = std::get_if<MeshFileSpec>(&object.source)) return file->path.string();
  if (auto* data = std::get_if<MeshDataSpec>(&object.source)) return data->label;
  return std::string("primitive ") + name_of(std::get<PrimitiveSpec>(object.source).kind);
}

}  // namespace

PixelExplanation explain_pixel(const PreparedScene& frame, int x, int y) {
  PixelExplanation e;
  e.x = x;
  e.y = y;
  e.probe = probe_pixel(frame.input(), x, y);
  if (!e.probe.covered) return e;
  const World& world = frame.world;
  e.object = world.object_of_triangle(e.probe.triangle);
  e.object_source = source_of(frame.scene.objects[e.object]);
  e.triangle_in_object = e.probe.triangle - world.object_first_triangle[e.object];
  const auto& materials = world.mesh.triangle_materials;
  e.material_name = world.material_names[materials.empty() ? 0 : materials[e.probe.triangle]];
  // Per-pixel lighting at the interpolated surface: the Phong result, and under Gouraud the
  // reference its interpolation approximates.
  e.lighting = explain_lighting(surface_point_of(e.probe), eye_of(frame.camera),
                                e.probe.material.material, frame.scene.lights, frame.lighting);
  switch (frame.settings.shading) {
    case ShadingMode::phong: e.drawn = e.lighting.color; break;
    case ShadingMode::gouraud: e.drawn = e.probe.gouraud; break;
    case ShadingMode::flat: e.drawn = e.probe.flat; break;
  }
  // Under the reflectance rule the probe's material has the texel in it already; under
  // GL_MODULATE the texel meets the lit colour, as the renderer's Phong pixels have it.
  if (e.probe.maps.diffuse && frame.lighting.texturing == TextureRule::modulate &&
      frame.settings.shading == ShadingMode::phong) {
    const LightingTerms terms = terms_of(e.lighting);
    e.drawn =
        textured_color(e.lighting.color, &terms, e.probe.maps.diffuse->texel.color, frame.lighting);
  }
  return e;
}

LightingTerms terms_of(const LightingBreakdown& b) {
  LightingTerms t{b.emissive, b.global_ambient, {}, {}};
  for (const LightContribution& c : b.lights) {
    t.ambient += c.ambient;
    t.diffuse += c.diffuse;
    t.specular += c.specular;
  }
  return t;
}

std::string map_rule_text(MapSlot slot, const LightingOptions& o) {
  switch (slot) {
    case MapSlot::diffuse: return texture_rule_text(o);
    case MapSlot::ambient: return "the texel scales rho_a before lighting";
    case MapSlot::specular: return "the texel scales rho_s before lighting";
    case MapSlot::emissive: return "the texel scales I_e before lighting";
  }
  return {};
}

std::string pixel_map_rule_text(PixelMap map) {
  switch (map) {
    case PixelMap::shininess: return "f is the material's times the texel's red, before lighting";
    case PixelMap::metallic_roughness:
      return "metallic = metallicFactor x blue, roughness = roughnessFactor x green: rho_a, rho_d, "
             "rho_s and f are the glTF mapping's of them at this pixel, before lighting";
    case PixelMap::specular:
      return "the specular factor times the texel's alpha: F0 and rho_s of the glTF mapping at "
             "this pixel, before lighting";
    case PixelMap::specular_color:
      return "the specular colour times the texel: F0 and rho_s of the glTF mapping at this "
             "pixel, before lighting";
    case PixelMap::occlusion: return "rho_a times 1 + strength (red - 1), before lighting";
  }
  return {};
}

std::string texture_rule_text(const LightingOptions& o) {
  if (o.texturing == TextureRule::reflectance)
    return "reflectance: the texel T scales rho_d, and rho_a without an ambient map, before "
           "lighting";
  if (o.specular_color == SpecularColor::separate)
    return "modulate: the lit colour without its specular term times T, the specular term added "
           "after (GL_SEPARATE_SPECULAR_COLOR)";
  return "modulate: the lit colour times T (GL_MODULATE)";
}

std::string alpha_rule_text(const SurfaceAlpha& a) {
  switch (a.mode) {
    case AlphaMode::opaque: return "opaque: alpha is not used";
    case AlphaMode::mask:
      return "mask: the surface is drawn where alpha >= " + format_number(a.cutoff) +
             " and cut out elsewhere";
    case AlphaMode::blend:
      return "blend: drawn over what is behind it with weight alpha, after the opaque surfaces";
  }
  return {};
}

std::string explain_json(const PreparedScene& frame, const PixelExplanation& e, int indent) {
  const ShadingMode shading = frame.settings.shading;
  Json j{{"pixel", {e.x, e.y}}, {"covered", e.probe.covered}, {"shading", name_of(shading)}};
  // The pixel's colour has these blended surfaces over the one explained (or the background).
  if (e.probe.blended_in_front > 0) j["blended_in_front"] = e.probe.blended_in_front;
  if (!e.probe.covered) return text_of(j, indent);
  if (e.probe.material.alpha.mode != AlphaMode::opaque)
    j["alpha"] = {{"value", tidy_number(e.probe.alpha)},
                  {"mode", name_of(e.probe.material.alpha.mode)},
                  {"applied", alpha_rule_text(e.probe.material.alpha)}};
  const PixelProbe& probe = e.probe;
  j["object"] = e.object;
  j["object_source"] = e.object_source;
  j["triangle"] = probe.triangle;
  j["triangle_in_object"] = e.triangle_in_object;
  j["material"] = e.material_name;
  j["barycentric"] =
      json_of(std::vector<double>(probe.barycentric.begin(), probe.barycentric.end()));
  j["position"] = json_of(probe.position);
  j["normal"] = json_of(probe.normal);
  j["facing"] = probe.facing == Facing::front ? "front" : "back";
  j["depth"] = tidy_number(probe.depth);
  j["pixel_color"] = json_of(e.drawn);
  if (!frame.world.mesh.uvs.empty()) j["uv"] = json_of(probe.uv);
  for (MapSlot slot : kMapSlots)
    if (const auto& map = probe.maps[slot])
      j[std::string(map_slot_name(slot)) + "_map"] = {
          {"image", map->source},
          {"st", json_of(map->st)},
          {"lod", tidy_number(map->lod)},
          {"texel", json_of(map->texel.color)},
          {"alpha", tidy_number(map->texel.alpha)},
          {"rule", name_of(frame.lighting.texturing)},
          {"applied", map_rule_text(slot, frame.lighting)}};
  for (PixelMap m : kPixelMaps)
    if (const auto& map = probe.pixel_maps[m])
      j[std::string(pixel_map_name(m)) + "_map"] = {{"image", map->source},
                                                    {"st", json_of(map->st)},
                                                    {"lod", tidy_number(map->lod)},
                                                    {"texel", json_of(map->texel.color)},
                                                    {"applied", pixel_map_rule_text(m)}};
  if (const auto& map = probe.normal_map)
    j["normal_map"] = {{"image", map->source},
                       {"st", json_of(map->st)},
                       {"lod", tidy_number(map->lod)},
                       {"texel", json_of(map->texel.color)},
                       {"applied", "the normal n is the texel's (2 T - 1) in the tangent frame"}};
  if (shading == ShadingMode::gouraud) {
    Json vertex_colors = Json::array();
    for (const Color& c : probe.vertex_colors) vertex_colors.push_back(json_of(c));
    j["gouraud"] = {{"vertex_colors", vertex_colors},
                    {"interpolated", json_of(probe.gouraud)},
                    {"per_pixel", json_of(e.lighting.color)},
                    {"error", json_of(probe.gouraud - e.lighting.color)}};
  }
  j["lighting"] = breakdown_value(e.lighting, frame.scene.lights, frame.lighting);
  return text_of(j, indent);
}

}  // namespace phong::report
