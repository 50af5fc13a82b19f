#include "phong/lighting/evaluate.hpp"

namespace phong {

LightingBreakdown explain_lighting(const SurfacePoint& p, const Eye& eye, const Material& m,
                                   std::span<const Light> lights, const LightingOptions& o) {
  LightingBreakdown b;
  ShadingVectors f = shading_vectors(p, eye, o);
  b.n = f.n;
  b.v = f.v;
  b.normal_flipped = f.flipped;
  b.emissive = m.emissive;
  b.global_ambient = m.ambient * o.global_ambient;
  b.unclamped = sum_lighting<Detail::full>(
      f, p.position, m, lights, o, [&](const LightContribution& c) { b.lights.push_back(c); });
  b.color = finish_color(b.unclamped, o);
  return b;
}

}  // namespace phong
