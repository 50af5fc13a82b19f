#include "phong/lighting/batch.hpp"

#include <algorithm>
#include <cassert>

namespace phong {

void evaluate_lighting_batch(std::span<const SurfacePoint> points, std::span<const Eye> eyes,
                             const Material& m, std::span<const Light> lights,
                             const LightingOptions& o, std::span<Color> out) {
  evaluate_lighting_batch(points, eyes, m, lights, o, out, SimdTarget::automatic);
}

void evaluate_lighting_batch(std::span<const SurfacePoint> points, std::span<const Eye> eyes,
                             const Material& m, std::span<const Light> lights,
                             const LightingOptions& o, std::span<Color> out, SimdTarget target) {
  assert(eyes.size() == 1 || eyes.size() == points.size());
  assert(out.size() == points.size());
  if (points.empty()) return;
  const LightingKernel& kernel = lighting_kernel(target);
  const bool eye_per_point = eyes.size() != 1;
  // Structure of arrays, a block at a time, on the stack.
  constexpr std::size_t kBlock = 256;
  float position[3][kBlock], normal[3][kBlock], back[kBlock], eye_position[3][kBlock],
      towards[3][kBlock], color[3][kBlock];
  PointArrays in;
  ShadedArrays shaded;
  for (int k = 0; k < 3; ++k) {
    in.position[k] = position[k];
    in.normal[k] = normal[k];
    shaded.color[k] = color[k];
    if (eye_per_point) in.eye_position[k] = eye_position[k], in.towards_viewer[k] = towards[k];
  }
  in.back = back;
  for (std::size_t begin = 0; begin < points.size(); begin += kBlock) {
    const std::size_t count = std::min(kBlock, points.size() - begin);
    for (std::size_t i = 0; i < count; ++i) {
      const SurfacePoint& p = points[begin + i];
      for (std::size_t k = 0; k < 3; ++k)
        position[k][i] = p.position[k], normal[k][i] = p.normal[k];
      back[i] = p.facing == Facing::back ? 1.0f : 0.0f;
      if (eye_per_point) {
        const Eye& e = eyes[begin + i];
        for (std::size_t k = 0; k < 3; ++k)
          eye_position[k][i] = e.position[k], towards[k][i] = e.towards_viewer[k];
      }
    }
    kernel.shade_points(in, count, eyes[0], m, lights, o, shaded);
    for (std::size_t i = 0; i < count; ++i)
      out[begin + i] = {color[0][i], color[1][i], color[2][i]};
  }
}

}  // namespace phong
