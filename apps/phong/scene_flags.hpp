// Command-line flags shared by the commands that read a scene: which scene, and lighting rules
// that override the file's.
#pragma once

#include "phong/scene/scene.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace phong::cli {

struct SceneFlags {
  std::string scene_path;  // empty: the built-in scene
  std::string profile, specular, fresnel, viewer;
  bool two_sided = false;
  std::int64_t max_pixels = SceneLimits{}.max_pixels;

  void add_scene_argument(CLI::App& sub);  // SCENE, and the limit flags
  void add_limit_flags(CLI::App& sub);
  void add_lighting_flags(CLI::App& sub);

  // Loads the scene (printing its warnings) and applies the flags; nullopt after an error
  // has been reported.
  std::optional<Scene> load() const;
};

}  // namespace phong::cli
