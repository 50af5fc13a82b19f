#include "phong/frontend/render_overrides.hpp"

#include <array>
#include <charconv>

namespace phong {

namespace {

std::optional<Error> outside(const char* name, std::int64_t value, std::int64_t min,
                             std::int64_t max) {
  if (value >= min && value <= max) return std::nullopt;
  return Error{std::string(name) + ": " + std::to_string(value) + " is outside [" +
               std::to_string(min) + ", " + std::to_string(max) + "]"};
}

}  // namespace

std::optional<std::pair<std::int64_t, std::int64_t>> parse_size_text(std::string_view text) {
  auto x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  auto number = [](std::string_view digits) -> std::optional<std::int64_t> {
    std::int64_t v = 0;
    if (digits.empty() || digits.front() < '0' || digits.front() > '9')
      return std::nullopt;  // no sign
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
    return v;
  };
  auto w = number(text.substr(0, x)), h = number(text.substr(x + 1));
  if (!w || !h) return std::nullopt;
  return std::pair{*w, *h};
}

std::optional<Error> check_render_overrides(const RenderOverrides& o, const SceneLimits& limits) {
  if (o.width)
    if (auto e = outside("width", *o.width, 1, kMaxImageSide)) return e;
  if (o.height)
    if (auto e = outside("height", *o.height, 1, kMaxImageSide)) return e;
  if (o.shading && !parse_shading(*o.shading))
    return Error{"shading: \"" + *o.shading + "\" is not one of " + shading_names()};
  if (o.samples)
    if (auto e = outside("samples", *o.samples, 1, limits.max_samples)) return e;
  if (o.encoding && !parse_color_encoding(*o.encoding))
    return Error{"encoding: \"" + *o.encoding + "\" is not one of linear, srgb"};
  if (o.background && !parse_background_text(*o.background))
    return Error{"background: \"" + *o.background +
                 "\" is not r,g,b (three numbers >= 0) or transparent"};
  return std::nullopt;
}

std::optional<BackgroundText> parse_background_text(std::string_view text) {
  if (text == "transparent") return BackgroundText{true, {}};
  std::array<float, 3> rgb{};
  std::size_t at = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t end = k < 2 ? text.find(',', at) : text.size();
    if (end == std::string_view::npos) return std::nullopt;
    const std::string_view part = text.substr(at, end - at);
    double v = 0;  // double: the one from_chars for floating point every build's library has
    const auto [last, error] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (error != std::errc() || last != part.data() + part.size() || !(v >= 0 && v <= 3.4e38))
      return std::nullopt;
    rgb[k] = float(v);
    at = end + 1;
  }
  return BackgroundText{false, {rgb[0], rgb[1], rgb[2]}};
}

std::optional<Error> apply_render_overrides(const RenderOverrides& o, ImageSettings& image,
                                            ShadingMode& shading, const SceneLimits& limits) {
  if (auto e = check_render_overrides(o, limits)) return e;
  // In range, so they fit an int.
  const int width = int(o.width.value_or(image.width)),
            height = int(o.height.value_or(image.height));
  if (auto problem = find_pixel_limit_problem(width, height, limits)) return Error{*problem};
  image.width = width;
  image.height = height;
  if (o.shading) shading = *parse_shading(*o.shading);
  if (o.samples) image.samples = int(*o.samples);
  if (o.encoding) image.encoding = *parse_color_encoding(*o.encoding);
  if (o.background) {
    const BackgroundText b = *parse_background_text(*o.background);
    image.transparent_background = b.transparent;
    if (!b.transparent) image.background = b.color;
  }
  return std::nullopt;
}

}  // namespace phong
