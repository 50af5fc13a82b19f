#include "phong/math/interpolation.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

TEST(Lerp, GivesTheEndpointsExactlyAtZeroAndOne) {
  Vec3 x1{0.1f, 0.7f, -3}, x2{5, -0.3f, 11};
  EXPECT_EQ(lerp(x1, x2, 0), x1);
  EXPECT_EQ(lerp(x1, x2, 1), x2);
}

TEST(Lerp, ExtrapolatesBeyondTheSegment) {
  // The notes' question: x(2) = 2 x2 - x1.
  Vec2 x1{1, 0}, x2{4, 1};
  EXPECT_EQ(lerp(x1, x2, 2), (Vec2{7, 2}));
  EXPECT_EQ(lerp(x1, x2, -1), (Vec2{-2, -1}));
}

TEST(Lerp, WorksForScalarsFourVectorsAndColours) {
  EXPECT_FLOAT_EQ(lerp(2.0f, 4.0f, 0.25f), 2.5f);
  Vec4 a{0, 0, 0, 0}, b{4, 8, 12, 16};
  EXPECT_EQ(lerp(a, b, 0.5f), (Vec4{2, 4, 6, 8}));
  Color black{}, white{1, 1, 1};
  EXPECT_EQ(lerp(black, white, 0.5f), (Color{0.5f, 0.5f, 0.5f}));
}

TEST(Lerp, EstimatesALinearFunctionExactly) {
  // f(x) = 3x + 1 sampled at the ends; lerp of the samples is f at the lerped point.
  auto f = [](float x) { return 3 * x + 1; };
  float x1 = 2, x2 = 6;
  for (float a : {-0.5f, 0.0f, 0.3f, 1.0f, 1.75f})
    EXPECT_FLOAT_EQ(lerp(f(x1), f(x2), a), f(lerp(x1, x2, a)));
}

TEST(InverseLerp, MatchesTheNotesWorkedExampleOnTheLine) {
  auto r = inverse_lerp(Vec2{1, 0}, Vec2{4, 1}, Vec2{2, 1.0f / 3});
  EXPECT_FLOAT_EQ(r.alpha, 1.0f / 3);
  EXPECT_EQ(r.degeneracy, Degeneracy::none);
}

TEST(InverseLerp, GivesTheClosestPointForAPointOffTheLine) {
  // The notes' Example 1: u = origin gives alpha = -3/10, closest point (1/10, -3/10).
  auto r = inverse_lerp(Vec2{1, 0}, Vec2{4, 1}, Vec2{0, 0});
  EXPECT_FLOAT_EQ(r.alpha, -0.3f);
  EXPECT_NEAR(r.closest.x, 0.1f, 1e-6f);
  EXPECT_NEAR(r.closest.y, -0.3f, 1e-6f);
}

TEST(InverseLerp, ClosestPointIsPerpendicularToTheLine) {
  Vec3 x1{1, 2, 3}, x2{-2, 5, 1}, u{7, -1, 4};
  auto r = inverse_lerp(x1, x2, u);
  EXPECT_NEAR(dot(u - r.closest, x2 - x1), 0.0f, 1e-4f);
}

TEST(InverseLerp, InvertsLerp) {
  Vec3 x1{1, 2, 3}, x2{-2, 5, 1};
  for (float a : {-2.0f, 0.0f, 0.4f, 1.0f, 3.5f})
    EXPECT_NEAR(inverse_lerp(x1, x2, lerp(x1, x2, a)).alpha, a, 1e-5f);
}

TEST(InverseLerp, IsRobustWhenAComponentOfTheSegmentIsZero) {
  // Per-component inversion would divide 0 by 0 in y; the dot product form does not.
  auto r = inverse_lerp(Vec2{0, 5}, Vec2{10, 5}, Vec2{2.5f, 5});
  EXPECT_FLOAT_EQ(r.alpha, 0.25f);
}

TEST(InverseLerp, ReportsAZeroLengthSegmentWithAFiniteResult) {
  Vec3 x{1, 1, 1};
  auto r = inverse_lerp(x, x, Vec3{4, 5, 6});
  EXPECT_EQ(r.degeneracy, Degeneracy::zero_length_segment);
  EXPECT_EQ(r.alpha, 0.0f);
  EXPECT_EQ(r.closest, x);
}

TEST(Barycentric, GivesTheVerticesAsUnitCoordinates) {
  Vec2 a{0, 0}, b{4, 0}, c{0, 3};
  auto at_b = barycentric(a, b, c, b);
  EXPECT_NEAR(at_b.coords[0], 0, 1e-6);
  EXPECT_NEAR(at_b.coords[1], 1, 1e-6);
  EXPECT_NEAR(at_b.coords[2], 0, 1e-6);
}

TEST(Barycentric, CentroidIsOneThirdEach) {
  Vec3 a{1, 0, 0}, b{0, 2, 0}, c{0, 0, 3};
  auto r = barycentric(a, b, c, (a + b + c) / 3.0f);
  for (float w : r.coords) EXPECT_NEAR(w, 1.0f / 3, 1e-6);
}

TEST(Barycentric, ReproducesThePointThroughInterpolation) {
  Vec2 a{-1, -1}, b{3, 0}, c{0, 2}, p{0.5f, 0.25f};
  auto r = barycentric(a, b, c, p);
  Vec2 back = interpolate(r.coords, a, b, c);
  EXPECT_NEAR(back.x, p.x, 1e-6);
  EXPECT_NEAR(back.y, p.y, 1e-6);
  EXPECT_TRUE(r.inside());
  EXPECT_NEAR(r.coords[0] + r.coords[1] + r.coords[2], 1.0f, 1e-6);
}

TEST(Barycentric, OutsidePointsHaveANegativeCoordinate) {
  auto r = barycentric(Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}, Vec2{1, 1});
  EXPECT_FALSE(r.inside());
  EXPECT_NEAR(r.coords[0], -1, 1e-6);
}

TEST(Barycentric, APointOffThePlaneGetsItsProjectionsCoordinates) {
  Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  auto in_plane = barycentric(a, b, c, Vec3{0.25f, 0.5f, 0});
  auto above = barycentric(a, b, c, Vec3{0.25f, 0.5f, 7});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(above.coords[i], in_plane.coords[i], 1e-6);
}

TEST(Barycentric, ReportsACollinearTriangleAndUsesItsLongestEdge) {
  Vec2 a{0, 0}, b{1, 0}, c{4, 0};
  auto r = barycentric(a, b, c, Vec2{2, 1});
  EXPECT_EQ(r.degeneracy, Degeneracy::collinear_triangle);
  // Longest edge is c -> a; p projects to x = 2, half way.
  EXPECT_NEAR(r.coords[0], 0.5f, 1e-6);
  EXPECT_NEAR(r.coords[1], 0.0f, 1e-6);
  EXPECT_NEAR(r.coords[2], 0.5f, 1e-6);
}

TEST(Barycentric, ReportsATriangleCollapsedToAPoint) {
  Vec3 a{2, 2, 2};
  auto r = barycentric(a, a, a, Vec3{0, 0, 0});
  EXPECT_EQ(r.degeneracy, Degeneracy::point_triangle);
  EXPECT_EQ(r.coords, (std::array<float, 3>{1, 0, 0}));
}

TEST(Barycentric, StaysAccurateOnAThinButValidTriangle) {
  Vec2 a{0, 0}, b{1000, 0}, c{500, 0.01f};
  auto r = barycentric(a, b, c, Vec2{500, 0.005f});
  EXPECT_EQ(r.degeneracy, Degeneracy::none);
  EXPECT_NEAR(r.coords[2], 0.5f, 1e-3);
}

}  // namespace
}  // namespace phong
