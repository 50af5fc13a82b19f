// One decode per file, whatever the number of materials that name it; an sRGB reading of a file
// is its own entry, made from the linear one (the same picture, its mip chain built again).
#include "phong/texture/texture.hpp"

#include <string>

namespace phong {
namespace {

using Entry = Result<std::shared_ptr<const Texture>>;

Entry entry_of(Result<Texture> texture) {
  return texture ? Entry(std::make_shared<const Texture>(std::move(texture).value()))
                 : Entry(texture.error());
}

// After a NUL, which no path or embedded image's name holds: no file's key can equal it.
std::string suffix_of(ColorEncoding encoding) {
  return encoding == ColorEncoding::srgb ? std::string(1, '\0') + "srgb" : std::string();
}

}  // namespace

Entry TextureCache::linear_entry(const std::string& key, const std::function<Entry()>& make) {
  auto found = entries_.find(key);
  if (found != entries_.end()) return found->second;
  return entries_.emplace(key, make()).first->second;
}

Entry TextureCache::encoded_entry(const std::string& key, ColorEncoding encoding,
                                  const std::function<Entry()>& make) {
  const Entry linear = linear_entry(key, make);
  if (encoding == ColorEncoding::linear || !linear) return linear;
  const std::string encoded_key = key + suffix_of(encoding);
  auto found = entries_.find(encoded_key);
  if (found != entries_.end()) return found->second;
  return entries_
      .emplace(encoded_key,
               Entry(std::make_shared<const Texture>(with_encoding(*linear.value(), encoding))))
      .first->second;
}

Entry TextureCache::load(const std::filesystem::path& path, ColorEncoding encoding) {
  std::error_code ec;
  std::filesystem::path key = std::filesystem::weakly_canonical(path, ec);
  if (ec) key = path.lexically_normal();
  const std::lock_guard<std::mutex> lock(mutex_);
  return encoded_entry(key.string(), encoding, [&]() -> Entry {
    if (source_) return source_(path);
    return entry_of(load_texture(path));
  });
}

Entry TextureCache::load_embedded(const std::string& name, std::span<const std::uint8_t> bytes,
                                  ColorEncoding encoding) {
  const std::lock_guard<std::mutex> lock(mutex_);
  // The key cannot be a file's: those are canonical paths, this one has a '#'.
  return encoded_entry("embedded:" + name, encoding,
                       [&] { return entry_of(decode_texture(bytes, name)); });
}

std::size_t TextureCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

}  // namespace phong
