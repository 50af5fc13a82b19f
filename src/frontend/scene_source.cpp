#include "phong/frontend/scene_source.hpp"

#include "phong/scene/builtin.hpp"

#include <cctype>
#include <fstream>
#include <sstream>

namespace phong {

namespace {

bool has_extension(const std::filesystem::path& path, std::string_view wanted) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == wanted;
}

}  // namespace

Result<SceneSource> open_scene_source(const std::filesystem::path& path,
                                      const ModelSceneOptions& model_options,
                                      const MeshLimits& mesh_limits,
                                      const SceneLimits& scene_limits,
                                      std::shared_ptr<MeshFiles> models) {
  SceneSource source;
  if (models) source.models = std::move(models);
  if (path.empty()) {
    source.text = builtin_scene_text();
    source.name = "<built-in scene>";
    source.base_dir = ".";
  } else if (is_model_path(path)) {
    auto model_mesh = source.models->read(path, mesh_limits);
    if (!model_mesh) return model_mesh.error();
    const LoadedMesh& model = *model_mesh.value();
    auto text = scene_text_for_mesh(model.mesh, path, model_options, {model.cameras, model.lights});
    if (!text) return text.error();
    source.kind = SceneSource::Kind::model;
    source.text = std::move(text).value();
    source.name = "<scene for " + path.filename().string() + ">";
    source.base_dir = model_options.scene_dir;
    source.file = path;
  } else if (has_extension(path, ".json")) {
    auto checked = load_scene(path, scene_limits);
    if (!checked) return checked.error();
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) return Error{path.string() + ": cannot read the scene file"};
    source.kind = SceneSource::Kind::file;
    source.text = text.str();
    source.name = path.string();
    source.base_dir = path.parent_path();
    source.file = path;
  } else {
    return Error{path.string() + ": phong reads scene files (.json) and models (" +
                 kModelExtensions + ")"};
  }
  return source;
}

Result<Scene> parse_scene_source(const SceneSource& source, const std::vector<SceneEdit>& edits,
                                 const SceneLimits& limits) {
  auto parsed = parse_scene_with_edits(source.text, source.name, source.base_dir, edits, limits);
  if (!parsed) return parsed.error();
  Scene scene = std::move(parsed).value();
  if (source.kind == SceneSource::Kind::file) scene.file = source.file;
  return scene;
}

}  // namespace phong
