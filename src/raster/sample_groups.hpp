// A pixel's samples grouped by the triangle each shows (the resolve shades each group once, at
// the mean of its samples, weighted by their count), and a tile row's pixels as runs of one
// triangle shown whole: what the resolves read of a tile's visibility buffer.
#pragma once

#include "pipeline.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

namespace phong::raster {

// The most samples per pixel a frame takes.
inline constexpr int kMaxSamples = 64;

// The samples of one pixel that show one triangle: where the resolve shades them, and their
// weight.
struct SampleGroup {
  std::uint32_t triangle;
  int count;
  int sum_x, sum_y;  // of the samples' offsets, 1/256 pixel
  // Where the group is shaded: the mean of its samples, in image pixels.
  double mean_x(int px) const { return px + mean_offset(sum_x); }
  double mean_y(int py) const { return py + mean_offset(sum_y); }
  // sum / (count * 256) in pixels. For a count that is a power of two (a group of 1, 2 or 4 of
  // a 4-sample pixel's samples, not one of 3) as a product with the exact reciprocal: the
  // quotient's bits without a division, which was the longest wait of a mixed pixel's resolve.
  double mean_offset(int sum) const {
    static constexpr double kReciprocal[] = {1.0 / 256, 1.0 / 512, 1.0 / 1024, 1.0 / 2048,
                                             1.0 / 4096};
    const auto n = unsigned(count);
    if ((n & (n - 1)) == 0 && n <= 16) return double(sum) * kReciprocal[std::countr_zero(n)];
    return double(sum) / (double(count) * kSubpixel);
  }
};

// A pixel's samples (ids: the triangle each shows, or kNoTriangle) grouped by triangle, in the
// order of first appearance; returns the number of groups. Four samples (the common count) go
// through a form without a branch per sample, as does a pixel of one triangle at any other
// count; both must give what group_samples_one_by_one gives.
int group_samples(const std::uint32_t* ids, const std::vector<std::array<int, 2>>& offsets,
                  std::array<SampleGroup, kMaxSamples>& groups);
int group_samples_one_by_one(const std::uint32_t* ids,
                             const std::vector<std::array<int, 2>>& offsets,
                             std::array<SampleGroup, kMaxSamples>& groups);

// Marks a pixel whose samples show more than one triangle (or a triangle and the background):
// whole_pixel_ids' value for it.
inline constexpr std::uint32_t kMixedPixel = 0xfffffffeu;

// For `pixels` pixels of a row of the visibility buffer (`samples` ids each): the triangle all
// of a pixel's samples show, or kMixedPixel; whole_pixel_id for one pixel.
void whole_pixel_ids(const std::uint32_t* ids, int samples, int pixels, std::uint32_t* out);
std::uint32_t whole_pixel_id(const std::uint32_t* ids, int samples);

// The end of the run of equal triangle ids that starts at ids[begin]: the first index up to
// last + 1 whose id differs.
int run_end(const std::uint32_t* ids, int begin, int last);

}  // namespace phong::raster
