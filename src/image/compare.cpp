#include "phong/image/compare.hpp"

#include <cmath>
#include <limits>

namespace phong {

ImageComparison compare_images(const Image& a, const Image& b, std::optional<Color> background) {
  ImageComparison r;
  r.pixels = a.pixels.size();
  r.difference = Image(a.width, a.height);
  std::uint8_t bg[3] = {0, 0, 0};
  if (background)
    for (std::size_t k = 0; k < 3; ++k) bg[k] = to_unorm8((*background)[k]);
  double squared_error = 0;
  for (std::size_t i = 0; i < r.pixels; ++i) {
    std::uint8_t pa[3], pb[3];
    bool a_is_bg = true, b_is_bg = true;
    int worst = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      pa[k] = to_unorm8(a.pixels[i][k]);
      pb[k] = to_unorm8(b.pixels[i][k]);
      a_is_bg = a_is_bg && pa[k] == bg[k];
      b_is_bg = b_is_bg && pb[k] == bg[k];
      int d = std::abs(int(pa[k]) - int(pb[k]));
      worst = std::max(worst, d);
      squared_error += double(d) * d;
      r.difference.pixels[i][k] = std::min(1.0f, float(d) * 16 / 255);
    }
    if (!background) a_is_bg = b_is_bg = false;
    if (a_is_bg != b_is_bg) {
      ++r.coverage_mismatch;
    } else if (!a_is_bg) {
      ++r.both_covered;
      r.within_one += worst <= 1;
      r.largest_difference = std::max(r.largest_difference, worst);
    }
  }
  double mse = r.pixels ? squared_error / (3.0 * double(r.pixels)) : 0;
  r.psnr_db = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  return r;
}

}  // namespace phong
