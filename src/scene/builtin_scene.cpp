// The built-in default scene: what `phong render` and `phong shade` use when given no file.
// It is plain scene-file text, parsed by the same loader as any file, so it documents the format.
#include "phong/scene/builtin.hpp"

namespace phong {

std::string_view builtin_scene_text() {
  return R"json({
  "image":  {"width": 960, "height": 540, "background": [0.04, 0.045, 0.06], "samples": 4},
  "camera": {"eye": [0, 2.2, 6.2], "target": [0, 0.7, 0], "up": [0, 1, 0], "fov_y_deg": 38},
  "shading": "phong",
  "lighting": {"profile": "notes", "global_ambient": [0.06, 0.06, 0.07]},
  "materials": {
    "red_plastic": {"ambient": [0.25, 0.03, 0.03], "diffuse": [0.75, 0.08, 0.07],
                    "specular": [0.7, 0.7, 0.7], "shininess": 48},
    "gold":        {"ambient": [0.25, 0.2, 0.07], "diffuse": [0.75, 0.6, 0.23],
                    "specular": [0.63, 0.56, 0.37], "shininess": 51},
    "jade":        {"ambient": [0.14, 0.22, 0.16], "diffuse": [0.54, 0.89, 0.63],
                    "specular": [0.32, 0.32, 0.32], "shininess": 13},
    "blue_gloss":  {"ambient": [0.03, 0.05, 0.2], "diffuse": [0.1, 0.2, 0.8],
                    "specular": [0.9, 0.9, 0.9], "shininess": 128},
    "lamp":        {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "emissive": [1, 0.85, 0.6]},
    "floor":       {"ambient": [0.4, 0.4, 0.4], "diffuse": [0.42, 0.42, 0.45],
                    "specular": [0.3, 0.3, 0.3], "shininess": 40}
  },
  "lights": [
    {"type": "directional", "direction": [-0.4, -1, -0.6],
     "diffuse": [0.22, 0.22, 0.25], "specular": [0.2, 0.2, 0.2]},
    {"type": "point", "position": [-2.3, 2.1, 1.6], "ambient": [0.02, 0, 0],
     "diffuse": [1, 0.35, 0.25], "specular": [1, 0.5, 0.4],
     "attenuation": {"constant": 1, "linear": 0.05, "quadratic": 0.02}},
    {"type": "point", "position": [2.6, 1.7, 1.9], "ambient": [0, 0, 0.02],
     "diffuse": [0.3, 0.5, 1], "specular": [0.4, 0.6, 1],
     "attenuation": {"constant": 1, "linear": 0.05, "quadratic": 0.02}},
    {"type": "spot", "position": [0, 5, 0.5], "direction": [0, -1, -0.1], "cutoff_deg": 24,
     "exponent": 20, "ambient": [0.03, 0.03, 0.03], "diffuse": [0.9, 0.85, 0.7],
     "specular": [1, 1, 1]}
  ],
  "objects": [
    {"primitive": "plane", "size": 14, "material": "floor"},
    {"primitive": "teapot", "size": 1.3, "segments": 48, "material": "red_plastic",
     "transform": {"translate": [0, 0, 0.3], "rotate_deg": [0, -25, 0]}},
    {"primitive": "sphere", "radius": 0.6, "segments": 48, "material": "blue_gloss",
     "transform": {"translate": [-2.1, 0.6, -0.4]}},
    {"primitive": "torus", "radius": 0.55, "minor_radius": 0.2, "segments": 48,
     "material": "gold", "transform": {"translate": [2.1, 0.72, -0.3], "rotate_deg": [70, 20, 0]}},
    {"primitive": "cube", "size": 0.8, "material": "jade",
     "transform": {"translate": [1.4, 0.4, 1.6], "rotate_deg": [0, 35, 0]}},
    {"primitive": "sphere", "radius": 0.12, "segments": 16, "material": "lamp",
     "transform": {"translate": [-2.3, 2.1, 1.6]}},
    {"primitive": "sphere", "radius": 0.12, "segments": 16, "material": "lamp",
     "transform": {"translate": [2.6, 1.7, 1.9]}}
  ]
})json";
}

Scene builtin_scene() {
  auto scene = parse_scene(builtin_scene_text(), "<built-in scene>", ".");
  // The text is part of the program; a test parses it, so failing here is a bug, not input.
  return std::move(scene).value();
}

}  // namespace phong
