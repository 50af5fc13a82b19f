#include "process_memory.hpp"

#include "phong/image/image.hpp"

#include <cstdlib>  // also defines __GLIBC__ where the C library is glibc

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace phong::cli {

void use_huge_page_heap() {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kStep = std::size_t(64) << 20, kHugePage = std::size_t(2) << 20;
  // One arena: per-thread arenas are separate mappings that the advice below would not cover.
  mallopt(M_ARENA_MAX, 1);
  // Blocks up to 32 MiB (glibc's largest threshold) come from the heap, not from mappings of
  // their own; the heap grows a step at a time and is not given back on free (the process is
  // short).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TOP_PAD, int(kStep));
  mallopt(M_TRIM_THRESHOLD, int(4 * kStep));
  // Grow the heap by one step now, then advise huge pages on all of what lies ahead of it. Only
  // advice: where the system has no huge pages to give, the heap works as before.
  void* probe = std::malloc(kHugePage);
  if (!probe) return;
  advise_huge_pages(probe, std::size_t(static_cast<char*>(sbrk(0)) - static_cast<char*>(probe)));
  std::free(probe);
#endif
}

}  // namespace phong::cli
