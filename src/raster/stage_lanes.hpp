// What the stage formulas (project.hpp, planes.hpp, coverage.hpp) need of a lane type beyond
// its arithmetic: each formula is written once over plain scalars (float, double, int64: one
// vertex, pixel or sample, as the probe and the clipping path use them) and over GCC vector
// types of the same elements (the lane kernels' groups), and reads the same for both.
//
// Everything here and in those headers lives in the target's namespace (PHONG_SIMD_TARGET, as
// in phong/math/lanes.hpp: `generic` outside the per-target kernel builds), so a formula
// instantiated by code built for AVX-512 is a symbol of its own and never the copy that
// baseline code links to.
#pragma once

#include "phong/math/lanes.hpp"

#include <type_traits>

namespace phong::raster::PHONG_SIMD_TARGET {

// Each element of v as To's element type: To(v) for a scalar, the vector conversion for lanes
// (both truncate toward zero from floating point, as C++ conversions do).
template <class To, class From>
inline To convert(const From& v) {
  if constexpr (std::is_arithmetic_v<From>)
    return To(v);
  else
    return __builtin_convertvector(v, To);
}

}  // namespace phong::raster::PHONG_SIMD_TARGET
