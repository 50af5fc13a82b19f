#include "dropped_images.hpp"

#include <algorithm>
#include <cctype>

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

TextureCache DroppedImages::texture_cache() const {
  return TextureCache(
      [images =
           by_name_](const std::filesystem::path& image) -> Result<std::shared_ptr<const Texture>> {
        auto it = images.find(file_name_key(image.generic_string()));
        if (it == images.end())
          return Error{image.filename().string() + ": not among the images opened"};
        return it->second;
      });
}

}  // namespace phong::web
