#include "phong/image/image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace phong {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

TEST(Unorm8, RoundsToNearestAndClamps) {
  EXPECT_EQ(to_unorm8(0), 0);
  EXPECT_EQ(to_unorm8(1), 255);
  EXPECT_EQ(to_unorm8(0.5f), 128);  // 127.5 rounds up
  EXPECT_EQ(to_unorm8(-3), 0);
  EXPECT_EQ(to_unorm8(7), 255);
  EXPECT_EQ(to_unorm8(100.4f / 255), 100);
}

TEST(Png, RoundTripsEightBitValuesExactly) {
  Image image(3, 2);
  for (int i = 0; i < 6; ++i) image.pixels[i] = {float(i * 40) / 255.0f, 1.0f, 0.0f};
  auto path = temp_path("round_trip.png");
  ASSERT_TRUE(write_png(path, image));
  auto back = read_png(path);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back.value().width, 3);
  ASSERT_EQ(back.value().height, 2);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(to_unorm8(back.value().pixels[i].r), i * 40);
}

TEST(Png, ReportsANonPngFileByName) {
  auto path = temp_path("not_a.png");
  std::ofstream(path) << "hello";
  auto r = read_png(path);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("not_a.png"), std::string::npos);
}

TEST(AtomicWrite, LeavesNoFileWhenTheFolderDoesNotExist) {
  auto path = temp_path("no/such/folder/out.png");
  auto r = write_png(path, Image(2, 2));
  EXPECT_FALSE(r);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(AtomicWrite, ReplacesAnExistingFileAndLeavesNoTemporary) {
  auto dir = temp_path("atomic_dir");
  std::filesystem::create_directories(dir);
  auto path = dir / "out.exr";
  std::ofstream(path) << "old";
  ASSERT_TRUE(write_image(path, Image(4, 4, {2, 0.5f, 0})));
  int files = 0;
  for (auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
  EXPECT_GT(std::filesystem::file_size(path), 3u);
}

TEST(WriteImage, RejectsAnUnknownExtension) {
  auto r = write_image(temp_path("out.bmp"), Image(1, 1));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("(use .png, .exr or .jpg)"), std::string::npos)
      << r.error().message;
}

}  // namespace
}  // namespace phong

#include "phong/image/compare.hpp"

namespace phong {
namespace {

TEST(Compare, CountsCoverageAgreementAndTheLargestDifference) {
  Color bg{0, 0, 1};
  Image a(4, 1, bg), b(4, 1, bg);
  a.pixels[0] = b.pixels[0] = {0.5f, 0.5f, 0.5f};  // same
  a.pixels[1] = {0.5f, 0.5f, 0.5f};
  b.pixels[1] = {0.5f + 1.0f / 255, 0.5f, 0.5f};  // one step apart
  a.pixels[2] = {0.2f, 0.2f, 0.2f};
  b.pixels[2] = {0.2f + 3.0f / 255, 0.2f, 0.2f};  // three steps apart
  a.pixels[3] = {1, 1, 1};                        // covered only in a
  ImageComparison r = compare_images(a, b, bg);
  EXPECT_EQ(r.coverage_mismatch, 1u);
  EXPECT_EQ(r.both_covered, 3u);
  EXPECT_EQ(r.within_one, 2u);
  EXPECT_EQ(r.largest_difference, 3);
  EXPECT_TRUE(std::isfinite(r.psnr_db));
}

TEST(Compare, IdenticalImagesHaveInfinitePsnr) {
  Image a(3, 3, {0.3f, 0.6f, 0.9f});
  ImageComparison r = compare_images(a, a, std::nullopt);
  EXPECT_EQ(r.both_covered, 9u);
  EXPECT_EQ(r.within_one_share(), 1.0);
  EXPECT_TRUE(std::isinf(r.psnr_db));
}

}  // namespace
}  // namespace phong
