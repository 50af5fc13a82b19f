#include "phong/math/vec.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

TEST(Vec, DefaultsToZero) {
  Vec3 v;
  EXPECT_EQ(v, (Vec3{0, 0, 0}));
}

TEST(Vec, CrossIsPerpendicularToBothInputs) {
  Vec3 a{1, 2, 3}, b{-4, 0.5f, 2};
  Vec3 c = cross(a, b);
  EXPECT_NEAR(dot(c, a), 0, 1e-5);
  EXPECT_NEAR(dot(c, b), 0, 1e-5);
  EXPECT_EQ(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}), (Vec3{0, 0, 1}));
}

TEST(Vec, NormalizeKeepsZeroAtZero) {
  EXPECT_EQ(normalize_or_zero(Vec3{}), (Vec3{}));
  EXPECT_FLOAT_EQ(length(normalize_or_zero(Vec3{3, 4, 12})), 1.0f);
}

TEST(Color, ProductIsPerChannel) {
  EXPECT_EQ((Color{0.5f, 1, 0} * Color{0.5f, 0.25f, 1}), (Color{0.25f, 0.25f, 0}));
}

}  // namespace
}  // namespace phong
