// Built with em++ -msimd128 by scripts/check-wasm-kernel.sh: the lighting kernel as WebAssembly
// SIMD (4 lanes, one static target, no dispatch) must give evaluate_lighting's bits. Exit 0 if so.
#include <cstdio>
#include <vector>
#include "phong/lighting/batch.hpp"
int main() {
  using namespace phong;
  std::vector<SurfacePoint> pts;
  for (int i = 0; i < 1001; ++i)
    pts.push_back({{0.01f * i - 5, 0.3f, 0.002f * i},
                   {0.1f, 1, 0.001f * i},
                   i % 3 ? Facing::front : Facing::back});
  Eye eye{{0, 3, 4}, {0, 0, 1}};
  Material m;
  m.specular = {0.5f, 0.5f, 0.5f};
  m.shininess = 32;
  std::vector<Light> lights(3);
  lights[0].position = {1, 2, 3};
  lights[0].attenuation = {1, 0.05f, 0.01f};
  lights[1].type = LightType::directional;
  lights[1].direction = normalize_or_zero(Vec3{-1, -1, -1});
  lights[2].type = LightType::spot;
  lights[2].position = {0, 4, 0};
  lights[2].direction = {0, -1, 0};
  lights[2].cos_cutoff = cos_deg(40);
  lights[2].spot_exponent = 16;
  LightingOptions o = profile_options(Profile::notes);
  o.sides = Sides::two;
  std::vector<Color> out(pts.size());
  evaluate_lighting_batch(pts, std::span(&eye, 1), m, lights, o, out);
  int differ = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!(out[i] == evaluate_lighting(pts[i], eye, m, lights, o))) ++differ;
  std::printf("lanes %d, %zu points, %d differ from evaluate_lighting\n", lighting_kernel().lanes,
              pts.size(), differ);
  return differ != 0;
}
