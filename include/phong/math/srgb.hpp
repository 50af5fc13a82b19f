// The sRGB transfer function (IEC 61966-2-1): between linear light, which the lighting equation
// works in, and the encoded values that displays, image files and glTF's colour textures hold.
// Both directions on channel values in [0, 1]; outside it they clamp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace phong {

// How a picture's values relate to light: linear (the value is the light, as the equation's
// colours and OpenGL's framebuffer without GL_FRAMEBUFFER_SRGB) or srgb (the transfer function
// applied, as an sRGB PNG, a JPEG photograph or a glTF base colour texture holds it).
enum class ColorEncoding { linear, srgb };

// encoded <= 0.04045: encoded / 12.92, else ((encoded + 0.055) / 1.055)^2.4; computed in double.
float srgb_decode(float encoded);
// linear <= 0.0031308: 12.92 linear, else 1.055 linear^(1/2.4) - 0.055; computed in double.
float srgb_encode(float linear);

// srgb_decode(k / 255) for k = 0..255: what an 8-bit sRGB texel stands for.
const std::array<float, 256>& srgb8_decoded();

// The 8-bit sRGB level of a linear value: the level nearest to 255 srgb_encode(v), exactly
// (decided against the level boundaries, not by a table of approximations). NaN is 0, as in
// to_unorm8.
std::uint8_t srgb8_of_linear(float v);
// The same for n values.
void to_srgb8(const float* in, std::uint8_t* out, std::size_t n);

}  // namespace phong
