// libFuzzer target: the image size parser ("1920x1080", src/frontend) and the check every front
// end's size goes through (check_render_overrides).
#include "phong/frontend/render_overrides.hpp"
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = parse_size_text(text);
  if (!parsed) return 0;
  // Accepted text is digits, one 'x', digits: nothing else slips through.
  std::size_t xs = 0;
  for (char c : text) {
    if (c == 'x')
      ++xs;
    else
      fuzz::require(c >= '0' && c <= '9', "only digits around the x");
  }
  fuzz::require(xs == 1, "exactly one x");
  auto [width, height] = *parsed;
  RenderOverrides o;
  o.width = width;
  o.height = height;
  const bool in_range =
      width >= 1 && width <= kMaxImageSide && height >= 1 && height <= kMaxImageSide;
  fuzz::require(check_render_overrides(o).has_value() != in_range,
                "the check accepts exactly each side 1 to kMaxImageSide");
  return 0;
}
