// Lane types: N floats worked on as one value, so a formula written once over a lane type F runs
// for one point (F = float, plain scalar code) and for N pixels at once (F = Lanes<N>, SIMD).
// Built on GCC/Clang vector extensions; only sqrt and "any lane set" use the target's own
// instruction (SSE, AVX, AVX-512, WebAssembly SIMD). Every operation is IEEE-exact (no
// approximate reciprocals, no fused multiply-add), so each lane computes bit for bit what the
// scalar code computes for that point, on every target.
#pragma once

#include "phong/math/fast_pow.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <immintrin.h>
#endif
#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

namespace phong {

// The one-lane forms of the lane operations: a mask is a bool. select is always inlined: the
// SIMD kernels call it, and an out-of-line copy compiled for their instruction set must never
// be the one other files link to.
[[gnu::always_inline]] inline float select(bool mask, float a, float b) { return mask ? a : b; }
inline bool any(bool mask) { return mask; }
inline bool all(bool mask) { return mask; }
inline bool both(bool a, bool b) { return a && b; }

// Each instruction set gets its own namespace: code built for AVX-512 must never be what an
// SSE-only build links against (one definition rule across the per-target object files).
#ifndef PHONG_SIMD_TARGET
#define PHONG_SIMD_TARGET generic
#endif
namespace simd::PHONG_SIMD_TARGET {

// The raw vectors of N lanes of each element type the lanes and the rasterizer's stages work
// in: float and double (attributes, depth, the exact-integer setup), 32- and 64-bit integers
// (edge functions in fixed point, the masks of float and double comparisons), unsigned 32-bit
// (triangle ids) and bytes (4 N of them: N packed 8-bit colours). N is also 2 for the vertex
// stage and setup, which work half a register of doubles at a time.
template <int N>
struct LaneVectors {
  typedef float Float __attribute__((vector_size(4 * N)));
  typedef double Double __attribute__((vector_size(8 * N)));
  typedef std::int32_t Int32 __attribute__((vector_size(4 * N)));
  typedef std::uint32_t Uint32 __attribute__((vector_size(4 * N)));
  typedef std::int64_t Int64 __attribute__((vector_size(8 * N)));
  typedef std::uint8_t Bytes __attribute__((vector_size(4 * N)));
};

// The vectors Lanes<N> and Mask<N> hold.
template <int N>
struct RawVectors {
  using Float = typename LaneVectors<N>::Float;
  using Int = typename LaneVectors<N>::Int32;
};

template <int N>
struct Mask {
  using Raw = typename RawVectors<N>::Int;
  Raw v;
  friend Mask operator&(Mask a, Mask b) { return {a.v & b.v}; }
  friend Mask operator|(Mask a, Mask b) { return {a.v | b.v}; }
  friend Mask operator!(Mask a) { return {~a.v}; }
  friend Mask both(Mask a, Mask b) { return {a.v & b.v}; }
  friend bool any(Mask m) {
#if defined(__AVX512F__)
    if constexpr (N == 16) return _mm512_test_epi32_mask(__m512i(m.v), __m512i(m.v)) != 0;
#endif
#if defined(__AVX__)
    if constexpr (N == 8) return _mm256_movemask_ps(__m256(m.v)) != 0;
#endif
#if defined(__SSE2__)
    if constexpr (N == 4) return _mm_movemask_ps(__m128(m.v)) != 0;
#endif
#if defined(__wasm_simd128__)
    if constexpr (N == 4) return wasm_v128_any_true(v128_t(m.v));
#endif
    int bits = 0;
    for (int i = 0; i < N; ++i) bits |= m.v[i];
    return bits != 0;
  }
  friend bool all(Mask m) { return !any(!m); }
  bool operator[](int i) const { return v[i] != 0; }
};

template <int N>
struct Lanes {
  using Raw = typename RawVectors<N>::Float;
  static constexpr int kCount = N;
  Raw v;

  Lanes() : v(Raw{}) {}
  // Broadcast; implicit, so formulas read 2 * x. Each lane is s itself: Raw{} + s would be an
  // addition the compiler must keep (0 + -0 is +0), one more operation on every broadcast of a
  // value known only at run time (a light's colour, its position).
  Lanes(float s) : v(splat(s, std::make_integer_sequence<int, N>{})) {}
  explicit Lanes(Raw raw) : v(raw) {}

  template <int... kLane>
  static Raw splat(float s, std::integer_sequence<int, kLane...>) {
    return Raw{((void)kLane, s)...};
  }

  static Lanes load(const float* p) {
    Lanes out;
    std::memcpy(&out.v, p, sizeof out.v);
    return out;
  }
  void store(float* p) const { std::memcpy(p, &v, sizeof v); }
  float operator[](int i) const { return v[i]; }

  friend Lanes operator+(Lanes a, Lanes b) { return Lanes(a.v + b.v); }
  friend Lanes operator-(Lanes a, Lanes b) { return Lanes(a.v - b.v); }
  friend Lanes operator*(Lanes a, Lanes b) { return Lanes(a.v * b.v); }
  friend Lanes operator/(Lanes a, Lanes b) { return Lanes(a.v / b.v); }
  friend Lanes operator-(Lanes a) { return Lanes(-a.v); }
  friend Lanes& operator+=(Lanes& a, Lanes b) { return a = a + b; }
  friend Lanes& operator-=(Lanes& a, Lanes b) { return a = a - b; }
  friend Lanes& operator*=(Lanes& a, Lanes b) { return a = a * b; }
  friend Lanes& operator/=(Lanes& a, Lanes b) { return a = a / b; }
  friend Mask<N> operator<(Lanes a, Lanes b) { return {a.v < b.v}; }
  friend Mask<N> operator<=(Lanes a, Lanes b) { return {a.v <= b.v}; }
  friend Mask<N> operator>(Lanes a, Lanes b) { return {a.v > b.v}; }
  friend Mask<N> operator>=(Lanes a, Lanes b) { return {a.v >= b.v}; }
  friend Mask<N> operator==(Lanes a, Lanes b) { return {a.v == b.v}; }
  friend Mask<N> operator!=(Lanes a, Lanes b) { return {a.v != b.v}; }

  // mask ? a : b per lane, as bits: exact for every value, NaN included.
  friend Lanes select(Mask<N> mask, Lanes a, Lanes b) {
    using Bits = typename RawVectors<N>::Int;
    Bits bits = (mask.v & Bits(a.v)) | (~mask.v & Bits(b.v));
    return Lanes(Raw(bits));
  }

  friend Lanes sqrt(Lanes a) {
#if defined(__AVX512F__)
    if constexpr (N == 16)
      return Lanes(Raw(_mm512_maskz_sqrt_ps(
          0xffff, __m512(a.v))));  // not _mm512_sqrt_ps: GCC 12 warns about its undefined source
#endif
#if defined(__AVX__)
    if constexpr (N == 8) return Lanes(Raw(_mm256_sqrt_ps(__m256(a.v))));
#endif
#if defined(__SSE2__)
    if constexpr (N == 4) return Lanes(Raw(_mm_sqrt_ps(__m128(a.v))));
#endif
#if defined(__wasm_simd128__)
    if constexpr (N == 4) return Lanes(Raw(wasm_f32x4_sqrt(v128_t(a.v))));
#endif
    for (int i = 0; i < N; ++i) a.v[i] = std::sqrt(a.v[i]);
    return a;
  }

  friend Lanes fast_pow(Lanes x, float f) { return Lanes(phong::fast_pow(x.v, f)); }
  friend Lanes power_per_lane(Lanes x, Lanes f) { return Lanes(phong::power_per_lane(x.v, f.v)); }
  friend Lanes blinn_power_per_lane(Lanes cosine, Lanes squared_cosine, Lanes f) {
    return Lanes(phong::blinn_power_per_lane(cosine.v, squared_cosine.v, f.v));
  }
};

// Two groups of lanes worked on side by side as one value of twice the lanes: AVX2 runs the
// lighting kernel 16 pixels at a time as two registers, so that each long chain of the
// equation (square root, division, the powers) has a second, independent one to overlap with.
// (GCC's own 16-lane vectors on AVX2 are several times slower: they go through memory.)
template <class M>
struct MaskPair {
  M low, high;
  friend MaskPair operator&(MaskPair a, MaskPair b) { return {a.low & b.low, a.high & b.high}; }
  friend MaskPair operator|(MaskPair a, MaskPair b) { return {a.low | b.low, a.high | b.high}; }
  friend MaskPair operator!(MaskPair a) { return {!a.low, !a.high}; }
  friend MaskPair both(MaskPair a, MaskPair b) { return a & b; }
  friend bool any(MaskPair m) { return any(m.low | m.high); }
  friend bool all(MaskPair m) { return all(m.low & m.high); }
};

template <class L>
struct LanePair {
  static constexpr int kHalf = L::kCount;
  static constexpr int kCount = 2 * kHalf;
  using Mask = MaskPair<decltype(L{} < L{})>;
  L low, high;

  LanePair() = default;
  LanePair(float s) : low(s), high(s) {}  // broadcast; implicit, as Lanes'
  LanePair(L l, L h) : low(l), high(h) {}

  static LanePair load(const float* p) { return {L::load(p), L::load(p + kHalf)}; }
  void store(float* p) const {
    low.store(p);
    high.store(p + kHalf);
  }
  float operator[](int i) const { return i < kHalf ? low[i] : high[i - kHalf]; }

  friend LanePair operator+(LanePair a, LanePair b) { return {a.low + b.low, a.high + b.high}; }
  friend LanePair operator-(LanePair a, LanePair b) { return {a.low - b.low, a.high - b.high}; }
  friend LanePair operator*(LanePair a, LanePair b) { return {a.low * b.low, a.high * b.high}; }
  friend LanePair operator/(LanePair a, LanePair b) { return {a.low / b.low, a.high / b.high}; }
  friend LanePair operator-(LanePair a) { return {-a.low, -a.high}; }
  friend LanePair& operator+=(LanePair& a, LanePair b) { return a = a + b; }
  friend LanePair& operator-=(LanePair& a, LanePair b) { return a = a - b; }
  friend LanePair& operator*=(LanePair& a, LanePair b) { return a = a * b; }
  friend LanePair& operator/=(LanePair& a, LanePair b) { return a = a / b; }
  friend Mask operator<(LanePair a, LanePair b) { return {a.low < b.low, a.high < b.high}; }
  friend Mask operator<=(LanePair a, LanePair b) { return {a.low <= b.low, a.high <= b.high}; }
  friend Mask operator>(LanePair a, LanePair b) { return {a.low > b.low, a.high > b.high}; }
  friend Mask operator>=(LanePair a, LanePair b) { return {a.low >= b.low, a.high >= b.high}; }
  friend Mask operator==(LanePair a, LanePair b) { return {a.low == b.low, a.high == b.high}; }
  friend Mask operator!=(LanePair a, LanePair b) { return {a.low != b.low, a.high != b.high}; }
  friend LanePair select(Mask m, LanePair a, LanePair b) {
    return {select(m.low, a.low, b.low), select(m.high, a.high, b.high)};
  }
  friend LanePair sqrt(LanePair a) { return {sqrt(a.low), sqrt(a.high)}; }
  friend LanePair fast_pow(LanePair x, float f) {
    return {fast_pow(x.low, f), fast_pow(x.high, f)};
  }
  friend LanePair power_per_lane(LanePair x, LanePair f) {
    return {power_per_lane(x.low, f.low), power_per_lane(x.high, f.high)};
  }
  friend LanePair blinn_power_per_lane(LanePair cosine, LanePair squared_cosine, LanePair f) {
    return {blinn_power_per_lane(cosine.low, squared_cosine.low, f.low),
            blinn_power_per_lane(cosine.high, squared_cosine.high, f.high)};
  }
};

}  // namespace simd::PHONG_SIMD_TARGET

// The mask type that comparing two F gives: bool for float.
template <class F>
using MaskOf = decltype(F{} < F{});

template <class F>
inline constexpr bool kIsOneLane = std::is_same_v<F, float>;

}  // namespace phong
