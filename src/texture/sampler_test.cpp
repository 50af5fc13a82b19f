#include "phong/texture/texture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace phong {
namespace {

constexpr float kStep = 1.0f / 255.0f;

// A texture from RGBA texels listed top row first, as an image file holds them.
Texture texture_of(int width, int height, const std::vector<std::uint8_t>& rgba_top_first) {
  return make_texture(width, height, rgba_top_first);
}

// A texture from one grey value per texel, top row first (alpha = 255).
Texture grey_texture(int width, int height, const std::vector<int>& grey_top_first) {
  std::vector<std::uint8_t> rgba;
  for (int v : grey_top_first)
    rgba.insert(rgba.end(), {std::uint8_t(v), std::uint8_t(v), std::uint8_t(v), 255});
  return make_texture(width, height, rgba);
}

Texture noise_texture(int width, int height, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4);
  for (auto& v : rgba) v = std::uint8_t(random() & 0xff);
  return make_texture(width, height, rgba);
}

SamplerSettings sampler(TextureFilter filter, TextureWrap wrap = TextureWrap::repeat) {
  return {.wrap_s = wrap, .wrap_t = wrap, .filter = filter};
}

const char* name_of_encoding(const Texture& texture) {
  return texture.encoding == ColorEncoding::srgb ? "sRGB " : "";
}

float red(const Texture& texture, const SamplerSettings& settings, float s, float t,
          float lod = 0) {
  return sample_texture(texture, settings, s, t, lod).color.r;
}

TEST(MipChain, HalvesEachSideDownToOneByOne) {
  Texture texture = noise_texture(5, 3, 1);
  ASSERT_EQ(texture.levels.size(), 3u);
  EXPECT_EQ(texture.levels[0].width, 5);
  EXPECT_EQ(texture.levels[0].height, 3);
  EXPECT_EQ(texture.levels[1].width, 2);
  EXPECT_EQ(texture.levels[1].height, 1);
  EXPECT_EQ(texture.levels[2].width, 1);
  EXPECT_EQ(texture.levels[2].height, 1);
  for (const TextureLevel& level : texture.levels)
    EXPECT_EQ(level.rgba.size(), std::size_t(level.width) * level.height * 4);
  EXPECT_EQ(mip_level_count(256, 256), 9);
  EXPECT_EQ(mip_level_count(256, 1), 9);
  EXPECT_EQ(mip_level_count(1, 1), 1);
  EXPECT_EQ(mip_level_count(1, 1000), 10);
}

TEST(MipChain, EvenSidesAverageTwoByTwo) {
  Texture texture = grey_texture(2, 2, {0, 100, 201, 60});
  ASSERT_EQ(texture.levels.size(), 2u);
  EXPECT_EQ(texture.levels[1].rgba[0], 90);  // 361 / 4 = 90.25
  EXPECT_EQ(texture.levels[1].rgba[3], 255);
}

TEST(MipChain, OddSidesWeighEveryTexelByTheAreaItCovers) {
  Texture three = grey_texture(3, 1, {30, 60, 120});
  ASSERT_EQ(three.levels.size(), 2u);
  EXPECT_EQ(three.levels[1].rgba[0], 70);
  // 5 halves to 2: each covers 2.5 texels, the middle one split between them.
  Texture five = grey_texture(5, 1, {0, 0, 100, 250, 250});
  ASSERT_EQ(five.levels[1].width, 2);
  EXPECT_EQ(five.levels[1].rgba[0], 20);   // (0 + 0 + 0.5 * 100) / 2.5
  EXPECT_EQ(five.levels[1].rgba[4], 220);  // (0.5 * 100 + 250 + 250) / 2.5
}

TEST(SrgbTexture, DecodesEachTexelBeforeFiltering) {
  // 188 encodes about half the light; the mean of black and white is half the light, which
  // filtering the encoded values (127.5) would make a fifth.
  const Texture texture = with_encoding(grey_texture(2, 1, {0, 255}), ColorEncoding::srgb);
  const Texture level = with_encoding(grey_texture(1, 1, {188}), ColorEncoding::srgb);
  for (TextureWrap wrap :
       {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat}) {
    EXPECT_NEAR(
        red(texture, sampler(TextureFilter::bilinear, TextureWrap::clamp_to_edge), 0.5f, 0.5f),
        0.5f, 1e-6f);
    for (TextureFilter filter :
         {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear})
      EXPECT_EQ(red(level, sampler(filter, wrap), 0.3f, 0.6f), srgb8_decoded()[188]);
  }
  EXPECT_NEAR(srgb8_decoded()[188], 0.5029f, 1e-4f);
}

TEST(SrgbTexture, KeepsAlphaLinear) {
  const Texture texture =
      with_encoding(texture_of(1, 1, {188, 188, 188, 188}), ColorEncoding::srgb);
  const Texel texel = sample_texture(texture, sampler(TextureFilter::bilinear), 0.5f, 0.5f, 0);
  EXPECT_EQ(texel.color.g, srgb8_decoded()[188]);
  EXPECT_EQ(texel.alpha, 188 * kStep);
}

TEST(SrgbTexture, AveragesLightInItsMipChain) {
  // A black and white checker: its 1x1 level holds half the light, 188 encoded (a linear
  // texture's box filter gives 128, a fifth of the light when decoded).
  const Texture linear = grey_texture(2, 2, {0, 255, 255, 0});
  const Texture srgb = with_encoding(linear, ColorEncoding::srgb);
  EXPECT_EQ(srgb.encoding, ColorEncoding::srgb);
  ASSERT_EQ(srgb.levels.size(), 2u);
  EXPECT_EQ(linear.levels[1].rgba[0], 128);
  EXPECT_EQ(srgb.levels[1].rgba[0], 188);
  EXPECT_EQ(srgb.levels[1].rgba[3], 255);
  EXPECT_EQ(srgb.levels[0].rgba, linear.levels[0].rgba);  // level 0 as stored
  const Texture again = with_encoding(srgb, ColorEncoding::srgb);
  EXPECT_EQ(again.levels[1].rgba, srgb.levels[1].rgba);
  EXPECT_EQ(with_encoding(srgb, ColorEncoding::linear).levels[1].rgba[0], 128);
}

TEST(TextureSize, IsCheckedAgainstTheDocumentedLimits) {
  EXPECT_FALSE(texture_size_problem(16384, 4096));
  EXPECT_FALSE(texture_size_problem(1, 1));
  EXPECT_EQ(texture_size_problem(16385, 1).value_or(""),
            "16385x1 is over the texture limit of 16384 a side");
  EXPECT_EQ(texture_size_problem(8193, 8192).value_or(""),
            "8193x8192 is over the texture limit of 67108864 texels");
  EXPECT_EQ(texture_size_problem(0, 5).value_or(""), "0x5 has no texels");
}

TEST(MakeTexture, StoresRowsFromTheBottomUp) {
  Texture texture = grey_texture(1, 2, {10, 20});  // 10 on top
  EXPECT_EQ(texture.levels[0].rgba[0], 20);
  EXPECT_EQ(texture.levels[0].rgba[4], 10);
  EXPECT_NEAR(red(texture, sampler(TextureFilter::nearest), 0.5f, 0.25f), 20 * kStep, 1e-6f);
  EXPECT_NEAR(red(texture, sampler(TextureFilter::nearest), 0.5f, 0.75f), 10 * kStep, 1e-6f);
}

TEST(Bilinear, IsTheMeanOfFourTexelsAtTheCentreOfATwoByTwo) {
  Texture texture = grey_texture(2, 2, {0, 100, 200, 60});
  for (TextureWrap wrap :
       {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat})
    EXPECT_NEAR(red(texture, sampler(TextureFilter::bilinear, wrap), 0.5f, 0.5f), 90 * kStep,
                1e-6f);
}

TEST(Bilinear, IsTheTexelItselfAtATexelCentre) {
  Texture texture = noise_texture(8, 4, 2);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i)
      for (TextureWrap wrap :
           {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat}) {
        const Texel texel = sample_texture(texture, sampler(TextureFilter::bilinear, wrap),
                                           (float(i) + 0.5f) / 8, (float(j) + 0.5f) / 4, 0);
        const std::uint8_t* p = texture_detail::texel_at(texture.levels[0], i, j);
        EXPECT_NEAR(texel.color.r, p[0] * kStep, 1e-6f);
        EXPECT_NEAR(texel.color.b, p[2] * kStep, 1e-6f);
        EXPECT_NEAR(texel.alpha, p[3] * kStep, 1e-6f);
      }
}

// GL 2.1 section 3.8.8 in double, the wrap applied to each texel index: the sampler differs by
// its 8-bit weights and 8-bit rounding of each lerp only.
double gl_bilinear_red(const TextureLevel& level, TextureWrap wrap, double s, double t) {
  auto index = [&](int i, int size) {
    switch (wrap) {
      case TextureWrap::repeat: return ((i % size) + size) % size;
      case TextureWrap::clamp_to_edge: return std::clamp(i, 0, size - 1);
      case TextureWrap::mirrored_repeat: break;
    }
    const int period = ((i % (2 * size)) + 2 * size) % (2 * size);
    return period < size ? period : 2 * size - 1 - period;
  };
  auto wrapped = [&](double x) {
    if (wrap == TextureWrap::repeat) return x - std::floor(x);
    return x;
  };
  const double u = wrapped(s) * level.width - 0.5, v = wrapped(t) * level.height - 0.5;
  const int i0 = int(std::floor(u)), j0 = int(std::floor(v));
  const double a = u - i0, b = v - j0;
  auto at = [&](int i, int j) {
    return texture_detail::texel_at(level, index(i, level.width), index(j, level.height))[0] /
           255.0;
  };
  return (1 - a) * (1 - b) * at(i0, j0) + a * (1 - b) * at(i0 + 1, j0) +
         (1 - a) * b * at(i0, j0 + 1) + a * b * at(i0 + 1, j0 + 1);
}

TEST(Bilinear, IsGlLinearFilteringToWithinItsEightBitWeights) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-2.0f, 3.0f);
  for (auto [width, height] : {std::pair{16, 16}, std::pair{5, 7}}) {
    Texture texture = noise_texture(width, height, 3);
    for (TextureWrap wrap :
         {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat})
      for (int k = 0; k < 2000; ++k) {
        const float s = coordinate(random), t = coordinate(random);
        const double expected = gl_bilinear_red(texture.levels[0], wrap, s, t);
        // The fixed-point path: weights to 1/256 and three roundings; the float path: exact.
        const double tolerance = wrap == TextureWrap::mirrored_repeat ? 1e-4 : 2.0 / 255;
        ASSERT_NEAR(red(texture, sampler(TextureFilter::bilinear, wrap), s, t), expected, tolerance)
            << width << "x" << height << " wrap " << int(wrap) << " at " << s << ", " << t;
      }
  }
}

TEST(Wrap, PicksTheGlTexelOutsideZeroToOne) {
  Texture texture = grey_texture(4, 1, {10, 20, 30, 40});
  auto nearest = [&](TextureWrap wrap, float s) {
    return red(texture, sampler(TextureFilter::nearest, wrap), s, 0.5f) * 255;
  };
  EXPECT_NEAR(nearest(TextureWrap::repeat, -0.25f), 40, 1e-4);
  EXPECT_NEAR(nearest(TextureWrap::repeat, 1.25f), 20, 1e-4);
  EXPECT_NEAR(nearest(TextureWrap::clamp_to_edge, -0.25f), 10, 1e-4);
  EXPECT_NEAR(nearest(TextureWrap::clamp_to_edge, 1.25f), 40, 1e-4);
  EXPECT_NEAR(nearest(TextureWrap::mirrored_repeat, -0.25f), 20, 1e-4);
  EXPECT_NEAR(nearest(TextureWrap::mirrored_repeat, 1.25f), 40, 1e-4);
  EXPECT_NEAR(nearest(TextureWrap::mirrored_repeat, 2.25f), 20, 1e-4);
  // Linear: clamp_to_edge never reaches past the edge texel; repeat blends across the seam.
  auto linear = [&](TextureWrap wrap, float s) {
    return red(texture, sampler(TextureFilter::bilinear, wrap), s, 0.5f) * 255;
  };
  EXPECT_NEAR(linear(TextureWrap::clamp_to_edge, -0.25f), 10, 1e-4);
  EXPECT_NEAR(linear(TextureWrap::clamp_to_edge, 1.25f), 40, 1e-4);
  EXPECT_NEAR(linear(TextureWrap::repeat, 0.0f), 25, 1e-4);  // halfway between 40 and 10
  EXPECT_NEAR(linear(TextureWrap::mirrored_repeat, 0.0f), 10, 1e-4);
  EXPECT_NEAR(linear(TextureWrap::mirrored_repeat, 1.0f), 40, 1e-4);
}

TEST(Nearest, ChangesTexelExactlyAtTheBorder) {
  Texture texture = grey_texture(4, 1, {10, 20, 30, 40});
  for (TextureWrap wrap :
       {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat}) {
    auto at = [&](float s) {
      return red(texture, sampler(TextureFilter::nearest, wrap), s, 0.5f) * 255;
    };
    EXPECT_NEAR(at(0.25f), 20, 1e-4);
    EXPECT_NEAR(at(std::nextafter(0.25f, 0.0f)), 10, 1e-4);
    EXPECT_NEAR(at(0.5f), 30, 1e-4);
    EXPECT_NEAR(at(std::nextafter(0.5f, 0.0f)), 20, 1e-4);
  }
}

TEST(Sampler, GivesAConstantTextureAtEveryLevelOfDetail) {
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < 37 * 23; ++i) rgba.insert(rgba.end(), {17, 130, 250, 99});
  Texture texture = texture_of(37, 23, rgba);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> coordinate(-3.0f, 4.0f);
  for (TextureFilter filter :
       {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear})
    for (TextureWrap wrap :
         {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat})
      for (float lod : {-2.0f, 0.0f, 0.3f, 1.0f, 2.7f, 4.5f, 5.0f, 30.0f}) {
        const Texel texel = sample_texture(texture, sampler(filter, wrap), coordinate(random),
                                           coordinate(random), lod);
        EXPECT_NEAR(texel.color.r, 17 * kStep, 1e-6f);
        EXPECT_NEAR(texel.color.g, 130 * kStep, 1e-6f);
        EXPECT_NEAR(texel.color.b, 250 * kStep, 1e-6f);
        EXPECT_NEAR(texel.alpha, 99 * kStep, 1e-6f);
      }
}

TEST(Sampler, AcceptsAnyFloat) {
  Texture texture = noise_texture(6, 5, 9);
  const float odd[] = {std::nanf(""), INFINITY, -INFINITY, 1e30f, -1e30f, 3e9f, -0.0f};
  for (TextureFilter filter :
       {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear})
    for (TextureWrap wrap :
         {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat})
      for (float x : odd)
        for (float lod : {0.5f, std::nanf(""), INFINITY, -INFINITY}) {
          const Texel texel = sample_texture(texture, sampler(filter, wrap), x, 0.3f, lod);
          EXPECT_TRUE(texel.color.r >= 0 && texel.color.r <= 1);
          const Texel other = sample_texture(texture, sampler(filter, wrap), 0.3f, x, lod);
          EXPECT_TRUE(other.alpha >= 0 && other.alpha <= 1);
        }
}

TEST(Trilinear, BlendsTheTwoLevelsAroundTheLevelOfDetail) {
  Texture texture = grey_texture(2, 2, {200, 0, 0, 200});  // level 1: 100
  const SamplerSettings trilinear = sampler(TextureFilter::trilinear);
  // (0.25, 0.25) is the centre of the bottom-left texel, 0.
  EXPECT_NEAR(red(texture, trilinear, 0.25f, 0.25f, 0) * 255, 0, 1e-4);
  EXPECT_NEAR(red(texture, trilinear, 0.25f, 0.25f, 1) * 255, 100, 1e-4);
  EXPECT_NEAR(red(texture, trilinear, 0.25f, 0.25f, 7) * 255, 100, 1e-4);
  EXPECT_NEAR(red(texture, trilinear, 0.25f, 0.25f, -3) * 255, 0, 1e-4);
  // Halfway: the 8-bit weight 128 of 100 over 0.
  EXPECT_NEAR(red(texture, trilinear, 0.25f, 0.25f, 0.5f) * 255, 50, 1e-4);
  // Bilinear never leaves level 0.
  EXPECT_NEAR(red(texture, sampler(TextureFilter::bilinear), 0.25f, 0.25f, 5) * 255, 0, 1e-4);
}

TEST(LevelOfDetail, IsZeroForOneTexelAPixelAndOneForTwo) {
  Texture texture = noise_texture(256, 128, 4);
  EXPECT_EQ(level_of_detail(texture, 1.0f / 256, 0, 0, 1.0f / 128), 0.0f);
  EXPECT_EQ(level_of_detail(texture, 2.0f / 256, 0, 0, 2.0f / 128), 1.0f);
  EXPECT_EQ(level_of_detail(texture, 8.0f / 256, 0, 0, 1.0f / 128), 3.0f);  // the larger axis
  EXPECT_EQ(level_of_detail(texture, 0.5f / 256, 0, 0, 0.5f / 128), -1.0f);
  // Rotated by 30 degrees, still one texel a pixel.
  const float c = std::cos(0.5236f), s = std::sin(0.5236f);
  EXPECT_NEAR(level_of_detail(texture, c / 256, s / 128, -s / 256, c / 128), 0.0f, 1e-6f);
  // Between powers of two, llvmpipe's piecewise-linear log2: rho^2 = 2 gives 0.5, 3 gives 0.75.
  EXPECT_NEAR(level_of_detail(texture, std::sqrt(2.0f) / 256, 0, 0, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(level_of_detail(texture, std::sqrt(3.0f) / 256, 0, 0, 0), 0.75f, 1e-6f);
}

TEST(LevelOfDetail, IsVeryNegativeForNoChange) {
  Texture texture = noise_texture(4, 4, 4);
  EXPECT_LT(level_of_detail(texture, 0, 0, 0, 0), -60.0f);
}

TEST(LerpPairs, IsLlvmpipesEightBitLerpOnTwoChannelsAtOnce) {
  namespace sampling = simd::PHONG_SIMD_TARGET::sampling;
  for (std::uint32_t w = 0; w < 256; ++w)
    for (int a = 0; a < 256; ++a)
      for (int b = 0; b < 256; ++b) {
        // The other field holds b and a swapped: a carry out of the low one would show there.
        const std::uint32_t pa = std::uint32_t(a) | std::uint32_t(b) << 16;
        const std::uint32_t pb = std::uint32_t(b) | std::uint32_t(a) << 16;
        const std::uint32_t got = sampling::lerp8_pairs(pa, pb, w);
        ASSERT_EQ(int(got & 0xffff), sampling::lerp8(a, b, int(w))) << a << " " << b << " " << w;
        ASSERT_EQ(int(got >> 16), sampling::lerp8(b, a, int(w))) << a << " " << b << " " << w;
      }
}

// Four lanes of the sampler against four scalar samples, bit for bit, every channel.
void expect_lanes_match_scalar(const Texture& texture, const SamplerSettings& settings,
                               const float (&s)[4], const float (&t)[4], const float (&lod)[4],
                               const std::string& what) {
  namespace sampling = simd::PHONG_SIMD_TARGET::sampling;
  using Floats = simd::PHONG_SIMD_TARGET::LaneVectors<4>::Float;
  Floats vs, vt, vlod;
  std::memcpy(&vs, s, sizeof vs);
  std::memcpy(&vt, t, sizeof vt);
  std::memcpy(&vlod, lod, sizeof vlod);
  const sampling::RgbaF<Floats> lanes = sampling::sample(texture, settings, vs, vt, vlod);
  for (int k = 0; k < 4; ++k) {
    const Texel one = sample_texture(texture, settings, s[k], t[k], lod[k]);
    const float expected[4] = {one.color.r, one.color.g, one.color.b, one.alpha};
    for (int c = 0; c < 4; ++c) {
      const float got = lanes.c[c][k];
      ASSERT_EQ(std::memcmp(&got, &expected[c], sizeof got), 0)
          << what << " lane " << k << " channel " << c << ": s " << s[k] << " t " << t[k] << " lod "
          << lod[k] << ": " << got << " != " << expected[c];
    }
  }
}

TEST(SamplerLanes, GiveTheScalarSamplersBitsForEveryFilterAndWrap) {
  // Power-of-two and odd sizes, a texture of one texel; coordinates from far outside [0, 1],
  // near texel borders and special values; levels of detail across the chain and beyond it,
  // different in each lane (each lane its own mip levels).
  const Texture textures[] = {noise_texture(64, 64, 1),
                              noise_texture(37, 29, 2),
                              noise_texture(1, 1, 3),
                              noise_texture(256, 4, 4),
                              with_encoding(noise_texture(64, 64, 5), ColorEncoding::srgb),
                              with_encoding(noise_texture(37, 29, 6), ColorEncoding::srgb)};
  const float specials[] = {0.0f,
                            -0.0f,
                            1.0f,
                            -1.0f,
                            0.5f,
                            1e-9f,
                            -1e-9f,
                            2.0f,
                            -2.0f,
                            3e7f,
                            -3e7f,
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::denorm_min()};
  std::mt19937 random(7);
  std::uniform_real_distribution<float> near(-2.5f, 2.5f), far(-1e4f, 1e4f), lods(-3, 12);
  std::uniform_int_distribution<int> special(0, int(std::size(specials)) - 1), kind(0, 9);
  auto coordinate = [&] {
    const int k = kind(random);
    if (k == 0) return specials[special(random)];
    if (k == 1) return far(random);
    if (k == 2) return std::round(near(random) * 64) / 64;  // on texel borders of 64 and less
    return near(random);
  };
  auto level = [&] {
    const int k = kind(random);
    if (k == 0) return specials[special(random)];
    if (k == 1) return std::round(lods(random));  // whole levels: no blend
    return lods(random);
  };
  const TextureWrap wraps[] = {TextureWrap::repeat, TextureWrap::clamp_to_edge,
                               TextureWrap::mirrored_repeat};
  for (const Texture& texture : textures)
    for (TextureFilter filter :
         {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear})
      for (TextureWrap wrap_s : wraps)
        for (TextureWrap wrap_t : wraps) {
          const SamplerSettings settings{.wrap_s = wrap_s, .wrap_t = wrap_t, .filter = filter};
          const std::string what = std::string(name_of_encoding(texture)) +
                                   std::to_string(texture.levels[0].width) + "x" +
                                   std::to_string(texture.levels[0].height) + " filter " +
                                   std::to_string(int(filter)) + " wraps " +
                                   std::to_string(int(wrap_s)) + "," + std::to_string(int(wrap_t));
          for (int i = 0; i < 3000; ++i) {
            float s[4], t[4], lod[4];
            for (int k = 0; k < 4; ++k) s[k] = coordinate(), t[k] = coordinate(), lod[k] = level();
            if (i % 3 == 0)  // every lane at one level, as most groups of pixels are
              for (float& l : lod) l = lod[0];
            expect_lanes_match_scalar(texture, settings, s, t, lod, what);
          }
        }
}

TEST(SamplerLanes, GiveTheScalarLevelOfDetail) {
  namespace sampling = simd::PHONG_SIMD_TARGET::sampling;
  using Floats = simd::PHONG_SIMD_TARGET::LaneVectors<4>::Float;
  const Texture texture = noise_texture(37, 29, 2);
  std::mt19937 random(8);
  std::uniform_real_distribution<float> exponent(-30, 10), value(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    float d[4][4];
    for (auto& lane : d)
      for (float& v : lane) v = value(random) * std::exp2(exponent(random));
    Floats v[4];
    for (int k = 0; k < 4; ++k)
      for (int lane = 0; lane < 4; ++lane) v[k][lane] = d[lane][k];
    const Floats lanes = sampling::level_of_detail(37.0f, 29.0f, v[0], v[1], v[2], v[3]);
    for (int lane = 0; lane < 4; ++lane) {
      const float expected =
          level_of_detail(texture, d[lane][0], d[lane][1], d[lane][2], d[lane][3]);
      const float got = lanes[lane];
      ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << got << " != " << expected;
    }
  }
}

}  // namespace
}  // namespace phong
