#include "phong/math/mat.hpp"

#include <cmath>

namespace phong {

Mat3 upper_left(const Mat4& m) {
  Mat3 out;
  for (int c = 0; c < 3; ++c) out.columns[c] = {m.columns[c].x, m.columns[c].y, m.columns[c].z};
  return out;
}

Mat3 transpose(const Mat3& m) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(c, r);
  return out;
}

float determinant(const Mat3& m) { return dot(m.columns[0], cross(m.columns[1], m.columns[2])); }

Mat3 inverse(const Mat3& m) {
  // Rows of the inverse are the cross products of column pairs, divided by the determinant.
  Vec3 r0 = cross(m.columns[1], m.columns[2]);
  Vec3 r1 = cross(m.columns[2], m.columns[0]);
  Vec3 r2 = cross(m.columns[0], m.columns[1]);
  float inv_det = 1 / dot(m.columns[0], r0);
  Mat3 rows{{r0 * inv_det, r1 * inv_det, r2 * inv_det}};
  return transpose(rows);
}

Mat3 normal_matrix(const Mat4& m) { return transpose(inverse(upper_left(m))); }

Mat4 translation(const Vec3& t) {
  Mat4 m;
  m.columns[3] = {t.x, t.y, t.z, 1};
  return m;
}

Mat4 scaling(const Vec3& s) {
  Mat4 m;
  m(0, 0) = s.x;
  m(1, 1) = s.y;
  m(2, 2) = s.z;
  return m;
}

Mat4 rotation_x(float a) {
  Mat4 m;
  float c = std::cos(a), s = std::sin(a);
  m(1, 1) = c, m(1, 2) = -s, m(2, 1) = s, m(2, 2) = c;
  return m;
}

Mat4 rotation_y(float a) {
  Mat4 m;
  float c = std::cos(a), s = std::sin(a);
  m(0, 0) = c, m(0, 2) = s, m(2, 0) = -s, m(2, 2) = c;
  return m;
}

Mat4 rotation_z(float a) {
  Mat4 m;
  float c = std::cos(a), s = std::sin(a);
  m(0, 0) = c, m(0, 1) = -s, m(1, 0) = s, m(1, 1) = c;
  return m;
}

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  Vec3 f = normalize_or_zero(target - eye);
  Vec3 s = normalize_or_zero(cross(f, up));
  Vec3 u = cross(s, f);
  Mat4 m;
  m(0, 0) = s.x, m(0, 1) = s.y, m(0, 2) = s.z;
  m(1, 0) = u.x, m(1, 1) = u.y, m(1, 2) = u.z;
  m(2, 0) = -f.x, m(2, 1) = -f.y, m(2, 2) = -f.z;
  m(0, 3) = -dot(s, eye);
  m(1, 3) = -dot(u, eye);
  m(2, 3) = dot(f, eye);
  return m;
}

Mat4 perspective(float fov_y_radians, float aspect, float near, float far) {
  float f = 1 / std::tan(fov_y_radians / 2);
  Mat4 m;
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  m(3, 3) = 0;
  return m;
}

Mat4 orthographic(float height, float aspect, float near, float far) {
  Mat4 m;
  m(0, 0) = 2 / (height * aspect);
  m(1, 1) = 2 / height;
  m(2, 2) = 2 / (near - far);
  m(2, 3) = (far + near) / (near - far);
  return m;
}

}  // namespace phong
