// The Phong entries of a tile through the lighting kernel (resolve.hpp).
#include "resolve.hpp"
#include "texturing.hpp"
#include "vertex_colors.hpp"

namespace phong::raster {

void texture_lit_color(const LightingOptions& o, const MapTexels& texels, Color& color,
                       ShadedTerms* terms) {
  color = textured_color(color, terms, texels, o);
  if (!terms) return;
  // The term images show each term as it entered the colour: times its texels.
  if (texels.ambient) terms->ambient = terms->ambient * *texels.ambient;
  if (texels.specular) terms->specular = terms->specular * *texels.specular;
  if (texels.emissive) terms->emissive = terms->emissive * *texels.emissive;
  if (!texels.diffuse) return;
  const Color& t = *texels.diffuse;
  const bool modulate = o.texturing == TextureRule::modulate;
  PerMapSlot<bool> has;
  for (MapSlot slot : kMapSlots) has[slot] = texels[slot].has_value();
  const bool ambient_by_diffuse =
      modulate || texel_before_lighting(MapSlot::ambient, has, o.texturing) == MapSlot::diffuse;
  if (ambient_by_diffuse) terms->ambient = terms->ambient * t;
  terms->diffuse = terms->diffuse * t;
  if (modulate) terms->emissive = terms->emissive * t;
  if (modulate && o.specular_color == SpecularColor::single) terms->specular = terms->specular * t;
}

namespace {

// A textured Phong run: each entry's reflectances that texels scale before lighting
// (texel_before_lighting), the material's (or for rho_a and rho_d the vertex colour's) times the
// texel. Returns which it made.
PerMapSlot<bool> reflectances_of_run(const SurfaceMaterial& m, const PerMapSlot<bool>& has,
                                     TextureRule rule, const TriangleMesh& mesh, ShadeEntries& e,
                                     std::size_t begin, std::size_t end) {
  const bool vertex_colors = takes_vertex_colors(m, mesh);
  PerMapSlot<bool> made;
  for (MapSlot slot : kMapSlots) {
    const std::optional<MapSlot> from = texel_before_lighting(slot, has, rule);
    if (!from) continue;
    made[slot] = true;
    const Color& uniform = reflectance_of(m.material, slot);
    const bool per_vertex = vertex_colors && (slot == MapSlot::diffuse || slot == MapSlot::ambient);
    for (int k = 0; k < 3; ++k) {
      const float* texel = e.texel[std::size_t(*from)][k].data();
      float* out = e.reflectance[std::size_t(slot)][k].data();
      const float value = uniform[std::size_t(k)];
      for (std::size_t i = begin; i < end; ++i)
        out[i] = (per_vertex ? e.vertex_color[k][i] : value) * texel[i];
    }
  }
  return made;
}

// A pixel-mapped run: each entry's reflectances and exponent, from its material's
// (material_at, vertex colours applied) with its texels, by material_at_pixel, as the probe
// takes them.
void materials_of_pixel_mapped_run(const SurfaceMaterial& m, const PerMapSlot<bool>& has,
                                   TextureRule rule, const TriangleMesh& mesh, ShadeEntries& e,
                                   std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    MapTexels texels;
    for (MapSlot slot : kMapSlots)
      if (has[slot]) texels[slot] = e.texel_of(slot, i);
    PixelTexels pixel;
    for (PixelMap p : kPixelMaps)
      if (m.maps.pixel[p]) {
        const auto& t = e.pixel_texel[std::size_t(p)];
        pixel[p] = Color{t[0][i], t[1][i], t[2][i]};
      }
    const Color vertex_color{e.vertex_color[0][i], e.vertex_color[1][i], e.vertex_color[2][i]};
    const Material lit =
        material_at_pixel(material_at(m, mesh, vertex_color), m, texels, pixel, rule);
    for (MapSlot slot : kMapSlots)
      for (std::size_t k = 0; k < 3; ++k)
        e.reflectance[std::size_t(slot)][k][i] = reflectance_of(lit, slot)[k];
    e.shininess[i] = lit.shininess;
  }
}

// A normal-mapped run: each entry's normal, made unit as fragment_at makes it (so the probe gets
// the same bits), turned by its texel in its tangent frame (mapped_normal). The normals are unit
// after it.
void map_normals_of_run(const SurfaceMaterial& m, NormalForm form, ShadeEntries& e,
                        std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    Vec3 n{e.normal[0][i], e.normal[1][i], e.normal[2][i]};
    if (form == NormalForm::as_given) n = normalize_or_zero(n);
    const Vec3 t{e.tangent[0][i], e.tangent[1][i], e.tangent[2][i]};
    const Vec3 b{e.bitangent[0][i], e.bitangent[1][i], e.bitangent[2][i]};
    const Color texel{e.normal_texel[0][i], e.normal_texel[1][i], e.normal_texel[2][i]};
    n = mapped_normal(n, t, b, texel, m.maps.normal_strength);
    for (std::size_t k = 0; k < 3; ++k) e.normal[k][i] = n[k];
  }
}

// A textured run under the modulate rule, after the kernel: each colour (and its terms) with
// its diffuse texel; the terms are there (the run was shaded with them).
void modulate_run(const LightingOptions& o, ShadeEntries& e, std::size_t begin, std::size_t end,
                  bool want_terms) {
  const bool splits = splits_textured_color(o);
  if (!splits && !want_terms) {
    for (std::size_t i = begin; i < end; ++i)
      e.set_color(i, modulated_color(e.color_of(i), e.texel_of(MapSlot::diffuse, i), o), nullptr);
    return;
  }
  for (std::size_t i = begin; i < end; ++i) {
    Color c = e.color_of(i);
    ShadedTerms terms = e.terms_of(i);
    MapTexels texels;
    texels.diffuse = e.texel_of(MapSlot::diffuse, i);
    texture_lit_color(o, texels, c, &terms);
    e.set_color(i, c, want_terms ? &terms : nullptr);
  }
}

}  // namespace

void shade_phong_entries(const DrawContext& frame, ShadeEntries& e, bool want_terms,
                         NormalForm normal_form) {
  const DrawInput& in = frame.input;
  for (const ShadeEntries::Run& run : e.runs) {
    const std::size_t b = run.begin;
    PointArrays points;
    points.normal_form = normal_form;
    ShadedArrays out;
    float* terms[4][3];
    for (int k = 0; k < 3; ++k) {
      points.position[k] = e.position[k].data() + b;
      points.normal[k] = e.normal[k].data() + b;
      out.color[k] = e.color[k].data() + b;
      for (int p = 0; p < 4; ++p) terms[p][k] = e.terms[p][k].data() + b;
    }
    if (frame.planes.tangent >= 0 && run.material->maps.normal) {
      map_normals_of_run(*run.material, normal_form, e, b, run.end);
      points.normal_form = NormalForm::unit;
    }
    const PerMapSlot<bool> has = sampled_maps(frame, *run.material);
    const bool pixel_mapped = frame.pixel_maps && run.material->maps.pixel.any();
    PerMapSlot<bool> made;
    if (pixel_mapped) {
      materials_of_pixel_mapped_run(*run.material, has, in.lighting.texturing, in.mesh, e, b,
                                    run.end);
      made = {true, true, true, true};
      points.shininess = e.shininess.data() + b;
    } else {
      made = reflectances_of_run(*run.material, has, in.lighting.texturing, in.mesh, e, b, run.end);
    }
    // The kernel takes a vertex colour as rho_a and rho_d, then any reflectance array over it.
    for (int k = 0; k < 3; ++k) {
      if (takes_vertex_colors(*run.material, in.mesh) && !pixel_mapped)
        points.color[k] = e.vertex_color[k].data() + b;
      const float** reflectances[] = {points.diffuse, points.ambient, points.specular,
                                      points.emissive};  // kMapSlots' order
      for (MapSlot slot : kMapSlots)
        if (made[slot])
          reflectances[std::size_t(slot)][k] = e.reflectance[std::size_t(slot)][k].data() + b;
    }
    points.back = e.back.data() + b;
    const bool modulated = has.diffuse && in.lighting.texturing == TextureRule::modulate;
    const bool run_terms = want_terms || (modulated && splits_textured_color(in.lighting));
    if (run_terms) out.terms = terms;
    frame.kernel->shade_points(points, run.end - b, frame.eye(), run.material->material, in.lights,
                               in.lighting, out);
    if (modulated) modulate_run(in.lighting, e, b, run.end, want_terms);
  }
}

}  // namespace phong::raster
