// The wireframe overlay (phong/overlay/overlay.hpp).
#include "phong/overlay/overlay.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace phong {

namespace {

constexpr std::uint8_t kWire[3] = {80, 220, 255};
constexpr int kMaxStepsPerEdge = 8192;

struct Placed {
  double x = 0, y = 0, eye_depth = 0;
  bool in_front = false;  // in front of the eye
};

}  // namespace

void draw_wireframe(const TriangleMesh& mesh, const CameraView& camera, const Image& depth,
                    PixelBytes pixels) {
  assert(pixels.width == depth.width && pixels.height == depth.height);
  const int width = depth.width, height = depth.height;
  const Mat4 eye_from_world = view_from_world(camera);
  const Mat4 clip_from_world = clip_from_view(camera, width, height) * eye_from_world;
  // Where a world point lands (the viewport transform of the pixel centres), and its eye-space
  // depth (the depth AOV's measure: distance along the view axis).
  auto place = [&](const Vec3& p) {
    const Vec4 c = clip_from_world * Vec4{p.x, p.y, p.z, 1};
    const Vec4 e = eye_from_world * Vec4{p.x, p.y, p.z, 1};
    Placed out;
    out.in_front = c.w > 0;
    if (out.in_front) {
      out.x = (double(c.x) / c.w + 1) * 0.5 * width;
      out.y = (1 - double(c.y) / c.w) * 0.5 * height;
    }
    out.eye_depth = -double(e.z);
    return out;
  };
  auto deepest_near = [&](int x, int y) {
    float d = 0;
    for (int j = std::max(0, y - 1); j <= std::min(height - 1, y + 1); ++j)
      for (int i = std::max(0, x - 1); i <= std::min(width - 1, x + 1); ++i)
        d = std::max(d, depth.pixels[std::size_t(j) * width + i].r);
    return double(d);
  };
  auto edge = [&](const Vec3& a, const Vec3& b) {
    const Placed pa = place(a), pb = place(b);
    if (!pa.in_front || !pb.in_front) return;
    const double span = std::max(std::abs(pb.x - pa.x), std::abs(pb.y - pa.y));
    if (!(span < 4.0 * (width + height))) return;  // far outside the image
    const int steps = std::clamp(int(std::ceil(span)), 1, kMaxStepsPerEdge);
    for (int k = 0; k <= steps; ++k) {
      const float t = float(k) / float(steps);
      const Placed p = place((1 - t) * a + t * b);
      const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
      if (x < 0 || y < 0 || x >= width || y >= height) continue;
      const double drawn = deepest_near(x, y);
      if (drawn <= 0 || p.eye_depth > drawn * 1.01) continue;
      std::uint8_t* px =
          pixels.data + std::size_t(pixels.channels) * (std::size_t(y) * std::size_t(width) + x);
      for (int c = 0; c < 3; ++c) px[c] = std::uint8_t((px[c] + kWire[c]) / 2);
    }
  };
  for (const auto& tri : mesh.triangles)
    for (int i = 0; i < 3; ++i) edge(mesh.positions[tri[i]], mesh.positions[tri[(i + 1) % 3]]);
}

}  // namespace phong
