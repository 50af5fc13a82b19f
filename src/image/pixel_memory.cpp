// Memory for large pixel buffers, in 2 MiB transparent huge pages where Linux allows them on
// request: a first touch of each 4 KiB page is a page fault, and a 1920x1080 float image has
// about 6,100 of them, against 13 huge pages (docs/performance.md, "End to end").
#include "phong/image/image.hpp"

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace phong {

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

std::size_t rounded_to_huge_pages(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

// From 1 MiB, where the system has huge pages to ask for (at most half of the last huge page is
// left unused); elsewhere (WebAssembly) every buffer is an ordinary allocation.
bool is_large_pixel_buffer(std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  return bytes >= kHugePage / 2;
#else
  (void)bytes;
  return false;
#endif
}

void* allocate_large_pixel_buffer(std::size_t bytes) {
  const std::size_t size = rounded_to_huge_pages(bytes);
  void* p = std::aligned_alloc(kHugePage, size);
#if defined(__cpp_exceptions)
  if (!p) throw std::bad_alloc();
#else
  if (!p) std::abort();  // what operator new does without exceptions
#endif
  advise_huge_pages(p, size);
  return p;
}

void advise_huge_pages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

void free_large_pixel_buffer(void* p) noexcept { std::free(p); }

}  // namespace phong
