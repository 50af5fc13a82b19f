// to_unorm8 on its own, so that the build without image codecs (WebAssembly) has the same
// conversion as the PNG encoder.
#include "phong/image/image.hpp"

namespace phong {

std::uint8_t to_unorm8(float v) {
  // v > 0 is false for NaN, so NaN (a bug upstream) becomes 0 and the cast is never UB.
  float c = v > 0 ? v : 0;
  c = c < 1 ? c : 1;
  return std::uint8_t(c * 255 + 0.5f);
}

}  // namespace phong
