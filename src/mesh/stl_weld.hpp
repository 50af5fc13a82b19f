// Welds a binary STL's corners as they are read, by weld_identical_positions' rule: a corner is
// the kept position with its bits (-0 as 0), or a new one appended, so vertices are numbered in
// the order they first appear. Specialised for positions alone, which is all an STL has: each
// slot of the open-addressing table holds the position's bits beside its index, so a look-up
// touches one cache line, where VertexWelder's index-only slots need a second miss in the kept
// positions.
#pragma once

#include "phong/math/vec.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace phong::mesh_detail {

class StlWelder {
 public:
  // expected_vertices: how many distinct positions to size the table for (it grows past them).
  explicit StlWelder(std::size_t expected_vertices = 0);

  // The index in positions of the kept position with p's bits, appending p when there is none.
  std::uint32_t find_or_add(std::vector<Vec3>& positions, const Vec3& p);

  // Starts fetching the table slot where find_or_add will look for p: called for the corners of
  // a few triangles ahead, their cache misses overlap instead of coming one by one.
  void prefetch(const Vec3& p) const;

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  struct Slot {
    std::uint32_t x = 0, y = 0, z = 0;
    std::uint32_t index = kEmpty;
  };
  static constexpr int kRecentBits = 14;
  struct FreeSlots {
    void operator()(Slot* slots) const;
  };
  using Slots = std::unique_ptr<Slot[], FreeSlots>;
  static Slots empty_slots(std::size_t count);
  void grow();
  Slots slots_;  // slot_count_ of them, a power of two, at most three quarters full
  std::size_t slot_count_ = 0;
  std::size_t count_ = 0;
  // The vertices found last, by the hash's top kRecentBits bits: files list neighbouring
  // triangles near each other, so most corners are found here, in the cache.
  std::vector<Slot> recent_;
};

}  // namespace phong::mesh_detail
