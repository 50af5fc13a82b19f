// Small fixed-size float vectors and RGB colours with GLSL-like component-wise operators.
// Vec3 is used for points and directions (world space unless a name says otherwise); Color is
// linear RGB, where a product of two colours is per channel, as in the lighting equation.
#pragma once

#include <cmath>
#include <cstddef>

namespace phong {

struct Vec2 {
  float x = 0, y = 0;
  static constexpr std::size_t kSize = 2;
  constexpr float& operator[](std::size_t i) { return i == 0 ? x : y; }
  constexpr float operator[](std::size_t i) const { return i == 0 ? x : y; }
};

struct Vec3 {
  float x = 0, y = 0, z = 0;
  static constexpr std::size_t kSize = 3;
  constexpr float& operator[](std::size_t i) { return i == 0 ? x : i == 1 ? y : z; }
  constexpr float operator[](std::size_t i) const { return i == 0 ? x : i == 1 ? y : z; }
};

struct Vec4 {
  float x = 0, y = 0, z = 0, w = 0;
  static constexpr std::size_t kSize = 4;
  constexpr float& operator[](std::size_t i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  constexpr float operator[](std::size_t i) const {
    return i == 0 ? x : i == 1 ? y : i == 2 ? z : w;
  }
};

struct Color {
  float r = 0, g = 0, b = 0;
  static constexpr std::size_t kSize = 3;
  constexpr float& operator[](std::size_t i) { return i == 0 ? r : i == 1 ? g : b; }
  constexpr float operator[](std::size_t i) const { return i == 0 ? r : i == 1 ? g : b; }
};

// Any of the types above: the operators below are written once for all of them.
template <class V>
concept FloatVector = requires(V v, std::size_t i) {
  { V::kSize } -> std::convertible_to<std::size_t>;
  { v[i] } -> std::convertible_to<float>;
};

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
constexpr V operator*(V a, float s) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] *= s;
  return a;
}
template <FloatVector V>
constexpr V operator*(float s, V a) {
  return a * s;
}
template <FloatVector V>
constexpr V operator/(V a, float s) {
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
constexpr V& operator*=(V& a, float s) {
  return a = a * s;
}
template <FloatVector V>
constexpr bool operator==(const V& a, const V& b) {
  for (std::size_t i = 0; i < V::kSize; ++i)
    if (a[i] != b[i]) return false;
  return true;
}

template <FloatVector V>
constexpr float dot(const V& a, const V& b) {
  float sum = 0;
  for (std::size_t i = 0; i < V::kSize; ++i) sum += a[i] * b[i];
  return sum;
}

template <FloatVector V>
inline float length(const V& a) {
  return std::sqrt(dot(a, a));
}

constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Unit vector along a; the zero vector stays zero (callers that need a direction check first).
template <FloatVector V>
inline V normalize_or_zero(const V& a) {
  float len = length(a);
  return len > 0 ? a / len : V{};
}

template <FloatVector V>
inline bool all_finite(const V& a) {
  for (std::size_t i = 0; i < V::kSize; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}

template <FloatVector V>
constexpr V clamp01(V a) {
  for (std::size_t i = 0; i < V::kSize; ++i) a[i] = a[i] < 0 ? 0 : a[i] > 1 ? 1 : a[i];
  return a;
}

template <FloatVector V>
constexpr V splat(float s) {
  V v;
  for (std::size_t i = 0; i < V::kSize; ++i) v[i] = s;
  return v;
}

}  // namespace phong
