// to_unorm8 (phong/image/image.hpp) for the build without image codecs, where png_file.cpp,
// its home, is left out.
// TODO(issue 8): move to_unorm8 into a codec-free source of src/image so that both builds
// share one definition; this copy must stay identical to png_file.cpp's until then.
#include "phong/image/image.hpp"

namespace phong {

std::uint8_t to_unorm8(float v) {
  float c = v < 0 ? 0 : v > 1 ? 1 : v;
  if (!(c == c)) c = 0;  // NaN is a bug upstream; never UB in the cast
  return std::uint8_t(c * 255 + 0.5f);
}

}  // namespace phong
