// What the front ends change in a scene before drawing it: the command line's --size, --shading
// and --samples, Python's width, height, shading and samples, the browser page's size, shading
// and samples. Each is checked here, once, with one set of limits (kMaxImageSide a side,
// SceneLimits' samples and pixels) and one form of message, the scene file's with the
// override's name in place of the file and JSON pointer:
//   width: 100000 is outside [1, 65536]
//   samples: 0 is outside [1, 64]
//   shading: "toon" is not one of flat, gouraud, phong
//   100000x100000 is more than the limit of 67108864 pixels (raise it with --max-pixels)
#pragma once

#include "phong/raster/render.hpp"
#include "phong/scene/scene.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace phong {

// 64-bit numbers, so that a width of 2^40 is refused with its own value in the message.
struct RenderOverrides {
  std::optional<std::int64_t> width, height;
  std::optional<std::string> shading;  // a name parse_shading knows
  std::optional<std::int64_t> samples;
  std::optional<std::string> encoding = std::nullopt;    // parse_color_encoding's: linear, srgb
  std::optional<std::string> background = std::nullopt;  // parse_background_text's

  bool any() const { return width || height || shading || samples || encoding || background; }
};

// A background given as text: "transparent" (none), or "r,g,b", three finite numbers >= 0;
// nullopt for anything else.
struct BackgroundText {
  bool transparent = false;
  Color color{};
};
std::optional<BackgroundText> parse_background_text(std::string_view text);

// "1920x1080" as (width, height): digits, one 'x', digits, each a number an int64 holds;
// nullopt for anything else. The sides are not range-checked here: check_render_overrides is.
std::optional<std::pair<std::int64_t, std::int64_t>> parse_size_text(std::string_view text);

// The first override that is out of range or unknown; nullopt when all are good.
std::optional<Error> check_render_overrides(const RenderOverrides& overrides,
                                            const SceneLimits& limits = {});

// Checks the overrides, sets them in the image and shading, and checks the image's pixels
// (its own width or height where the overrides leave it) against limits.max_pixels. Nothing
// changes when it returns an Error.
std::optional<Error> apply_render_overrides(const RenderOverrides& overrides, ImageSettings& image,
                                            ShadingMode& shading, const SceneLimits& limits = {});
inline std::optional<Error> apply_render_overrides(const RenderOverrides& overrides, Scene& scene,
                                                   const SceneLimits& limits = {}) {
  return apply_render_overrides(overrides, scene.image, scene.shading, limits);
}

}  // namespace phong
