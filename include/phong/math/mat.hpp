// 3x3 and 4x4 float matrices, column-major as in OpenGL, acting on column vectors (M * v).
// Names read b_from_a: clip_from_world maps world-space points to clip space.
#pragma once

#include "phong/math/vec.hpp"

#include <array>

namespace phong {

struct Mat3 {
  std::array<Vec3, 3> columns{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

  constexpr float operator()(int row, int col) const { return columns[col][row]; }
  constexpr float& operator()(int row, int col) { return columns[col][row]; }
};

struct Mat4 {
  std::array<Vec4, 4> columns{Vec4{1, 0, 0, 0}, Vec4{0, 1, 0, 0}, Vec4{0, 0, 1, 0},
                              Vec4{0, 0, 0, 1}};

  constexpr float operator()(int row, int col) const { return columns[col][row]; }
  constexpr float& operator()(int row, int col) { return columns[col][row]; }
};

constexpr Vec3 operator*(const Mat3& m, const Vec3& v) {
  return m.columns[0] * v.x + m.columns[1] * v.y + m.columns[2] * v.z;
}

constexpr Vec4 operator*(const Mat4& m, const Vec4& v) {
  return m.columns[0] * v.x + m.columns[1] * v.y + m.columns[2] * v.z + m.columns[3] * v.w;
}

constexpr Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 out;
  for (int c = 0; c < 4; ++c) out.columns[c] = a * b.columns[c];
  return out;
}

constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 out;
  for (int c = 0; c < 3; ++c) out.columns[c] = a * b.columns[c];
  return out;
}

// The point p (w = 1) through m, without the projective divide.
constexpr Vec4 transform_point(const Mat4& m, const Vec3& p) { return m * Vec4{p.x, p.y, p.z, 1}; }

Mat3 upper_left(const Mat4& m);
Mat3 transpose(const Mat3& m);
float determinant(const Mat3& m);
// The inverse of m; m must be invertible (callers check the determinant).
Mat3 inverse(const Mat3& m);
// Transforms normals for the point transform m: the inverse transpose of its linear part.
Mat3 normal_matrix(const Mat4& m);

Mat4 translation(const Vec3& t);
Mat4 scaling(const Vec3& s);
Mat4 rotation_x(float radians);
Mat4 rotation_y(float radians);
Mat4 rotation_z(float radians);

// gluLookAt: view space has the eye at the origin looking down -z, y up.
Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up);
// How a camera maps view space to clip space: one of the two matrices below.
enum class Projection { perspective, orthographic };

// gluPerspective: maps view space to clip space, depth [-1, 1] from near to far.
Mat4 perspective(float fov_y_radians, float aspect, float near, float far);
// glOrtho centred on the view axis: a view `height` world units tall and aspect * height wide,
// depth [-1, 1] from near to far; w stays 1.
Mat4 orthographic(float height, float aspect, float near, float far);

}  // namespace phong
