#include "phong/image/compare.hpp"

#include <cmath>
#include <limits>

namespace phong {

namespace {

// covered(i) says whether pixel i is covered in each image and by the same surface.
struct Coverage {
  bool a, b, same;
};

template <class CoverageOf>
ImageComparison compare_with(const Image& a, const Image& b, CoverageOf&& coverage_of) {
  ImageComparison r;
  r.pixels = a.pixels.size();
  r.difference = Image(a.width, a.height);
  double squared_error = 0;
  for (std::size_t i = 0; i < r.pixels; ++i) {
    int worst = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      int d = std::abs(int(to_unorm8(a.pixels[i][k])) - int(to_unorm8(b.pixels[i][k])));
      worst = std::max(worst, d);
      squared_error += double(d) * d;
      r.difference.pixels[i][k] = std::min(1.0f, float(d) * 16 / 255);
    }
    Coverage c = coverage_of(i);
    if (c.a != c.b || !c.same) {
      ++r.coverage_mismatch;
    } else if (c.a) {
      ++r.both_covered;
      r.within_one += worst <= 1;
      r.largest_difference = std::max(r.largest_difference, worst);
    }
  }
  double mse = r.pixels ? squared_error / (3.0 * double(r.pixels)) : 0;
  r.psnr_db =
      mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  return r;
}

bool same_bytes(const Color& x, const Color& y) {
  for (std::size_t k = 0; k < 3; ++k)
    if (to_unorm8(x[k]) != to_unorm8(y[k])) return false;
  return true;
}

}  // namespace

ImageComparison compare_images(const Image& a, const Image& b, std::optional<Color> background) {
  return compare_with(a, b, [&](std::size_t i) {
    if (!background) return Coverage{true, true, true};
    return Coverage{!same_bytes(a.pixels[i], *background), !same_bytes(b.pixels[i], *background),
                    true};
  });
}

ImageComparison compare_images_by_surface(const Image& a, const Image& b, const Image& surface_a,
                                          const Image& surface_b) {
  const Color none{};
  return compare_with(a, b, [&](std::size_t i) {
    return Coverage{!same_bytes(surface_a.pixels[i], none), !same_bytes(surface_b.pixels[i], none),
                    same_bytes(surface_a.pixels[i], surface_b.pixels[i])};
  });
}
}  // namespace phong
