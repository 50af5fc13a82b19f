// Finds the vertex with a position's and uv's bits among those already kept (-0 as 0), for
// weld_identical_positions (the binary STL reader has its own, stl_weld.hpp, whose slots hold
// the positions too, by the same rule). An open-addressing
// table of indices into the kept arrays (4 to 16 bytes a vertex, where a node-based map takes
// about 60, and no allocation per vertex), behind a small cache of the vertices found last:
// files list neighbouring triangles near each other, so most corners are found there without
// the two cache misses of a big table (its slot, then the kept position).
#pragma once

#include "phong/math/vec.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace phong::mesh_detail {

// The bits a coordinate is welded by: its own, with -0 as 0 (the two compare equal, and a file
// may write either for one vertex).
inline std::uint32_t weld_bits(float x) {
  x = x == 0 ? 0.0f : x;
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

class VertexWelder {
 public:
  // expected_vertices: how many distinct vertices to size the table for (it grows past them).
  explicit VertexWelder(std::size_t expected_vertices = 0);

  // The index among positions (and uvs, empty or one per position) of a vertex with p's and uv's
  // bits; positions.size() when there is none: the caller then appends it, so that index is
  // the new vertex's before the next call.
  std::uint32_t find_or_add(const std::vector<Vec3>& positions, const std::vector<Vec2>& uvs,
                            const Vec3& p, const Vec2& uv);

  // Starts fetching the table slot where find_or_add will look for p and uv: called for the
  // corners of a few triangles ahead, their cache misses overlap instead of coming one by one.
  void prefetch(const Vec3& p, const Vec2& uv) const;

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  using Key = std::array<std::uint32_t, 5>;  // the bits of x, y, z, s, t
  struct Recent {
    Key key{};
    std::uint32_t index = kEmpty;
  };
  static constexpr int kRecentBits = 14;
  std::uint32_t find_or_add_in_table(const std::vector<Vec3>& positions,
                                     const std::vector<Vec2>& uvs, const Key& key,
                                     std::uint64_t hash);
  void grow(const std::vector<Vec3>& positions, const std::vector<Vec2>& uvs);
  std::vector<std::uint32_t> slots_;  // kEmpty or an index; size a power of two
  std::size_t count_ = 0;
  std::vector<Recent> recent_;  // by the hash's top kRecentBits bits
};

}  // namespace phong::mesh_detail
