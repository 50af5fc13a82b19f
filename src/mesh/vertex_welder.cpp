#include "vertex_welder.hpp"

#include <cstring>

namespace phong::mesh_detail {

namespace {

// MurmurHash3's 64-bit finaliser, after each word: the table's low bits and the cache's high
// bits then depend on every bit of the vertex.
std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}

template <class Key>
std::uint64_t hash_of(const Key& k) {
  std::uint64_t h = mix(k[0] | std::uint64_t(k[1]) << 32);
  h = mix(h ^ (k[2] | std::uint64_t(k[3]) << 32));
  return mix(h ^ k[4]);
}

template <class Key>
Key key_of(const Vec3& p, const Vec2& uv) {
  return {weld_bits(p.x), weld_bits(p.y), weld_bits(p.z), weld_bits(uv.x), weld_bits(uv.y)};
}

}  // namespace

VertexWelder::VertexWelder(std::size_t expected_vertices) : recent_(std::size_t(1) << kRecentBits) {
  std::size_t slots = 1024;
  while (slots < 2 * expected_vertices) slots *= 2;
  slots_.assign(slots, kEmpty);
}

std::uint32_t VertexWelder::find_or_add(const std::vector<Vec3>& positions,
                                        const std::vector<Vec2>& uvs, const Vec3& p,
                                        const Vec2& uv) {
  const Key key = key_of<Key>(p, uv);
  const std::uint64_t hash = hash_of(key);
  Recent& recent = recent_[hash >> (64 - kRecentBits)];
  if (recent.index != kEmpty && recent.key == key) return recent.index;
  recent = {key, find_or_add_in_table(positions, uvs, key, hash)};
  return recent.index;
}

void VertexWelder::prefetch(const Vec3& p, const Vec2& uv) const {
  const std::uint64_t hash = hash_of(key_of<Key>(p, uv));
  if (recent_[hash >> (64 - kRecentBits)].key == key_of<Key>(p, uv)) return;
  __builtin_prefetch(&slots_[hash & (slots_.size() - 1)]);
}

std::uint32_t VertexWelder::find_or_add_in_table(const std::vector<Vec3>& positions,
                                                 const std::vector<Vec2>& uvs, const Key& key,
                                                 std::uint64_t hash) {
  if (2 * (count_ + 1) > slots_.size()) grow(positions, uvs);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = hash & mask;; s = (s + 1) & mask) {
    const std::uint32_t kept = slots_[s];
    if (kept == kEmpty) {
      ++count_;
      return slots_[s] = std::uint32_t(positions.size());
    }
    if (key_of<Key>(positions[kept], uvs.empty() ? Vec2{} : uvs[kept]) == key) return kept;
  }
}

void VertexWelder::grow(const std::vector<Vec3>& positions, const std::vector<Vec2>& uvs) {
  std::vector<std::uint32_t> old = std::move(slots_);
  slots_.assign(2 * old.size(), kEmpty);
  const std::size_t mask = slots_.size() - 1;
  for (std::uint32_t kept : old) {
    if (kept == kEmpty) continue;
    std::size_t s = hash_of(key_of<Key>(positions[kept], uvs.empty() ? Vec2{} : uvs[kept])) & mask;
    while (slots_[s] != kEmpty) s = (s + 1) & mask;
    slots_[s] = kept;
  }
}

}  // namespace phong::mesh_detail
