// Changing values of a scene by JSON pointer before the scene reader reads it, as `--set` and
// `sweep --vary` do (docs/cli.md). The edited document goes through the same reader as any
// file, so a wrong value gets the file's own message, prefixed by the argument that set it.
#pragma once

#include "phong/scene/scene.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace phong {

struct SceneEdit {
  std::string pointer;     // RFC 6901, e.g. "/materials/red/shininess"
  std::string value_json;  // the new value, JSON text, e.g. "64" or "[1,0,0]"
  std::string argument;    // what messages call it, e.g. "--set /lights/0/diffuse=[1,0,0]"
};

// "POINTER=VALUE" (split at the first '='), VALUE written in JSON. flag names the option in
// messages ("--set").
Result<SceneEdit> parse_scene_edit(std::string_view text, std::string_view flag);

// The text with every edit applied in order. A pointer must name a value that exists, or a new
// key in an object that exists (missing objects on the way are created, except a material:
// set a whole new one). An array index may be its size or "-", which appends.
Result<std::string> apply_scene_edits(std::string_view scene_text, const std::string& name,
                                      const std::vector<SceneEdit>& edits);

// parse_scene of the edited text. A reader error or warning at an edited place (an unknown
// key, a value the scene ignores) is an Error naming the edit's argument.
Result<Scene> parse_scene_with_edits(std::string_view scene_text, const std::string& name,
                                     const std::filesystem::path& base_dir,
                                     const std::vector<SceneEdit>& edits,
                                     const SceneLimits& limits = {});

// Reads a scene file and applies the edits: the file is first read unedited, so its own
// mistakes are reported with line and column as load_scene reports them.
Result<Scene> load_scene_with_edits(const std::filesystem::path& file,
                                    const std::vector<SceneEdit>& edits,
                                    const SceneLimits& limits = {});

}  // namespace phong
