#include "phong/math/fast_pow.hpp"

#include "phong/math/lanes.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace phong {
namespace {

// The exponents the equation meets: the spot range [0, 128], shininess to 10^4 (the scene
// reader's limits), the fractional ones of real materials (MTL Ns 96.078431), and whole ones
// past the squaring path's 256.
const std::vector<float> kExponents = {0.001f, 0.1f,  0.5f,    0.7f,    1.5f,       2.5f,   5.7f,
                                       7.5f,   12.5f, 20.5f,   37.3f,   96.078431f, 127.9f, 255.5f,
                                       257,    300,   1000.3f, 4096.7f, 10000};

// Every float x in (0, 1], from the smallest subnormal, taking every `stride`th bit pattern (a
// 16 times sparser grid below 2^-30).
template <class Visit>
void for_each_unit_float(std::uint32_t stride, Visit visit) {
  for (std::uint32_t bits = 1; bits <= 0x3f800000u;
       bits += bits < 0x30800000u ? 16 * stride : stride)
    visit(std::bit_cast<float>(bits));
  visit(1.0f);
}

// The error bound fast_pow.hpp states: 2 + 3.3 |log2 x^f| ulps of a normal result, at most
// 300; below the normal range at most 160 ulps of the smallest subnormal, 2^-149 (the same
// relative error); 1.3e-7 absolute.
TEST(FastPow, IsWithinItsStatedBoundOfPowInDouble) {
  for (float f : kExponents) {
    double worst_ulps = 0, worst_excess = 0, worst_absolute = 0;
    float worst_x = 0;
    for_each_unit_float(211, [&](float x) {
      const double exact = std::pow(double(x), double(f));
      const double error = std::abs(double(fast_pow(x, f)) - exact);
      worst_absolute = std::max(worst_absolute, error);
      if (exact >= 0x1p-126) {
        const double ulps = error / std::ldexp(1.0, std::ilogb(exact) - 23);
        const double excess = ulps - (2 + 3.3 * std::abs(std::log2(exact)));
        if (excess > worst_excess) worst_x = x;
        worst_excess = std::max(worst_excess, excess);
        worst_ulps = std::max(worst_ulps, ulps);
      } else {
        EXPECT_LE(error, 160 * 0x1p-149) << x << "^" << f;
      }
    });
    EXPECT_LE(worst_excess, 0) << "f " << f << " at x " << worst_x;
    EXPECT_LE(worst_ulps, 300) << "f " << f;
    EXPECT_LE(worst_absolute, 1.3e-7) << "f " << f;
  }
}

TEST(FastPow, IsWithinTwoAndAHalfUlpsForResultsFromAHalfToOne) {
  // The specular highlight's and the spot's bright part, as close as the squaring path. Every
  // 7th float down from 1, at most 300,000 of them.
  for (float f : kExponents)
    for (std::uint32_t bits = 0x3f800000u, step = 0; step < 300000; bits -= 7, ++step) {
      const float x = std::bit_cast<float>(bits);
      const double exact = std::pow(double(x), double(f));
      if (exact < 0.5) break;
      EXPECT_LE(std::abs(double(fast_pow(x, f)) - exact),
                2.5 * std::ldexp(1.0, std::ilogb(exact) - 23))
          << x << "^" << f;
    }
}

TEST(FastPow, IsExactAtZeroAndOne) {
  for (float f : kExponents) {
    EXPECT_EQ(fast_pow(1.0f, f), 1.0f) << f;
    EXPECT_EQ(fast_pow(0.0f, f), 0.0f) << f;
    EXPECT_EQ(fast_pow(-0.0f, f), 0.0f) << f;  // a clamped cosine may be -0
  }
}

TEST(FastPow, TakesSubnormalBases) {
  // (2^-140)^0.5 = 2^-70 exactly; a subnormal base read as a normal one would be far off.
  EXPECT_EQ(fast_pow(0x1p-140f, 0.5f), 0x1p-70f);
  EXPECT_NEAR(fast_pow(0x1p-149f, 0.25f), std::exp2(-37.25), 2 * 0x1p-38 * 0x1p-23);
  EXPECT_EQ(fast_pow(0x1p-149f, 2.5f), 0.0f);
}

TEST(FastPow, UnderflowsToZeroAndStaysFiniteForHugeExponents) {
  EXPECT_EQ(fast_pow(0.5f, 151.5f), 0.0f);
  EXPECT_EQ(fast_pow(0.5f, 1e30f), 0.0f);
  EXPECT_EQ(fast_pow(0.999f, 1e6f), 0.0f);
  EXPECT_EQ(fast_pow(0.5f, 149.0f + 0.25f), 0x1p-149f);  // rounds to the smallest subnormal
}

TEST(FastPow, LanesGiveTheOneLaneBits) {
  // One formula over float and over vectors: each lane is the scalar result, bit for bit.
  using L = simd::generic::Lanes<4>;
  using Pair = simd::generic::LanePair<L>;
  for (float f : {0.5f, 5.7f, 37.3f, 1000.3f}) {
    std::vector<float> xs;
    for_each_unit_float(100003, [&](float x) { xs.push_back(x); });
    xs.insert(xs.end(), {0.0f, -0.0f, 1.0f, 0x1p-149f});
    while (xs.size() % 8 != 0) xs.push_back(0.75f);
    for (std::size_t i = 0; i < xs.size(); i += 8) {
      const Pair powered = fast_pow(Pair::load(&xs[i]), f);
      for (int k = 0; k < 8; ++k)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(powered[k]),
                  std::bit_cast<std::uint32_t>(fast_pow(xs[i + k], f)))
            << xs[i + k] << "^" << f;
    }
  }
}

}  // namespace
}  // namespace phong
