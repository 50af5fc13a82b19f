#include "phong/math/srgb.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace phong {
namespace {

// The level by the definition, in double: the nearest level to 255 x the exact encoding.
int level_by_definition(float v) {
  const double x = std::clamp(double(v), 0.0, 1.0);
  const double e = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
  return int(std::floor(255.0 * e + 0.5));
}

TEST(Srgb, DecodesTheStandardsPoints) {
  EXPECT_EQ(srgb_decode(0.0f), 0.0f);
  EXPECT_EQ(srgb_decode(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_decode(0.04045f), 0.04045f / 12.92f);  // the linear segment's end
  EXPECT_NEAR(srgb_decode(0.5f), 0.2140411f, 1e-7);           // (0.555 / 1.055)^2.4
  EXPECT_NEAR(srgb_decode(188.0f / 255.0f), 0.5028865f, 1e-6);
}

TEST(Srgb, EncodeUndoesDecode) {
  for (int k = 0; k <= 1000; ++k) {
    const float e = float(k) / 1000.0f;
    EXPECT_NEAR(srgb_encode(srgb_decode(e)), e, 2e-7f) << e;
  }
}

TEST(Srgb, ClampsOutsideZeroToOne) {
  EXPECT_EQ(srgb_encode(-1.0f), 0.0f);
  EXPECT_EQ(srgb_encode(7.0f), 1.0f);
  EXPECT_EQ(srgb_decode(2.0f), 1.0f);
}

TEST(Srgb, EightBitTableIsTheDecodeOfEachLevel) {
  const auto& table = srgb8_decoded();
  for (int k = 0; k < 256; ++k)
    EXPECT_NEAR(table[std::size_t(k)], srgb_decode(float(k) / 255.0f), 1e-7f) << k;
  EXPECT_EQ(table[0], 0.0f);
  EXPECT_EQ(table[255], 1.0f);
}

TEST(Srgb, EveryLevelsLinearValueEncodesBackToThatLevel) {
  const auto& table = srgb8_decoded();
  for (int k = 0; k < 256; ++k) EXPECT_EQ(srgb8_of_linear(table[std::size_t(k)]), k) << k;
}

TEST(Srgb, EncodingIsTheNearestLevelOfTheExactCurve) {
  // Random values, and the floats on both sides of every level boundary, where an approximation
  // would go wrong first.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (int i = 0; i < 200000; ++i) {
    const float v = i % 2 ? uniform(rng) : uniform(rng) * 0.01f;  // dense where the curve is steep
    ASSERT_EQ(srgb8_of_linear(v), level_by_definition(v)) << v;
  }
  for (int k = 0; k < 255; ++k) {
    const double boundary = (k + 0.5) / 255.0;
    const double linear =
        boundary <= 0.04045 ? boundary / 12.92 : std::pow((boundary + 0.055) / 1.055, 2.4);
    const float near = float(linear);
    for (float v : {std::nextafter(near, 0.0f), near, std::nextafter(near, 1.0f)})
      EXPECT_EQ(srgb8_of_linear(v), level_by_definition(v)) << k << " " << v;
  }
}

TEST(Srgb, EncodingClampsAndSendsNanToZero) {
  EXPECT_EQ(srgb8_of_linear(-0.5f), 0);
  EXPECT_EQ(srgb8_of_linear(3.0f), 255);
  EXPECT_EQ(srgb8_of_linear(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(srgb8_of_linear(std::numeric_limits<float>::quiet_NaN()), 0);
  const float in[4] = {0.0f, 0.5028865f, 1.0f, std::numeric_limits<float>::quiet_NaN()};
  std::uint8_t out[4];
  to_srgb8(in, out, 4);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 188);
  EXPECT_EQ(out[2], 255);
  EXPECT_EQ(out[3], 0);
}

}  // namespace
}  // namespace phong
