// Small fixed-size float vectors and RGB colours with GLSL-like component-wise operators.
// Vec3 is used for points and directions (world space unless a name says otherwise); Color is
// linear RGB, where a product of two colours is per channel, as in the lighting equation.
#pragma once

#include "phong/math/lanes.hpp"

#include <cmath>
#include <concepts>
#include <cstddef>
#include <type_traits>

namespace phong {

// Vectors are templates over their scalar so the interpolation toolkit also runs in double
// (the command line computes in double and shows float-rounded answers: 0.1, not 0.0999999).
template <class T>
struct Vec2T {
  T x = 0, y = 0;
  using Scalar = T;
  static constexpr std::size_t kSize = 2;
  constexpr T& operator[](std::size_t i) { return i == 0 ? x : y; }
  constexpr T operator[](std::size_t i) const { return i == 0 ? x : y; }
};

template <class T>
struct Vec3T {
  T x = 0, y = 0, z = 0;
  using Scalar = T;
  static constexpr std::size_t kSize = 3;
  constexpr T& operator[](std::size_t i) { return i == 0 ? x : i == 1 ? y : z; }
  constexpr T operator[](std::size_t i) const { return i == 0 ? x : i == 1 ? y : z; }
};

template <class T>
struct Vec4T {
  T x = 0, y = 0, z = 0, w = 0;
  using Scalar = T;
  static constexpr std::size_t kSize = 4;
  constexpr T& operator[](std::size_t i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  constexpr T operator[](std::size_t i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
};

using Vec2 = Vec2T<float>;
using Vec3 = Vec3T<float>;
using Vec4 = Vec4T<float>;
using Vec2d = Vec2T<double>;
using Vec3d = Vec3T<double>;
using Vec4d = Vec4T<double>;

struct Color {
  float r = 0, g = 0, b = 0;
  using Scalar = float;
  static constexpr std::size_t kSize = 3;
  constexpr float& operator[](std::size_t i) { return i == 0 ? r : i == 1 ? g : b; }
  constexpr float operator[](std::size_t i) const { return i == 0 ? r : i == 1 ? g : b; }
};

// Any of the types above: the operators below are written once for all of them.
template <class V>
concept FloatVector = requires(V v, std::size_t i) {
  typename V::Scalar;
  { V::kSize } -> std::convertible_to<std::size_t>;
  { v[i] } -> std::convertible_to<typename V::Scalar>;
};

template <FloatVector V>
using ScalarOf = typename V::Scalar;

template <FloatVector V>
constexpr V operator+(V a, const V& b) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] += b[i];
  return a;
}
template <FloatVector V>
constexpr V operator-(V a, const V& b) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] -= b[i];
  return a;
}
template <FloatVector V>
constexpr V operator-(V a) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] = -a[i];
  return a;
}
// Component-wise product: per-channel for colours (GLSL semantics for vectors).
template <FloatVector V>
constexpr V operator*(V a, const V& b) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] *= b[i];
  return a;
}
template <FloatVector V>
constexpr V operator*(V a, ScalarOf<V> s) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] *= s;
  return a;
}
template <FloatVector V>
constexpr V operator*(ScalarOf<V> s, V a) {
  return a * s;
}
template <FloatVector V>
constexpr V operator/(V a, ScalarOf<V> s) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] /= s;
  return a;
}
template <FloatVector V>
constexpr V& operator+=(V& a, const V& b) {
  return a = a + b;
}
template <FloatVector V>
constexpr V& operator-=(V& a, const V& b) {
  return a = a - b;
}
template <FloatVector V>
constexpr V& operator*=(V& a, ScalarOf<V> s) {
  return a = a * s;
}
template <FloatVector V>
constexpr bool operator==(const V& a, const V& b) {
  for (std::size_t i = 0; i < V::kSize; ++i)
    if (a[i] != b[i]) return false;
  return true;
}

template <FloatVector V>
constexpr ScalarOf<V> dot(const V& a, const V& b) {
  ScalarOf<V> sum = a[0] * b[0];  // not 0 + ...: that addition cannot be folded away
  for (std::size_t i = 1; i < V::kSize; ++i) sum += a[i] * b[i];
  return sum;
}

template <FloatVector V>
inline ScalarOf<V> length(const V& a) {
  using std::sqrt;  // or a lane type's own (phong/math/lanes.hpp)
  return sqrt(dot(a, a));
}

template <class T>
constexpr Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Unit vector along a; the zero vector stays zero (callers that need a direction check first).
// Component-wise mask ? a : b, for vectors of a lane type (and of float, with a bool mask).
template <FloatVector V, class M>
constexpr V select(const M& mask, V a, const V& b) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] = select(mask, a[i], b[i]);
  return a;
}

template <FloatVector V>
inline V normalize_or_zero(const V& a) {
  ScalarOf<V> len = length(a);
  if constexpr (std::is_floating_point_v<ScalarOf<V>>)
    return len > 0 ? a / len : V{};
  else  // lanes compute both sides: divide the zero-length ones by 1, not by 0
    return select(len > ScalarOf<V>(0), a / select(len > ScalarOf<V>(0), len, ScalarOf<V>(1)), V{});
}

template <FloatVector V>
inline bool all_finite(const V& a) {
  for (std::size_t i = 0; i < V::kSize; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}

template <FloatVector V>
constexpr V clamp01(V a) {
  using T = ScalarOf<V>;
  for (std::size_t i = 0; i < V::kSize; ++i) {
    if constexpr (std::is_floating_point_v<T>)
      a[i] = a[i] < 0 ? 0 : a[i] > 1 ? 1 : a[i];
    else
      a[i] = select(a[i] < T(0), T(0), select(a[i] > T(1), T(1), a[i]));
  }
  return a;
}

template <FloatVector V>
constexpr V splat(ScalarOf<V> s) {
  V v;
  for (std::size_t i = 0; i < V::kSize; ++i) v[i] = s;
  return v;
}

}  // namespace phong
