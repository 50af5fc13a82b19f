#include "phong/math/mat.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace phong {
namespace {

void expect_near(const Vec3& a, const Vec3& b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

Vec3 project(const Mat4& m, const Vec3& p) {
  Vec4 c = transform_point(m, p);
  return {c.x / c.w, c.y / c.w, c.z / c.w};
}

TEST(LookAt, PutsTheEyeAtTheOriginLookingDownMinusZ) {
  Mat4 view_from_world = look_at({1, 2, 3}, {1, 2, -7}, {0, 1, 0});
  expect_near(project(view_from_world, {1, 2, 3}), {0, 0, 0});
  expect_near(project(view_from_world, {1, 2, -7}), {0, 0, -10});
  expect_near(project(view_from_world, {1, 3, 3}), {0, 1, 0});
}

TEST(Perspective, MapsNearAndFarToMinusOneAndOne) {
  Mat4 clip_from_view = perspective(std::numbers::pi_v<float> / 2, 1, 1, 10);
  EXPECT_NEAR(project(clip_from_view, {0, 0, -1}).z, -1, 1e-6);
  EXPECT_NEAR(project(clip_from_view, {0, 0, -10}).z, 1, 1e-5);
  // 90 degree field of view: y = -z is the top edge of the image.
  EXPECT_NEAR(project(clip_from_view, {0, 5, -5}).y, 1, 1e-6);
}

TEST(Orthographic, MapsItsExtentToTheUnitSquareWhateverTheDistance) {
  Mat4 clip_from_view = orthographic(4, 2, 1, 11);
  EXPECT_NEAR(project(clip_from_view, {0, 0, -1}).z, -1, 1e-6);
  EXPECT_NEAR(project(clip_from_view, {0, 0, -11}).z, 1, 1e-6);
  EXPECT_NEAR(project(clip_from_view, {0, 0, -6}).z, 0, 1e-6);
  // 4 units tall, 8 wide: the corner (4, 2) lands on (1, 1) at any depth, with w = 1.
  for (float z : {-1.0f, -5.0f, -11.0f}) {
    const Vec4 c = clip_from_view * Vec4{4, 2, z, 1};
    EXPECT_NEAR(c.x, 1, 1e-6);
    EXPECT_NEAR(c.y, 1, 1e-6);
    EXPECT_EQ(c.w, 1);
  }
}

TEST(Rotation, QuarterTurnAboutYTakesXToMinusZ) {
  Mat4 r = rotation_y(std::numbers::pi_v<float> / 2);
  expect_near(project(r, {1, 0, 0}), {0, 0, -1});
}

TEST(NormalMatrix, KeepsNormalsPerpendicularUnderNonUniformScale) {
  Mat4 m = scaling({4, 1, 1}) * rotation_z(0.3f);
  Vec3 tangent{1, 1, 0}, normal{1, -1, 0};
  Vec3 t = upper_left(m) * tangent;
  Vec3 n = normal_matrix(m) * normal;
  EXPECT_NEAR(dot(t, n), 0, 1e-5);
}

TEST(Inverse, TimesTheMatrixIsTheIdentity) {
  Mat3 m{{Vec3{2, 0, 1}, Vec3{1, 3, 0}, Vec3{0, 1, 4}}};
  Mat3 p = inverse(m) * m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p(r, c), r == c ? 1 : 0, 1e-6);
}

}  // namespace
}  // namespace phong
