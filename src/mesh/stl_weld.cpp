#include "stl_weld.hpp"
#include "vertex_welder.hpp"

#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>

#include <sys/mman.h>

namespace phong::mesh_detail {

namespace {

// MurmurHash3's 64-bit finaliser over the three words: the table's low bits and the recent
// cache's high bits depend on every bit of the position.
std::uint64_t hash_of(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  std::uint64_t h = (x | std::uint64_t(y) << 32) ^ (std::uint64_t(z) * 0x9e3779b97f4a7c15ull);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}

}  // namespace

void StlWelder::FreeSlots::operator()(Slot* slots) const { std::free(slots); }

// The table is looked up at random: in 2 MiB pages where the system has them, a look-up misses
// the TLB far less often (a 10M-triangle file's table is 128 MiB).
StlWelder::Slots StlWelder::empty_slots(std::size_t count) {
  constexpr std::size_t kHugePage = std::size_t(2) << 20;
  const std::size_t bytes = (count * sizeof(Slot) + kHugePage - 1) / kHugePage * kHugePage;
  void* memory = std::aligned_alloc(kHugePage, bytes);
  if (!memory) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(memory, bytes, MADV_HUGEPAGE);
#endif
  Slot* slots = static_cast<Slot*>(memory);
  std::uninitialized_fill_n(slots, count, Slot{});
  return Slots(slots);
}

StlWelder::StlWelder(std::size_t expected_vertices) : recent_(std::size_t(1) << kRecentBits) {
  std::size_t slots = 1024;
  while (3 * slots < 4 * expected_vertices) slots *= 2;
  slots_ = empty_slots(slots);
  slot_count_ = slots;
}

std::uint32_t StlWelder::find_or_add(std::vector<Vec3>& positions, const Vec3& p) {
  const std::uint32_t x = weld_bits(p.x), y = weld_bits(p.y), z = weld_bits(p.z);
  const std::uint64_t hash = hash_of(x, y, z);
  Slot& recent = recent_[hash >> (64 - kRecentBits)];
  if (recent.index != kEmpty && recent.x == x && recent.y == y && recent.z == z)
    return recent.index;
  if (4 * (count_ + 1) > 3 * slot_count_) grow();
  const std::size_t mask = slot_count_ - 1;
  for (std::size_t s = hash & mask;; s = (s + 1) & mask) {
    Slot& slot = slots_[s];
    if (slot.index == kEmpty) {
      slot = {x, y, z, std::uint32_t(positions.size())};
      positions.push_back(p);
      ++count_;
      return (recent = slot).index;
    }
    if (slot.x == x && slot.y == y && slot.z == z) return (recent = slot).index;
  }
}

void StlWelder::prefetch(const Vec3& p) const {
  const std::uint32_t x = weld_bits(p.x), y = weld_bits(p.y), z = weld_bits(p.z);
  const std::uint64_t hash = hash_of(x, y, z);
  const Slot& recent = recent_[hash >> (64 - kRecentBits)];
  if (recent.index != kEmpty && recent.x == x && recent.y == y && recent.z == z) return;
  __builtin_prefetch(&slots_[hash & (slot_count_ - 1)]);
}

void StlWelder::grow() {
  const Slots old = std::move(slots_);
  const std::size_t old_count = slot_count_;
  slot_count_ *= 2;
  slots_ = empty_slots(slot_count_);
  const std::size_t mask = slot_count_ - 1;
  for (std::size_t i = 0; i < old_count; ++i) {
    const Slot& kept = old[i];
    if (kept.index == kEmpty) continue;
    std::size_t s = hash_of(kept.x, kept.y, kept.z) & mask;
    while (slots_[s].index != kEmpty) s = (s + 1) & mask;
    slots_[s] = kept;
  }
}

}  // namespace phong::mesh_detail
