// libFuzzer target: the image size parser ("1920x1080", src/frontend).
#include "phong/frontend/frame.hpp"
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = parse_image_size(text);
  if (!parsed) return 0;
  auto [width, height] = *parsed;
  fuzz::require(width >= 1 && width <= 65536 && height >= 1 && height <= 65536,
                "each side is 1 to 65536");
  // Accepted text is digits, one 'x', digits: nothing else slips through.
  std::size_t xs = 0;
  for (char c : text) {
    if (c == 'x') ++xs;
    else fuzz::require(c >= '0' && c <= '9', "only digits around the x");
  }
  fuzz::require(xs == 1, "exactly one x");
  return 0;
}
