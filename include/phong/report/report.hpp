// The JSON objects of `phong shade --json`, `phong explain --json` and the interpolation
// commands (`lerp`, `inverse-lerp`, `barycentric`), built in one place so that the command line,
// the Python module and the browser page give the same objects, number for number. Every
// function returns JSON text; indent < 0 gives one line.
#pragma once

#include "phong/frontend/prepared_scene.hpp"
#include "phong/lighting/evaluate.hpp"
#include "phong/math/interpolation.hpp"
#include "phong/result.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace phong::report {

// The lighting rules as `shade` and `explain` print them.
std::string options_json(const LightingOptions& o, int indent = -1);

// `phong shade --json`: every term at one point; material_name is shown as "material".
std::string shade_json(const LightingBreakdown& b, std::span<const Light> lights,
                       const LightingOptions& o, const std::string& material_name, int indent = -1);

// What the renderer drew at one pixel centre and why: the probe of the rasterizer, the object
// and material it belongs to, and the per-pixel lighting breakdown at the interpolated point.
struct PixelExplanation {
  int x = 0, y = 0;
  PixelProbe probe;           // probe.covered false: the background shows
  std::size_t object = 0;     // index into the scene's objects
  std::string object_source;  // the model file, or "primitive sphere"
  std::uint32_t triangle_in_object = 0;
  std::string material_name;
  LightingBreakdown lighting;  // per-pixel lighting at the probe's point (Phong's colour)
  Color drawn{};               // what the shading mode drew there
};

// x, y: a pixel of the frame's image, row 0 at the top (checked by the caller).
PixelExplanation explain_pixel(const PreparedScene& frame, int x, int y);
// The breakdown's terms summed over its lights, as the renderer's term images have them.
LightingTerms terms_of(const LightingBreakdown& b);
// Where a diffuse map's texel enters the colour under the options' rule, in one sentence.
std::string texture_rule_text(const LightingOptions& o);
// Where a map's texel enters the colour (the diffuse map's: texture_rule_text), in one sentence.
std::string map_rule_text(MapSlot slot, const LightingOptions& o);
// Where a pixel map's texel enters (PixelMaps), in one sentence.
std::string pixel_map_rule_text(PixelMap map);
// What a material's alpha does to its surface (SurfaceAlpha), in one sentence.
std::string alpha_rule_text(const SurfaceAlpha& a);
std::string explain_json(const PreparedScene& frame, const PixelExplanation& e, int indent = -1);

// The text forms, as `phong shade` and `phong explain` print them and the browser lab's probe
// shows them: the rules on one line; the breakdown as formulas with their numbers, a table a
// student can check line by line; the whole probe (explain_text ends with the breakdown).
std::string options_text(const LightingOptions& o);
std::string breakdown_text(const LightingBreakdown& b, std::span<const Light> lights,
                           const Material& m, const LightingOptions& o);
std::string explain_text(const PreparedScene& frame, const PixelExplanation& e);

// The interpolation toolkit on vectors of 1 to 4 components (2 or 3 for barycentric), all of
// one dimension. Wrong dimensions are an Error naming the argument ("x2 has 3 components but x1
// has 2"); the answers carry the toolkit's degeneracy rules.
struct LerpAnswer {
  std::vector<double> point;
};
struct InverseLerpAnswer {
  double alpha = 0;
  std::vector<double> closest;
  double distance = 0;  // from u to the line
  Degeneracy degeneracy = Degeneracy::none;
};
struct BarycentricAnswer {
  std::array<double, 3> coords{};
  bool inside = false;
  std::vector<double> point;  // alpha a + beta b + gamma c: p projected onto the plane in 3D
  Degeneracy degeneracy = Degeneracy::none;
};

Result<LerpAnswer> lerp_vectors(const std::vector<double>& x1, const std::vector<double>& x2,
                                double alpha);
Result<InverseLerpAnswer> inverse_lerp_vectors(const std::vector<double>& x1,
                                               const std::vector<double>& x2,
                                               const std::vector<double>& u);
Result<BarycentricAnswer> barycentric_vectors(const std::vector<double>& a,
                                              const std::vector<double>& b,
                                              const std::vector<double>& c,
                                              const std::vector<double>& p);

std::string lerp_json(const LerpAnswer& a, int indent = -1);
std::string inverse_lerp_json(const InverseLerpAnswer& a, int indent = -1);
std::string barycentric_json(const BarycentricAnswer& a, int indent = -1);

}  // namespace phong::report
