// --background: a colour in place of the scene's, or none (transparent): an RGBA PNG whose
// colour is straight (not multiplied by alpha), read back with phong's PNG decoder (libpng).
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "phong/texture/texture.hpp"
#include "support/openexr_read_back.hpp"

#include <string>

namespace phong::test {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "background_" + name; }

const std::string kSize = " --size 120x80 --samples 4 -q";

Texture read_back(const std::string& path) {
  auto read = load_texture(path);
  EXPECT_TRUE(read) << read.error().message;
  return read ? std::move(read).value() : Texture{};
}

TEST(CliBackground, TransparentWritesAnRgbaPngWhoseCoveredPixelsAreTheOpaqueImages) {
  const std::string clear = temp("clear.png"), solid = temp("solid.png");
  ASSERT_EQ(run_phong("render" + kSize + " --background transparent -o " + clear).exit_code, 0);
  ASSERT_EQ(run_phong("render" + kSize + " -o " + solid).exit_code, 0);
  const Texture a = read_back(clear), b = read_back(solid);
  ASSERT_EQ(a.source_channels, 4);
  ASSERT_EQ(b.source_channels, 3);
  const std::vector<std::uint8_t>&p = a.levels[0].rgba, &q = b.levels[0].rgba;
  ASSERT_EQ(p.size(), q.size());
  int covered = 0, empty = 0, partial = 0;
  for (std::size_t i = 0; i < p.size(); i += 4) {
    if (p[i + 3] == 255) {
      ++covered;  // wholly covered: the surface's colour, as over any background
      for (int k = 0; k < 3; ++k) ASSERT_EQ(p[i + k], q[i + k]) << "pixel " << i / 4;
    } else if (p[i + 3] == 0) {
      ++empty;
      for (int k = 0; k < 3; ++k) ASSERT_EQ(p[i + k], 0) << "pixel " << i / 4;
    } else {
      ++partial;  // an edge: some of its samples
    }
  }
  EXPECT_GT(covered, 1000);
  EXPECT_GT(empty, 100);
  EXPECT_GT(partial, 10);
}

TEST(CliBackground, AColourReplacesTheScenesAndSixteenBitsKeepTheAlpha) {
  const std::string red = temp("red.png"), deep = temp("deep.png");
  ASSERT_EQ(run_phong("render" + kSize + " --background 1,0,0 -o " + red).exit_code, 0);
  const Texture r = read_back(red);
  ASSERT_EQ(r.source_channels, 3);
  const TextureLevel& level = r.levels[0];  // rows from the bottom: the top-left pixel
  const std::uint8_t* corner = &level.rgba[std::size_t(level.height - 1) * level.width * 4];
  EXPECT_EQ(corner[0], 255);
  EXPECT_EQ(corner[1], 0);
  EXPECT_EQ(corner[2], 0);
  ASSERT_EQ(run_phong("render" + kSize + " --background transparent --16bit -o " + deep).exit_code,
            0);
  const std::string bytes = read_all(deep);
  ASSERT_GT(bytes.size(), 26u);
  EXPECT_EQ(int(std::uint8_t(bytes[24])), 16);  // IHDR's bit depth
  EXPECT_EQ(int(std::uint8_t(bytes[25])), 6);   // and colour type: RGBA
}

TEST(CliBackground, TransparentWritesAnExrWithAnAChannelThatIsThePngsAlpha) {
  const std::string exr = temp("clear.exr"), png = temp("clear_too.png");
  ASSERT_EQ(run_phong("render" + kSize + " --background transparent -o " + exr).exit_code, 0);
  ASSERT_EQ(run_phong("render" + kSize + " --background transparent -o " + png).exit_code, 0);
  const std::optional<Image> alpha = read_back_with_openexr(exr).alpha;
  ASSERT_TRUE(alpha);
  const Texture p = read_back(png);
  const TextureLevel& level = p.levels[0];
  ASSERT_EQ(level.width, alpha->width);
  ASSERT_EQ(level.height, alpha->height);
  for (int y = 0; y < alpha->height; ++y)
    for (int x = 0; x < alpha->width; ++x) {
      // The texture's rows run from the bottom, the EXR's from the top.
      const std::size_t i = (std::size_t(level.height - 1 - y) * level.width + x) * 4 + 3;
      ASSERT_EQ(level.rgba[i], to_unorm8(alpha->at(x, y).r)) << x << ", " << y;
    }
  const std::optional<Image> opaque_alpha = [&] {
    const std::string solid = temp("solid.exr");
    EXPECT_EQ(run_phong("render" + kSize + " -o " + solid).exit_code, 0);
    return read_back_with_openexr(solid).alpha;
  }();
  EXPECT_FALSE(opaque_alpha);  // over a background: R, G and B only
}

TEST(CliBackground, RefusesWhatCannotHoldItWithExitTwo) {
  const RunResult jpeg =
      run_phong("render" + kSize + " --background transparent -o " + temp("x.jpg"));
  EXPECT_EQ(jpeg.exit_code, 2);
  EXPECT_NE(jpeg.err.find("JPEG, which has no alpha channel"), std::string::npos) << jpeg.err;
  const RunResult text = run_phong("render" + kSize + " --background red -o " + temp("y.png"));
  EXPECT_EQ(text.exit_code, 2);
  EXPECT_NE(text.err.find("background: \"red\" is not r,g,b"), std::string::npos) << text.err;
  const RunResult negative =
      run_phong("render" + kSize + " --background 0,-1,0 -o " + temp("z.png"));
  EXPECT_EQ(negative.exit_code, 2);
}

}  // namespace
}  // namespace phong::test
