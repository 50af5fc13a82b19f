// --encoding: how PNG and JPEG files hold the colour, checked against the EXR of the same
// frame (always linear, read with OpenEXR) and against the PNG's own chunks.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "phong/image/image.hpp"
#include "phong/math/srgb.hpp"
#include "support/openexr_read_back.hpp"

#include <cmath>
#include <filesystem>
#include <string>

namespace phong::test {
namespace {

namespace fs = std::filesystem;

const std::string kBox =
    std::string(PHONG_ASSIMP_MODELS) + "/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";

std::string temp(const std::string& name) { return ::testing::TempDir() + "encoding_" + name; }

// Whether the PNG at path has a chunk of this type before its pixels.
bool has_chunk(const std::string& path, const std::string& type) {
  const std::string bytes = read_all(path);
  const std::size_t pixels = bytes.find("IDAT");
  const std::size_t found = bytes.find(type);
  return found != std::string::npos && found < pixels;
}

// The 8-bit levels of a PNG, as read_png gives them (level / 255).
int level_of(float read) { return int(std::lround(read * 255.0f)); }

TEST(CliEncoding, AGltfModelIsWrittenSrgbEncodedWithItsChunk) {
  const std::string png = temp("box.png"), exr = temp("box.exr"), flat = temp("box_linear.png");
  const std::string size = " --size 96x72 --samples 1 -q";
  ASSERT_EQ(run_phong("render " + kBox + size + " -o " + png).exit_code, 0);
  ASSERT_EQ(run_phong("render " + kBox + size + " -o " + exr).exit_code, 0);
  ASSERT_EQ(run_phong("render " + kBox + size + " --encoding linear -o " + flat).exit_code, 0);
  EXPECT_TRUE(has_chunk(png, "sRGB"));
  EXPECT_TRUE(has_chunk(png, "gAMA"));
  EXPECT_FALSE(has_chunk(flat, "sRGB"));
  EXPECT_FALSE(has_chunk(flat, "gAMA"));
  const Image light = read_back_with_openexr(exr).image;
  auto encoded = read_png(png), linear = read_png(flat);
  ASSERT_TRUE(encoded && linear);
  int brighter = 0;
  for (std::size_t i = 0; i < light.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = (&light.pixels[i].r)[c];
      ASSERT_EQ(level_of((&encoded.value().pixels[i].r)[c]), srgb8_of_linear(v)) << i;
      ASSERT_EQ(level_of((&linear.value().pixels[i].r)[c]), to_unorm8(v)) << i;
      brighter += srgb8_of_linear(v) > to_unorm8(v);
    }
  EXPECT_GT(brighter, int(light.pixels.size()));  // most channels: sRGB lifts the darks
}

TEST(CliEncoding, SixteenBitPngsAreEncodedToo) {
  const std::string png = temp("box16.png"), exr = temp("box16.exr");
  const std::string size = " --size 48x36 --samples 1 -q";
  ASSERT_EQ(run_phong("render " + kBox + size + " --16bit -o " + png).exit_code, 0);
  ASSERT_EQ(run_phong("render " + kBox + size + " -o " + exr).exit_code, 0);
  EXPECT_TRUE(has_chunk(png, "sRGB"));
  const Image light = read_back_with_openexr(exr).image;
  auto encoded = read_png(png);
  ASSERT_TRUE(encoded);
  for (std::size_t i = 0; i < light.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      // The stored 16-bit value (read_png ignores the chunks): the encoded light.
      const double expected = 65535.0 * srgb_encode((&light.pixels[i].r)[c]);
      ASSERT_NEAR(65535.0 * (&encoded.value().pixels[i].r)[c], expected, 0.51) << i;
    }
}

TEST(CliEncoding, SceneFilesStayLinearUnlessTheySayOtherwise) {
  const std::string plain = temp("builtin.png"), set = temp("builtin_srgb.png"),
                    flag = temp("builtin_flag.png");
  ASSERT_EQ(run_phong("render -q --size 64x36 -o " + plain).exit_code, 0);
  ASSERT_EQ(
      run_phong("render -q --size 64x36 --set '/image/encoding=\"srgb\"' -o " + set).exit_code, 0);
  ASSERT_EQ(run_phong("render -q --size 64x36 --encoding srgb -o " + flag).exit_code, 0);
  EXPECT_FALSE(has_chunk(plain, "sRGB"));
  EXPECT_TRUE(has_chunk(set, "sRGB"));
  EXPECT_EQ(read_all(set), read_all(flag));
  EXPECT_NE(read_all(plain), read_all(set));
}

TEST(CliEncoding, AnUnknownEncodingExitsTwoNamingIt) {
  auto flag = run_phong("render -q --encoding gamma -o " + temp("x.png"));
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_NE(flag.err.find("encoding: \"gamma\" is not one of linear, srgb"), std::string::npos)
      << flag.err;
  auto scene = run_phong("render -q --set '/image/encoding=\"gamma\"' -o " + temp("x.png"));
  EXPECT_EQ(scene.exit_code, 2);
  EXPECT_NE(scene.err.find("/image/encoding"), std::string::npos) << scene.err;
  EXPECT_FALSE(fs::exists(temp("x.png")));
}

TEST(CliEncoding, TheSceneSavedForAGltfModelDrawsTheSameBytes) {
  const std::string direct = temp("direct.png"), saved = temp("saved.json"),
                    again = temp("again.png");
  ASSERT_EQ(run_phong("render -q " + kBox + " --size 64x48 -o " + direct + " --save-scene " + saved)
                .exit_code,
            0);
  EXPECT_NE(read_all(saved).find("\"encoding\": \"srgb\""), std::string::npos);
  ASSERT_EQ(run_phong("render -q " + saved + " -o " + again).exit_code, 0);
  EXPECT_EQ(read_all(direct), read_all(again));
}

}  // namespace
}  // namespace phong::test
