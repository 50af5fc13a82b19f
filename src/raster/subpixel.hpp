// The rasterizer's fixed point: screen positions are multiples of 1/256 pixel, so edge functions
// are exact integers (the fill rule holds exactly) and a position fits 32 bits in an image of
// at most kMaxImageSide pixels a side (2^24 sub-pixels).
#pragma once

#include "phong/raster/render.hpp"

#include <cstdint>

namespace phong::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = std::int64_t(1) << kSubpixelBits;
static_assert(std::int64_t(kMaxImageSide) * kSubpixel <= std::int64_t(1) << 24,
              "the edge setup's bit budget (TriangleSetup) assumes 2^24 sub-pixels a side");

}  // namespace phong::raster
