// From command-line flags to what the rasterizer draws: the scene, its world mesh, and the
// settings, with flags overriding the scene file.
#pragma once

#include "phong/frontend/prepared_scene.hpp"
#include "phong/frontend/render_overrides.hpp"
#include "scene_flags.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace phong::cli {

struct RenderFlags {
  SceneFlags scene;
  // size, shading, encoding and background: empty, or checked by frame_overrides()
  std::string size, shading, cull, encoding, background;
  std::optional<std::int64_t> samples;
  int threads = 0;
  bool strict = false;  // a warning about the scene, its models or their images is an error
  std::size_t max_triangles = MeshLimits{}.max_triangles;
  std::uint64_t max_file_bytes = MeshLimits{}.max_file_bytes;
  std::string confine;  // empty: a model's paths are read wherever they lead

  // Whether SCENE is this flag set's positional, or the command takes it in its own list
  // (`explain [SCENE] X Y`).
  enum class SceneArgument { positional, taken_by_command };
  void add(CLI::App& sub, SceneArgument scene_argument = SceneArgument::positional);

  MeshLimits mesh_limits() const;
  // --size, --shading, --samples, --encoding and --background, checked by the library
  // (check_render_overrides);
  // reports the error and returns nullopt.
  std::optional<RenderOverrides> frame_overrides() const;
};

// Opens SCENE (a model is framed for --size); reports the error and returns nullopt.
std::optional<SceneSource> open_scene(const RenderFlags& flags);

// Parses the source with the extra edits, applies the flags and builds the world; reports the
// error and returns nullopt on bad input. float_output says the main image is floating point,
// which keeps colours unclamped unless the scene says clamp.
std::optional<PreparedScene> prepare_render(
    const RenderFlags& flags, const SceneSource& source, bool float_output,
    const std::vector<SceneEdit>& extra = {},
    SceneFlags::Warnings warnings = SceneFlags::Warnings::print);
// open_scene + prepare_render.
std::optional<PreparedScene> prepare_render(const RenderFlags& flags, bool float_output);

}  // namespace phong::cli
