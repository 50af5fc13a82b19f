// The 8-bit conversion of a linear colour channel, written once for scalar floats and for SIMD
// lanes (GCC vector types): clamped to [0, 1], NaN (a bug upstream) to 0, then v * 255 + 0.5,
// as OpenGL rounds; the caller truncates (a float's cast, or a conversion of lanes), so the
// result is the nearest level. Every path that writes 8-bit colours goes through it, so they
// all give the same bytes.
#pragma once

namespace phong {

// static: each file keeps its own copy, compiled for its own instruction set. The raster lane
// kernels are built once per SIMD target, and an AVX-512 copy must never be the one that
// baseline code links to.
template <class Floats>
static inline Floats unorm8_scaled(Floats v) {
  const Floats zero{}, one = zero + 1.0f;
  // v > 0 is false for NaN, so NaN becomes 0 and the truncation is never undefined.
  Floats c = v > zero ? v : zero;
  c = c < one ? c : one;
  return c * 255.0f + 0.5f;
}

}  // namespace phong
