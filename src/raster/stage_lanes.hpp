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

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

namespace phong::raster::PHONG_SIMD_TARGET {

// Each element of v as To's element type: To(v) for a scalar, the vector conversion for lanes
// (both truncate toward zero from floating point, as C++ conversions do).
template <class To, class From>
inline To convert(const From& v) {
  if constexpr (std::is_arithmetic_v<From>) {
    return To(v);
  } else {
#if defined(__wasm_simd128__)
    // 4 doubles to 4 floats and back: LLVM 14 converts these lane by lane on WebAssembly (the
    // depth of every group of samples in the coverage kernel); its two-lane instructions
    // round the same way (IEEE, to nearest), two lanes at a time.
    using FromElement = std::remove_cvref_t<decltype(v[0])>;
    using ToElement = std::remove_cvref_t<decltype(To{}[0])>;
    constexpr bool four = sizeof(From) / sizeof(FromElement) == 4;
    if constexpr (four && std::is_same_v<FromElement, double> && std::is_same_v<ToElement, float>) {
      v128_t half[2];
      __builtin_memcpy(half, &v, sizeof half);
      const v128_t joined = wasm_i32x4_shuffle(wasm_f32x4_demote_f64x2_zero(half[0]),
                                               wasm_f32x4_demote_f64x2_zero(half[1]), 0, 1, 4, 5);
      To out;
      __builtin_memcpy(&out, &joined, sizeof out);
      return out;
    } else if constexpr (four && std::is_same_v<FromElement, float> &&
                         std::is_same_v<ToElement, double>) {
      v128_t floats;
      __builtin_memcpy(&floats, &v, sizeof floats);
      const v128_t half[2] = {
          wasm_f64x2_promote_low_f32x4(floats),
          wasm_f64x2_promote_low_f32x4(wasm_i32x4_shuffle(floats, floats, 2, 3, 2, 3))};
      To out;
      __builtin_memcpy(&out, half, sizeof out);
      return out;
    } else
#endif
      return __builtin_convertvector(v, To);
  }
}

}  // namespace phong::raster::PHONG_SIMD_TARGET
