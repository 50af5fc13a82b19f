// The eight lights of the benchmarks: 2 directional, 3 point with attenuation 1, 0.05, 0.01,
// 3 spot with cutoff 30 and exponent 16, every kind of light the equation has, around a model
// at the origin (docs/performance.md).
#pragma once

#include "phong/lighting/light.hpp"

#include <vector>

namespace phong::bench {

inline std::vector<Light> eight_lights() {
  std::vector<Light> lights;
  auto directional = [](Vec3 d, float k) {
    Light l;
    l.type = LightType::directional;
    l.direction = normalize_or_zero(d);
    l.diffuse = l.specular = {k, k, k};
    return l;
  };
  lights.push_back(directional({-1, -1, -0.5f}, 0.3f));
  lights.push_back(directional({1, -0.5f, -1}, 0.2f));
  for (Vec3 p : {Vec3{2, 3, 2}, Vec3{-2, 2, 3}, Vec3{0, 3, -3}}) {
    Light l;
    l.position = p;
    l.attenuation = {1, 0.05f, 0.01f};
    l.diffuse = l.specular = {0.6f, 0.6f, 0.6f};
    lights.push_back(l);
  }
  for (Vec3 p : {Vec3{0, 4, 1}, Vec3{3, 3, 3}, Vec3{-3, 3, 3}}) {
    Light l;
    l.type = LightType::spot;
    l.position = p;
    l.direction = normalize_or_zero(-p);
    l.cos_cutoff = cos_deg(30);
    l.spot_exponent = 16;
    lights.push_back(l);
  }
  return lights;
}

}  // namespace phong::bench
