#include "phong/frontend/scene_source.hpp"

#include "phong/scene/builtin.hpp"

// The one confine rule of model files' paths (phong_mesh's), applied to a scene file's too.
#include "phong/mesh/model_paths.hpp"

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
    return open_models_source({&path, 1}, model_options, mesh_limits, std::move(source.models));
  } else if (has_extension(path, ".json")) {
    if (mesh_limits.paths.confine) {
      auto inside = resolve_model_reference({}, path.string(), mesh_limits.paths);
      if (!inside) return Error{"scene file " + inside.error().message};
    }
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

Result<SceneSource> open_models_source(std::span<const std::filesystem::path> paths,
                                       const ModelSceneOptions& model_options,
                                       const MeshLimits& mesh_limits,
                                       std::shared_ptr<MeshFiles> models) {
  SceneSource source;
  if (models) source.models = std::move(models);
  std::vector<ModelInScene> pieces;
  // A read mesh is valid until the next read: with several models, each is copied first.
  std::vector<LoadedMesh> copies;
  copies.reserve(paths.size() > 1 ? paths.size() : 0);
  std::string names;
  for (const std::filesystem::path& path : paths) {
    if (!is_model_path(path))
      return Error{path.string() + ": drawn with other models, so it must be a model (" +
                   kModelExtensions + "), not a scene file"};
    auto model_mesh = source.models->read(path, mesh_limits);
    if (!model_mesh) return model_mesh.error();
    const LoadedMesh* model = model_mesh.value();
    if (paths.size() > 1) model = &copies.emplace_back(*model);
    pieces.push_back({&model->mesh, path, {model->cameras, model->lights}});
    names += (names.empty() ? "" : ", ") + path.filename().string();
  }
  auto text = scene_text_for_meshes(pieces, model_options);
  if (!text) return text.error();
  source.kind = SceneSource::Kind::model;
  source.text = std::move(text).value();
  source.name = "<scene for " + names + ">";
  source.base_dir = model_options.scene_dir;
  source.file = paths.front();
  source.more_models.assign(paths.begin() + 1, paths.end());
  return source;
}

std::optional<Error> find_unconfined_scene_path(const Scene& scene, const ModelPathPolicy& policy) {
  if (!policy.confine) return std::nullopt;
  const std::string file = scene.file.empty() ? std::string("the scene") : scene.file.string();
  for (const ObjectSpec& object : scene.objects)
    if (const auto* mesh = std::get_if<MeshFileSpec>(&object.source))
      if (auto inside = resolve_model_reference({}, mesh->path.string(), policy); !inside)
        return Error{file + " " + object.pointer + "/mesh: " + inside.error().message};
  for (const NamedMaterial& material : scene.materials) {
    std::vector<const TextureMapRef*> maps;
    for (MapSlot slot : kMapSlots)
      if (material.maps[slot]) maps.push_back(&*material.maps[slot]);
    if (material.normal_map) maps.push_back(&*material.normal_map);
    if (material.alpha_map) maps.push_back(&*material.alpha_map);
    for (PixelMap p : kPixelMaps)
      if (material.pixel_maps[p]) maps.push_back(&*material.pixel_maps[p]);
    for (const TextureMapRef* map : maps) {
      if (map->image.empty()) continue;  // embedded: no file
      auto inside = resolve_model_reference({}, map->image.string(), policy);
      if (!inside) return Error{map->where + ": " + inside.error().message};
    }
  }
  return std::nullopt;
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
