// Images the page was given with a model, decoded by the browser (RGBA8, top row first), and the
// step that gives a built world's materials the textures their maps name. The web build reads no
// image files (PHONG_IMAGE_CODECS is OFF), so build_world leaves every map empty with a warning;
// attach_dropped_images then fills each map from the image of the same file name.
#pragma once

#include "phong/scene/world.hpp"
#include "phong/texture/texture.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace phong::web {

class DroppedImages {
 public:
  // An image as the browser decoded it: width x height RGBA8 pixels, top row first. The file's
  // own channel count is unknown here (canvas gives RGBA): an image whose alpha is 255 throughout
  // is taken as RGB. An image of the same name (in any letter case) is replaced.
  std::optional<Error> add(const std::string& file_name, int width, int height,
                           std::span<const std::uint8_t> rgba_top_first);
  void clear() { by_name_.clear(); }
  std::size_t size() const { return by_name_.size(); }

  // The image a map names: matched by file name alone, in any letter case (the folders of a
  // map's path are those of the machine that wrote the MTL; the page has only file names).
  std::shared_ptr<const Texture> find(const std::filesystem::path& image) const;

 private:
  std::map<std::string, std::shared_ptr<const Texture>> by_name_;  // lower-case file name
};

// Resolves the maps of a world that build_world made from scene, reading each map's reference
// where build_world did (the scene's named material, else the model file's MTL material, both
// in build_world's order; files must hold the scene's model files, as prepare_scene left them).
// A map whose image was given gets its texture, and build_world's "cannot read" warning for it
// is dropped; a map whose image was not given keeps the material's colour, with a warning that
// names the map's line and the image.
void attach_dropped_images(const Scene& scene, const MeshLimits& limits, MeshFiles& files,
                           const DroppedImages& images, World& world);

}  // namespace phong::web
