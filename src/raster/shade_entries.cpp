// The Phong entries of a tile through the lighting kernel (resolve.hpp).
#include "resolve.hpp"
#include "vertex_colors.hpp"

namespace phong::raster {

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
    if (takes_vertex_colors(*run.material, in.mesh))
      for (int k = 0; k < 3; ++k) points.color[k] = e.vertex_color[k].data() + b;
    points.back = e.back.data() + b;
    if (want_terms) out.terms = terms;
    frame.kernel->shade_points(points, run.end - b, frame.eye(), run.material->material, in.lights,
                               in.lighting, out);
  }
}

}  // namespace phong::raster
