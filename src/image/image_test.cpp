#include "phong/image/image.hpp"

#include <gtest/gtest.h>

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
  EXPECT_NE(r.error().message.find(".png or .exr"), std::string::npos);
}

}  // namespace
}  // namespace phong
