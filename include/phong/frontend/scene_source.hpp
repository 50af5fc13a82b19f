// What every front end reads as a scene, whatever it was given: a scene file, a model file
// (.obj, .ply, .stl, .gltf, .glb) for which a scene is made (model_scene.hpp), or the built-in
// scene, as scene-file text ready for --set edits. The command line, the Python module and the page
// call these, so `phong render bunny.obj` and `phong.render("bunny.obj")` make the same scene.
#pragma once

#include "phong/frontend/model_scene.hpp"
#include "phong/frontend/scene_edits.hpp"
#include "phong/scene/scene.hpp"
#include "phong/scene/world.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phong {

struct SceneSource {
  enum class Kind { builtin, file, model } kind = Kind::builtin;
  std::string text;
  std::string name;                // for messages: the file, or "<scene for bunny.obj>"
  std::filesystem::path base_dir;  // mesh paths resolve against it
  std::filesystem::path file;      // the scene file or the model; empty for the built-in scene
  std::vector<std::filesystem::path> more_models;  // drawn with the model `file`, in order
  // The model files read so far, shared by the copies of this source: a model is read once
  // to frame it and draw it, and once for all the frames of a sweep.
  std::shared_ptr<MeshFiles> models = std::make_shared<MeshFiles>();
};

// The source for path: empty is the built-in scene, a model path (is_model_path) a scene made
// by scene_text_for_mesh with model_options, a .json path that scene file (checked by
// load_scene, so its mistakes carry line and column). models: where the model is read and kept
// (null: a new MeshFiles of the source's own). Anything else is an Error naming the path.
Result<SceneSource> open_scene_source(const std::filesystem::path& path,
                                      const ModelSceneOptions& model_options = {},
                                      const MeshLimits& mesh_limits = {},
                                      const SceneLimits& scene_limits = {},
                                      std::shared_ptr<MeshFiles> models = nullptr);

// Several models drawn together in one scene made for them (scene_text_for_meshes), each read
// into models (null: a new MeshFiles); one path is open_scene_source's scene for that model.
// A path that is not a model is an Error naming it.
Result<SceneSource> open_models_source(std::span<const std::filesystem::path> paths,
                                       const ModelSceneOptions& model_options = {},
                                       const MeshLimits& mesh_limits = {},
                                       std::shared_ptr<MeshFiles> models = nullptr);

// With policy.confine: the first of the scene's own paths (its objects' model files, its
// materials' texture images) that resolves outside the folder, through symlinks too, as an
// Error naming the scene file and the value's JSON pointer; nothing when all lie inside or
// nothing is confined. What the model files name is checked by their loaders.
std::optional<Error> find_unconfined_scene_path(const Scene& scene, const ModelPathPolicy& policy);

// The source's scene with the edits applied in order (parse_scene_with_edits); a scene file's
// Scene::file is the file.
Result<Scene> parse_scene_source(const SceneSource& source, const std::vector<SceneEdit>& edits,
                                 const SceneLimits& limits = {});

}  // namespace phong
