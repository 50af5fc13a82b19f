// A check of a PNG file's chunk structure before libpng reads it: untrusted files (`phong
// compare`'s, textures) never make libpng allocate more than the file could hold.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phong {

// libpng allocates the length a chunk claims before it reads the chunk, so a file of 45 bytes
// whose zTXt chunk claimed 2 GB made it allocate 2 GB (found by the png fuzz target). Every
// chunk up to IEND must fit in the bytes after it, which bounds each allocation by the file's
// size. The problem, worded for "NAME: cannot read as PNG: ...", or nothing; a file that is not
// a PNG, or ends between chunks, is left to libpng.
std::optional<std::string> find_png_chunk_past_the_end(std::span<const std::uint8_t> bytes);

// The file without its colour-space chunks (gAMA, cHRM, sRGB, iCCP), or nothing when it has none:
// libpng's simplified reader converts a file's values by them (an sRGB 16-bit file is read as
// linear light through a 2.2 power), where phong's reader gives the stored values. For a file
// find_png_chunk_past_the_end found whole.
std::optional<std::vector<std::uint8_t>> without_color_chunks(std::span<const std::uint8_t> bytes);

}  // namespace phong
