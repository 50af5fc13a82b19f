// What `phong validate --json` and `phong render --json` print for batch jobs: one JSON object,
// the same names for the same things in both (docs/cli.md lists them).
#pragma once

#include "cli_support.hpp"
#include "phong/frontend/prepared_scene.hpp"

#include <string>

namespace phong::cli {

// The bounds of the world's object `object` (its triangles' vertices, world space).
Bounds object_bounds(const World& world, std::size_t object);

// The scene as loaded: what SCENE was, the image settings, counts of materials and lights,
// each object's triangles and bounds, the totals, the camera used and every warning.
Json scene_summary_json(const std::string& described, const PreparedScene& prepared);

}  // namespace phong::cli
