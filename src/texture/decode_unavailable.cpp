// The build without image codecs (WebAssembly: the browser decodes images and hands RGBA8 to
// make_texture): texture files are refused with a reason.
#include "phong/texture/texture.hpp"

namespace phong {

Result<Texture> decode_texture(std::span<const std::uint8_t>, const std::string& name) {
  return Error{name + ": this build reads no texture files (PHONG_IMAGE_CODECS is OFF)"};
}

Result<Texture> load_texture(const std::filesystem::path& path) {
  return decode_texture({}, path.string());
}

}  // namespace phong
