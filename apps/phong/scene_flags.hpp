// Command-line flags shared by the commands that read a scene: which scene (a scene file, a
// model to make a scene for, or the built-in one), --set edits, and lighting rules that
// override the file's.
#pragma once

#include "phong/frontend/scene_edits.hpp"
#include "phong/frontend/scene_source.hpp"
#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"
#include "phong/scene/world.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phong::cli {

using phong::SceneSource;

struct SceneFlags {
  std::string scene_path;                // empty: the built-in scene
  std::vector<std::string> more_models;  // drawn with the model scene_path, framed together
  std::string profile, specular, fresnel, viewer;
  bool two_sided = false;
  std::int64_t max_pixels = SceneLimits{}.max_pixels;
  std::vector<std::string> sets;                     // --set POINTER=VALUE, in order
  std::string view, up, save_scene, camera, layout;  // for a model only
  std::optional<float> azimuth, elevation, zoom;     // for a model only: ViewOrbit
  bool ortho = false;                                // for a model only: an orthographic camera
  std::string fit;  // --fit all|N|FILE: the camera fitted to those objects; empty: as it is

  void add_scene_argument(CLI::App& sub);  // SCENE, and the limit and --set flags
  void add_limit_flags(CLI::App& sub);     // --max-pixels and --set
  void add_model_flags(CLI::App& sub);     // --view, --up, --azimuth, ..., --save-scene
  void add_lighting_flags(CLI::App& sub);

  // Reads SCENE: a scene file, a model (framed for an image of model_size) or the built-in
  // scene. Writes --save-scene (for a model or the built-in scene). nullopt after an error has
  // been reported.
  std::optional<SceneSource> open(std::pair<int, int> model_size, const MeshLimits& limits) const;
  // The scene with --set and then extra applied, and the lighting flags; prints the scene's
  // warnings if asked. nullopt after an error has been reported.
  enum class Warnings { print, quiet };
  std::optional<Scene> parse(const SceneSource& source, const std::vector<SceneEdit>& extra = {},
                             Warnings warnings = Warnings::print) const;
  // open + parse with the default model size.
  std::optional<Scene> load() const;

  SceneLimits scene_limits() const;
  // The scene's camera fitted (fit_camera) to the objects --fit names, for the scene's image;
  // nullopt after an error has been reported.
  std::optional<Camera> fitted_camera(const Scene& scene, const World& world) const;
};

// What a command says it read: "scene.json", "<built-in>", or "bunny.obj (a model, ...)".
std::string describe(const SceneSource& source, const std::string& view);

}  // namespace phong::cli
