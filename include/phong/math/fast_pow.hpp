// x^f for x in [0, 1] and an exponent f > 0 (the specular and spot exponents the squaring path
// does not take), as 2^(f log2 x) with polynomials: one formula for a float and for GCC vectors
// of floats, so every lane of every SIMD target gives the bits the one-point code gives.
// Error against pow in double (docs/lighting.md, "Powers"; fast_pow_test.cpp): at most
// 2 + 3.3 |log2 x^f| ulps (the rounding of f log2 x grows with it), 2.2 ulps for results from
// 0.5 to 1, 292 ulps at most for a normal result, 1.3e-7 absolute.
#pragma once

#include <cstdint>
#include <type_traits>

namespace phong {
namespace fast_pow_detail {

// The 32-bit integers shaped as T: one for a float, a vector of as many for a vector of floats.
template <class T>
struct IntsOf {
  typedef std::int32_t Int __attribute__((vector_size(sizeof(T))));
  typedef std::uint32_t Uint __attribute__((vector_size(sizeof(T))));
};
template <>
struct IntsOf<float> {
  using Int = std::int32_t;
  using Uint = std::uint32_t;
};

// std::bit_cast, which the WebAssembly build's libc++ (Emscripten 3.1.6) lacks.
template <class To, class From>
[[gnu::always_inline]] inline To bits_as(From from) {
  return __builtin_bit_cast(To, from);
}

// mask ? a : b, as bits for vectors. Every helper here is always inlined: the SIMD kernels
// instantiate them for vector types that another target's kernels share (a vector of 4 floats is
// one type for SSE2 and SSE4), and no out-of-line copy may be compiled for a kernel's target.
template <class T, class M>
[[gnu::always_inline]] inline T pick(M mask, T a, T b) {
  if constexpr (std::is_same_v<M, bool>) {
    return mask ? a : b;
  } else {
    using Int = typename IntsOf<T>::Int;
    return bits_as<T>(Int((mask & bits_as<Int>(a)) | (~mask & bits_as<Int>(b))));
  }
}

template <class T>
[[gnu::always_inline]] inline T splat(float s) {
  if constexpr (std::is_same_v<T, float>)
    return s;
  else
    return T{} + s;  // a constant: folded, and no constant here is -0
}

template <class T, class I>
[[gnu::always_inline]] inline T to_float(I i) {
  if constexpr (std::is_same_v<T, float>)
    return float(i);
  else
    return __builtin_convertvector(i, T);
}

template <class T>
[[gnu::always_inline]] inline typename IntsOf<T>::Int to_int(T x) {
  if constexpr (std::is_same_v<T, float>)
    return std::int32_t(x);
  else
    return __builtin_convertvector(x, typename IntsOf<T>::Int);
}

}  // namespace fast_pow_detail

// T is float or a GCC vector of floats (a lane type's raw vector); E is float (one exponent for
// every lane) or T (each lane its own). Only additions, multiplications, one division,
// comparisons and bit operations, each IEEE-exact, none fused: a lane's result is the same bits
// whether its exponent came alone or with others.
template <class T, class E = float>
requires(!std::is_class_v<T>) [[gnu::always_inline]] inline T fast_pow(T x, E f) {
  using namespace fast_pow_detail;
  using Int = typename IntsOf<T>::Int;
  using Uint = typename IntsOf<T>::Uint;
  // A subnormal x is scaled into the normal range (exactly) and its exponent corrected after.
  const auto subnormal = x < 0x1p-126f;
  const Uint bits = bits_as<Uint>(pick(subnormal, x * 0x1p24f, x));
  // x = 2^e m with m in [sqrt(1/2), sqrt(2)): the exponent field of x / sqrt(1/2), from the bits
  // less sqrt(1/2)'s (unsigned: a negative or NaN lane, later discarded, wraps, as in vectors).
  const Int e = bits_as<Int>(bits - 0x3f3504f3u) >> 23;
  const T m = bits_as<T>(Uint(bits - (bits_as<Uint>(e) << 23)));
  const T exponent = to_float<T>(e) - pick(subnormal, splat<T>(24), splat<T>(0));
  // log2 m = log2((1 + s) / (1 - s)) with s = (m - 1) / (m + 1), |s| <= 0.172: an odd
  // polynomial in s (minimax relative error 7e-10), m - 1 exact. Both polynomials are taken in
  // Estrin's order, not Horner's: the kernel waits on this chain, and it is half as long.
  const T t = m - 1.0f;
  const T s = t / (t + 2.0f);
  const T z = s * s;
  const T z2 = z * z;
  const T log2_m = s * ((2.88539008f + z * 0.961798848f) + z2 * (0.576714385f + z * 0.431735856f));
  T y = f * (exponent + log2_m);
  // Below -151 every result rounds to 0; the clamps also keep a NaN or huge lane's integer
  // conversion defined (x above 1 only in discarded lanes).
  y = pick(y > -151.0f, y, splat<T>(-151));
  y = pick(y < 128.0f, y, splat<T>(128));
  // 2^y = 2^n 2^r: n the nearest integer (the magic constant's ulp is 1), r in [-0.5, 0.5]
  // exactly, 2^r a polynomial (minimax relative error 2e-9) that is 1 at r = 0: 1^f is 1.
  const T n = (y + 0x1.8p23f) - 0x1.8p23f;
  const T r = y - n;
  const T r2 = r * r;
  const T p = (1.0f + r * 0.693147203f) +
              r2 * ((0.240226479f + r * 0.0555033247f) +
                    r2 * ((0.00961843738f + r * 0.00133988757f) + r2 * 0.000153533585f));
  // 2^n as two normal factors, so a subnormal result is rounded once, by the last product.
  const Int whole = to_int(n);
  const Int half = whole >> 1;
  const T scale_a = bits_as<T>(Int((half + 127) << 23));
  const T scale_b = bits_as<T>(Int((whole - half + 127) << 23));
  return pick(x == 0.0f, splat<T>(0), p * scale_a * scale_b);
}

// x^f with an exponent per lane (T a GCC vector of floats), each lane as the lighting
// equation's power() (phong/lighting/evaluate.hpp) takes one exponent for all: a whole f from 0
// to 256 by repeated squaring, the same products in the same order (the lowest set bit's power
// starts the product; 0^0 = 1), any other f by fast_pow. So a point whose material gives it its
// own exponent (a shininess map) gets the bits the scalar equation gives that point. Both are
// computed for every lane: nine squaring steps beside fast_pow's chain.
template <class T>
requires(!std::is_class_v<T> && !std::is_same_v<T, float>) [[gnu::always_inline]] inline T
    power_per_lane(T x, T f) {
  using namespace fast_pow_detail;
  using Int = typename IntsOf<T>::Int;
  const Int in_range = (f >= 0.0f) & (f <= 256.0f);
  const Int exponent = to_int(pick(in_range, f, splat<T>(0)));  // defined for every lane
  const Int whole = in_range & (to_float<T>(exponent) == f);
  T base = x, result = splat<T>(1);
  Int started{};
  for (int bit = 0; bit < 9; ++bit) {
    const Int set = ((exponent >> bit) & 1) != 0;
    result = pick(set, pick(started, result * base, base), result);
    started |= set;
    if (bit < 8) base *= base;
  }
  return pick(whole, result, fast_pow(x, f));
}

// Blinn's specular power per lane, as the equation takes it with one exponent f: from the
// squared cosine, (h.n^2)^(f / 2), for every f but an odd whole one from 0 to 256 (whose half
// squaring cannot take), which is cos^f.
template <class T>
requires(!std::is_class_v<T> && !std::is_same_v<T, float>) [[gnu::always_inline]] inline T
    blinn_power_per_lane(T cosine, T squared_cosine, T f) {
  using namespace fast_pow_detail;
  using Int = typename IntsOf<T>::Int;
  const Int in_range = (f >= 0.0f) & (f <= 256.0f);
  const Int exponent = to_int(pick(in_range, f, splat<T>(0)));
  const Int odd_whole = in_range & (to_float<T>(exponent) == f) & ((exponent & 1) != 0);
  return power_per_lane(pick(odd_whole, cosine, squared_cosine), pick(odd_whole, f, f * 0.5f));
}

}  // namespace phong
