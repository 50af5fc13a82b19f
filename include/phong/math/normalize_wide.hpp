// normalize_wide_or_zero: a unit vector computed in double, for directions read from files,
// whose float squares would overflow or underflow in normalize_or_zero.
#pragma once

#include "phong/math/vec.hpp"

#include <cmath>

namespace phong {

// Unit vector along a finite a; zero stays zero. normalize_or_zero's float squares overflow for
// components near 3.4e38 (giving zero) and underflow for tiny ones such as 1e-30 (calling them
// zero), while the squares of any float fit a double. Not for per-pixel paths.
inline Vec3 normalize_wide_or_zero(const Vec3& a) {
  const double x = a.x, y = a.y, z = a.z, len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0)) return {};
  return {float(x / len), float(y / len), float(z / len)};
}

}  // namespace phong
