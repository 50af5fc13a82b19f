#include "sample_groups.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace phong {
namespace {

using namespace testing;

TEST(Render, FourSamplesGroupAsOneByOne) {
  // Every pattern of four samples over four triangles and the background: group_samples' form
  // for four samples must give the groups of the one-by-one loop, in the same order (the
  // resolve adds their colours in that order).
  const std::vector<std::array<int, 2>> offsets = raster::sample_offsets(4);
  const std::uint32_t choices[] = {7, 8, 9, 10, raster::kNoTriangle};
  std::array<raster::SampleGroup, raster::kMaxSamples> fast, plain;
  for (int pattern = 0; pattern < 5 * 5 * 5 * 5; ++pattern) {
    std::uint32_t ids[4];
    for (int s = 0, p = pattern; s < 4; ++s, p /= 5) ids[s] = choices[p % 5];
    const int count = raster::group_samples(ids, offsets, fast);
    ASSERT_EQ(count, raster::group_samples_one_by_one(ids, offsets, plain))
        << "pattern " << pattern;
    for (int g = 0; g < count; ++g) {
      ASSERT_EQ(fast[g].triangle, plain[g].triangle) << "pattern " << pattern << ", group " << g;
      ASSERT_EQ(fast[g].count, plain[g].count) << "pattern " << pattern << ", group " << g;
      ASSERT_EQ(fast[g].sum_x, plain[g].sum_x) << "pattern " << pattern << ", group " << g;
      ASSERT_EQ(fast[g].sum_y, plain[g].sum_y) << "pattern " << pattern << ", group " << g;
    }
  }
}

TEST(Render, SamplesOfOnePixelGroupAsOneByOneAtEveryCount) {
  // group_samples' shortcut for a pixel of one triangle (or of the background) must give the
  // one-by-one loop's groups; a pixel mixed anywhere, even in its last sample, goes the loop's way.
  for (int samples : {2, 3, 5, 8, 16, 17, 32, 48, 64}) {
    const std::vector<std::array<int, 2>> offsets = raster::sample_offsets(samples);
    std::array<raster::SampleGroup, raster::kMaxSamples> fast, plain;
    for (int mixed_at = -1; mixed_at < samples; ++mixed_at)
      for (std::uint32_t id : {std::uint32_t(3), raster::kNoTriangle}) {
        std::vector<std::uint32_t> ids(std::size_t(samples), id);
        if (mixed_at >= 0) ids[std::size_t(mixed_at)] = 9;
        const std::string what = std::to_string(samples) + " samples, mixed at " +
                                 std::to_string(mixed_at) + ", id " + std::to_string(id);
        const int count = raster::group_samples(ids.data(), offsets, fast);
        ASSERT_EQ(count, raster::group_samples_one_by_one(ids.data(), offsets, plain)) << what;
        ASSERT_EQ(count, (id != raster::kNoTriangle) + (mixed_at >= 0)) << what;
        for (int g = 0; g < count; ++g) {
          ASSERT_EQ(fast[g].triangle, plain[g].triangle) << what << ", group " << g;
          ASSERT_EQ(fast[g].count, plain[g].count) << what << ", group " << g;
          ASSERT_EQ(fast[g].sum_x, plain[g].sum_x) << what << ", group " << g;
          ASSERT_EQ(fast[g].sum_y, plain[g].sum_y) << what << ", group " << g;
        }
      }
  }
}

}  // namespace
}  // namespace phong
