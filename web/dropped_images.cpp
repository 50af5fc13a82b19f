#include "dropped_images.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <variant>
#include <vector>

namespace phong::web {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// The file-name part of a path written on any system: MTL files from Windows name maps with
// backslashes, which the mesh loader turns to slashes already; a name from the page may hold
// either.
std::string file_name_key(std::string path) {
  std::replace(path.begin(), path.end(), '\\', '/');
  const std::size_t slash = path.find_last_of('/');
  return lower(slash == std::string::npos ? path : path.substr(slash + 1));
}

// The map reference behind each of world.materials, in build_world's order: an object with a
// scene material has that one; else a model file's own materials, one each; else the default.
Result<std::vector<const TextureMapRef*>> map_refs(const Scene& scene, const MeshLimits& limits,
                                                   MeshFiles& files) {
  std::vector<const TextureMapRef*> refs;
  auto ref_of = [](const std::optional<TextureMapRef>& r) { return r ? &*r : nullptr; };
  for (const ObjectSpec& object : scene.objects) {
    if (object.material) {
      refs.push_back(ref_of(scene.find_material(*object.material)->diffuse_map));
      continue;
    }
    if (auto* file = std::get_if<MeshFileSpec>(&object.source)) {
      auto kept = files.read(file->path, limits);
      if (!kept) return kept.error();
      const std::vector<MeshMaterial>& own = kept.value()->mesh.materials;
      if (!own.empty()) {
        for (const MeshMaterial& m : own) refs.push_back(ref_of(m.diffuse_map));
        continue;
      }
    }
    refs.push_back(nullptr);  // primitives and arrays carry no materials of their own
  }
  return refs;
}

}  // namespace

std::optional<Error> DroppedImages::add(const std::string& file_name, int width, int height,
                                        std::span<const std::uint8_t> rgba_top_first) {
  if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide ||
      std::uint64_t(width) * std::uint64_t(height) > kMaxTextureTexels)
    return Error{file_name + ": " + std::to_string(width) + "x" + std::to_string(height) +
                 " is outside the texture limits (sides up to " + std::to_string(kMaxTextureSide) +
                 ", " + std::to_string(kMaxTextureTexels) + " texels)"};
  if (rgba_top_first.size() != std::size_t(width) * std::size_t(height) * 4)
    return Error{file_name + ": " + std::to_string(rgba_top_first.size()) + " bytes for " +
                 std::to_string(width) + "x" + std::to_string(height) + " RGBA pixels"};
  bool opaque = true;
  for (std::size_t i = 3; i < rgba_top_first.size() && opaque; i += 4)
    opaque = rgba_top_first[i] == 255;
  by_name_[file_name_key(file_name)] =
      std::make_shared<const Texture>(make_texture(width, height, rgba_top_first, opaque ? 3 : 4));
  return std::nullopt;
}

std::shared_ptr<const Texture> DroppedImages::find(const std::filesystem::path& image) const {
  auto it = by_name_.find(file_name_key(image.generic_string()));
  return it == by_name_.end() ? nullptr : it->second;
}

void attach_dropped_images(const Scene& scene, const MeshLimits& limits, MeshFiles& files,
                           const DroppedImages& images, World& world) {
  auto refs = map_refs(scene, limits, files);
  // build_world read the same files a moment ago: they can fail again only if they changed.
  if (!refs) {
    world.warnings.push_back(refs.error().message + "; no texture maps are applied");
    return;
  }
  // A scene without objects has build_world's one default material, and no maps; otherwise
  // there is one reference per material, or this walk and build_world's disagree (a bug).
  assert(refs.value().empty() || refs.value().size() == world.materials.size());
  if (refs.value().size() != world.materials.size()) return;
  for (std::size_t k = 0; k < world.materials.size(); ++k) {
    const TextureMapRef* ref = refs.value()[k];
    if (!ref) continue;
    // build_world's warning for this map, made from the same refusal (this build's
    // load_texture reads no files); the map is resolved here instead.
    if (auto refusal = load_texture(ref->image); !refusal) {
      const std::string refused = ref->where + ": texture " + refusal.error().message +
                                  "; the material's own colour is used";
      if (auto w = std::find(world.warnings.begin(), world.warnings.end(), refused);
          w != world.warnings.end())
        world.warnings.erase(w);
    }
    std::shared_ptr<const Texture> texture = images.find(ref->image);
    if (!texture) {
      // Once, as build_world warns: every object of a scene material names its map again.
      const std::string missing = ref->where + ": image \"" + ref->image.filename().string() +
                                  "\" is not among the images opened; the material's own "
                                  "colour is used";
      if (std::find(world.warnings.begin(), world.warnings.end(), missing) == world.warnings.end())
        world.warnings.push_back(missing);
      continue;
    }
    world.materials[k].maps.diffuse = {texture, ref->sampler, ref->scale, ref->offset,
                                       ref->image.filename().string()};
  }
}

}  // namespace phong::web
