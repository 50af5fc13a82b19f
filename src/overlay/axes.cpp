// The axes gizmo (phong/overlay/overlay.hpp).
#include "phong/overlay/overlay.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace phong {

namespace {

struct Axis {
  Vec3 eye;  // the world axis's unit vector in eye space
  std::array<std::uint8_t, 3> color;
};

void put(const PixelBytes& p, int x, int y, const std::array<std::uint8_t, 3>& color) {
  if (x < 0 || y < 0 || x >= p.width || y >= p.height) return;
  std::uint8_t* px =
      p.data + std::size_t(p.channels) * (std::size_t(y) * std::size_t(p.width) + std::size_t(x));
  for (int c = 0; c < 3; ++c) px[c] = color[std::size_t(c)];
}

}  // namespace

void draw_axes(const CameraView& camera, PixelBytes pixels) {
  const int side = std::min(pixels.width, pixels.height);
  const float length = float(std::clamp(side / 10, 12, 60));
  if (side < 2 * int(length)) return;  // no corner to put it in
  // The rotation part of view_from_world turns a world direction into the eye's (x right, y up,
  // the eye looking down -z).
  const Mat4 eye_from_world = view_from_world(camera);
  auto to_eye = [&](Vec3 d) {
    const Vec4 e = eye_from_world * Vec4{d.x, d.y, d.z, 0};
    return Vec3{e.x, e.y, e.z};
  };
  std::array<Axis, 3> axes{{{to_eye({1, 0, 0}), {230, 60, 60}},
                            {to_eye({0, 1, 0}), {60, 200, 60}},
                            {to_eye({0, 0, 1}), {70, 120, 255}}}};
  // Farthest from the eye first: an axis pointing at the viewer (eye z > 0) is drawn on top.
  std::sort(axes.begin(), axes.end(),
            [](const Axis& a, const Axis& b) { return a.eye.z < b.eye.z; });
  const float x0 = 8 + length, y0 = float(pixels.height) - 8 - length;
  for (const Axis& axis : axes) {
    const float dx = axis.eye.x * length, dy = -axis.eye.y * length;  // image rows run down
    const int steps = std::max(1, int(std::ceil(std::max(std::abs(dx), std::abs(dy)))));
    for (int k = 0; k <= steps; ++k) {
      const float t = float(k) / float(steps);
      const int x = int(std::floor(x0 + t * dx)), y = int(std::floor(y0 + t * dy));
      // Two pixels thick, so the line reads at any angle.
      put(pixels, x, y, axis.color);
      put(pixels, x + 1, y, axis.color);
      put(pixels, x, y + 1, axis.color);
    }
  }
}

}  // namespace phong
