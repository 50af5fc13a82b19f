// One decode per file, whatever the number of materials that name it.
#include "phong/texture/texture.hpp"

namespace phong {

Result<std::shared_ptr<const Texture>> TextureCache::load(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path key = std::filesystem::weakly_canonical(path, ec);
  if (ec) key = path.lexically_normal();
  const std::lock_guard<std::mutex> lock(mutex_);
  auto found = entries_.find(key.string());
  if (found != entries_.end()) return found->second;
  if (source_) return entries_.emplace(key.string(), source_(path)).first->second;
  Result<Texture> loaded = load_texture(path);
  Result<std::shared_ptr<const Texture>> entry =
      loaded ? Result<std::shared_ptr<const Texture>>(
                   std::make_shared<const Texture>(std::move(loaded).value()))
             : Result<std::shared_ptr<const Texture>>(loaded.error());
  entries_.emplace(key.string(), entry);
  return entry;
}

Result<std::shared_ptr<const Texture>> TextureCache::load_embedded(
    const std::string& name, std::span<const std::uint8_t> bytes) {
  const std::lock_guard<std::mutex> lock(mutex_);
  // The key cannot be a file's: those are canonical paths, this one has a '#'.
  const std::string key = "embedded:" + name;
  auto found = entries_.find(key);
  if (found != entries_.end()) return found->second;
  Result<Texture> decoded = decode_texture(bytes, name);
  Result<std::shared_ptr<const Texture>> entry =
      decoded ? Result<std::shared_ptr<const Texture>>(
                    std::make_shared<const Texture>(std::move(decoded).value()))
              : Result<std::shared_ptr<const Texture>>(decoded.error());
  return entries_.emplace(key, entry).first->second;
}

std::size_t TextureCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

}  // namespace phong
