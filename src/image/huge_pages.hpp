// Transparent huge pages for a buffer about to be filled (pixel_memory.cpp: on this project's VM
// a first touch of a 4 KiB page costs about 16 us).
#pragma once

#include <cstddef>

namespace phong {

// Asks for huge pages on the whole 2 MiB pages inside [p, p + bytes), before they are first
// touched. Only advice: where the system has none to give (or is not Linux), nothing changes.
void advise_huge_pages(void* p, std::size_t bytes) noexcept;

}  // namespace phong
