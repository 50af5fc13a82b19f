// The lighting equation for many points in one call (the Python binding's entry point): the
// same N-lane kernel the renderer uses, so each result equals evaluate_lighting of its point.
#pragma once

#include "phong/lighting/kernel.hpp"

#include <span>

namespace phong {

// out[i] = evaluate_lighting(points[i], eyes.size() == 1 ? eyes[0] : eyes[i], m, lights, o).
// eyes has size 1 or points.size(); out has points.size(). Runs on the calling thread; callers
// that want threads split the spans (results do not depend on how they are split).
void evaluate_lighting_batch(std::span<const SurfacePoint> points, std::span<const Eye> eyes,
                             const Material& m, std::span<const Light> lights,
                             const LightingOptions& o, std::span<Color> out);

// The same with a chosen SIMD target (tests and benchmarks compare them).
void evaluate_lighting_batch(std::span<const SurfacePoint> points, std::span<const Eye> eyes,
                             const Material& m, std::span<const Light> lights,
                             const LightingOptions& o, std::span<Color> out, SimdTarget target);

}  // namespace phong
