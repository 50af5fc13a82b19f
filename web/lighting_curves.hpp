// The lab's curves of the lighting equation's factors, each sampled by calling the library's
// own lighting code (phong/lighting/evaluate.hpp) at points built so that one angle or
// distance varies: nothing of the equation is written again here or in JavaScript. Each curve
// carries the probe's value, marked where the probed pixel sits on it. Angles in degrees.
#pragma once

#include "phong/lighting/evaluate.hpp"

#include <optional>
#include <string>
#include <vector>

namespace phong::web {

struct CurvePoint {
  double x = 0, y = 0;
};

struct Curve {
  std::string name;     // "phong lobe", "blinn lobe", "attenuation", "spot", "fresnel"
  std::string x_label;  // what x is, in the notes' words
  std::string y_label;
  std::vector<CurvePoint> samples;
  std::optional<CurvePoint> mark;  // the probe's value (y) where the probed point is (x)
  double curve_at_mark = 0;        // the curve's own value at mark->x, from the library
  // The spot curve's cone: its cutoff psi (SP is 0 beyond it) and exponent c, to draw and name.
  std::optional<double> cutoff_deg = std::nullopt;
  std::optional<double> exponent = std::nullopt;
};

// The curves of one light at a probed point: c is the probe's contribution of that light
// (explain_lighting), m the probe's material, n and v its shading vectors.
std::vector<Curve> lighting_curves(const Light& light, const Material& m, const LightingOptions& o,
                                   const LightContribution& c, const Vec3& n, const Vec3& v);

std::string curves_json(const std::vector<Curve>& curves);

}  // namespace phong::web
