// Comparing two images as the OpenGL conformance work needs: coverage (which pixels show
// something other than the background), agreement in 8-bit steps where both cover, PSNR, and
// a difference image.
#pragma once

#include "phong/image/image.hpp"

#include <optional>

namespace phong {

struct ImageComparison {
  std::size_t pixels = 0;
  std::size_t coverage_mismatch = 0;  // covered in one image, background in the other
  std::size_t both_covered = 0;
  std::size_t within_one = 0;  // of both_covered: every channel within 1/255
  int largest_difference = 0;  // in 1/255 steps, over both_covered
  double psnr_db = 0;          // over all pixels, 8-bit; infinite when identical
  Image difference;            // |a - b| per channel, scaled by 16 so small errors show

  double coverage_mismatch_share() const {
    return pixels ? double(coverage_mismatch) / double(pixels) : 0;
  }
  double within_one_share() const {
    return both_covered ? double(within_one) / double(both_covered) : 1;
  }
};

// Without a background every pixel counts as covered in both. Images must be the same size.
ImageComparison compare_images(const Image& a, const Image& b, std::optional<Color> background);

// Coverage by surface rather than by background: surface_a and surface_b are images of which
// triangle covers each pixel (any exact colour per triangle, black where none). A pixel where
// they differ is a coverage mismatch, as a pixel covered only in one image is; colours are
// compared where both show the same triangle.
ImageComparison compare_images_by_surface(const Image& a, const Image& b, const Image& surface_a,
                                          const Image& surface_b);

}  // namespace phong
