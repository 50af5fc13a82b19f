// Images the page was given with a model, decoded by the browser (RGBA8, top row first), as the
// source of build_world's textures: the web build reads no image files (PHONG_IMAGE_CODECS is
// OFF), so each map takes the image of the same file name.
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

  // A cache whose images are these (a copy of them), for build_world: a map finds the image
  // of its path's file name, in any letter case (the folders of a map's path are those of the
  // machine that wrote the MTL; the page has only file names). A map whose image was not given
  // keeps its material's colour, with build_world's warning naming the map's line and the image.
  TextureCache texture_cache() const;

 private:
  std::map<std::string, std::shared_ptr<const Texture>> by_name_;  // lower-case file name
};

}  // namespace phong::web
