// The Phong entries of a tile through the lighting kernel (resolve.hpp).
#include "resolve.hpp"
#include "texturing.hpp"
#include "vertex_colors.hpp"

namespace phong::raster {

void texture_lit_color(const LightingOptions& o, const Color& texel, Color& color,
                       ShadedTerms* terms) {
  color = textured_color(color, terms, texel, o);
  if (!terms) return;
  // The term images show each term as it entered the colour: times the texel where multiplied.
  const bool emissive = o.texturing == TextureRule::modulate;
  const bool specular = emissive && o.specular_color == SpecularColor::single;
  terms->ambient = terms->ambient * texel;
  terms->diffuse = terms->diffuse * texel;
  if (emissive) terms->emissive = terms->emissive * texel;
  if (specular) terms->specular = terms->specular * texel;
}

namespace {

// A textured run under the reflectance rule: each entry's rho_a and rho_d, the material's (or
// the vertex colour's) times its texel.
void reflectances_of_run(const SurfaceMaterial& m, const TriangleMesh& mesh, ShadeEntries& e,
                         std::size_t begin, std::size_t end) {
  const bool vertex_colors = takes_vertex_colors(m, mesh);
  for (int k = 0; k < 3; ++k) {
    const float ambient = m.material.ambient[std::size_t(k)];
    const float diffuse = m.material.diffuse[std::size_t(k)];
    for (std::size_t i = begin; i < end; ++i) {
      const float texel = e.texel[k][i];
      e.ambient[k][i] = (vertex_colors ? e.vertex_color[k][i] : ambient) * texel;
      e.diffuse[k][i] = (vertex_colors ? e.vertex_color[k][i] : diffuse) * texel;
    }
  }
}

// A textured run under the modulate rule, after the kernel: each colour (and its terms) with
// its texel; the terms are there (the run was shaded with them).
void modulate_run(const LightingOptions& o, ShadeEntries& e, std::size_t begin, std::size_t end,
                  bool want_terms) {
  for (std::size_t i = begin; i < end; ++i) {
    Color c = e.color_of(i);
    ShadedTerms terms = e.terms_of(i);
    texture_lit_color(o, e.texel_of(i), c,
                      want_terms || splits_textured_color(o) ? &terms : nullptr);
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
    const bool mapped = frame.samples_maps && run.material->maps.diffuse;
    const bool reflectance = mapped && in.lighting.texturing == TextureRule::reflectance;
    if (reflectance) {
      reflectances_of_run(*run.material, in.mesh, e, b, run.end);
      for (int k = 0; k < 3; ++k) {
        points.ambient[k] = e.ambient[k].data() + b;
        points.diffuse[k] = e.diffuse[k].data() + b;
      }
    } else if (takes_vertex_colors(*run.material, in.mesh)) {
      for (int k = 0; k < 3; ++k) points.color[k] = e.vertex_color[k].data() + b;
    }
    points.back = e.back.data() + b;
    const bool modulated = mapped && !reflectance;
    const bool run_terms = want_terms || (modulated && splits_textured_color(in.lighting));
    if (run_terms) out.terms = terms;
    frame.kernel->shade_points(points, run.end - b, frame.eye(), run.material->material, in.lights,
                               in.lighting, out);
    if (modulated) modulate_run(in.lighting, e, b, run.end, want_terms);
  }
}

}  // namespace phong::raster
