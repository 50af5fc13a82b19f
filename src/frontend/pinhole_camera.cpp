#include "phong/frontend/pinhole_camera.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace phong {

namespace {

constexpr float kDegrees = 180 / std::numbers::pi_v<float>;

// The camera's axes in the world, OpenGL's: right, up, backward (look_at's s, u, -f).
struct Frame {
  Vec3 right, up, backward;
};

Frame frame_of(const Camera& c) {
  Vec3 forward = normalize_or_zero(c.target - c.eye);
  Vec3 right = normalize_or_zero(cross(forward, c.up));
  return {right, cross(right, forward), -forward};
}

Vec3 column3(const Mat4& m, int c) { return {m(0, c), m(1, c), m(2, c)}; }

std::string text(float v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

bool near_value(float a, float b, float tolerance) {
  return std::abs(a - b) <= tolerance * std::max(1.0f, std::abs(b));
}

}  // namespace

std::optional<CameraAxes> parse_camera_axes(std::string_view name) {
  if (name == "opencv") return CameraAxes::opencv;
  if (name == "opengl") return CameraAxes::opengl;
  return std::nullopt;
}

float focal_length_of(const Camera& camera, int height) {
  if (camera.projection == Projection::orthographic) return float(height) / camera.ortho_height;
  return float(height) / 2 / std::tan(camera.fov_y_deg / kDegrees / 2);
}

PinholeCamera pinhole_of(const Camera& camera, int width, int height, CameraAxes axes) {
  PinholeCamera p;
  p.axes = axes;
  p.projection = camera.projection;
  p.fx = p.fy = focal_length_of(camera, height);
  p.cx = (float(width) - 1) / 2;
  p.cy = (float(height) - 1) / 2;
  Frame frame = frame_of(camera);
  // OpenCV's y and z are OpenGL's negated.
  const float flip = axes == CameraAxes::opencv ? -1.0f : 1.0f;
  Vec3 columns[3] = {frame.right, flip * frame.up, flip * frame.backward};
  Mat4& m = p.world_from_camera;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m(r, c) = columns[c][std::size_t(r)];
  m(0, 3) = camera.eye.x, m(1, 3) = camera.eye.y, m(2, 3) = camera.eye.z;
  return p;
}

Result<Camera> camera_of(const PinholeCamera& p, int width, int height, const Camera& base) {
  const Mat4& m = p.world_from_camera;
  if (m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1)
    return Error{"world_from_camera: the last row is not [0, 0, 0, 1]"};
  Vec3 x = column3(m, 0), y = column3(m, 1), z = column3(m, 2);
  const float dots[] = {dot(x, x) - 1, dot(y, y) - 1, dot(z, z) - 1,
                        dot(x, y),     dot(y, z),     dot(z, x)};
  for (float d : dots)
    if (!(std::abs(d) <= 1e-4f))
      return Error{
          "world_from_camera: its rotation is not orthonormal (columns of unit length "
          "at right angles)"};
  if (!(dot(cross(x, y), z) > 0))
    return Error{"world_from_camera: its rotation is a reflection (determinant -1)"};
  if (!(p.fx > 0) || !(p.fy > 0) || !std::isfinite(p.fx) || !std::isfinite(p.fy))
    return Error{"fx, fy: must be positive, got " + text(p.fx) + ", " + text(p.fy)};
  if (!near_value(p.fx, p.fy, 1e-3f))
    return Error{"fx " + text(p.fx) + " and fy " + text(p.fy) +
                 " differ: phong's pixels are square (fx = fy)"};
  const float cx = (float(width) - 1) / 2, cy = (float(height) - 1) / 2;
  if (!near_value(p.cx, cx, 1e-3f) || !near_value(p.cy, cy, 1e-3f))
    return Error{"cx, cy: " + text(p.cx) + ", " + text(p.cy) + " is not the image centre " +
                 text(cx) + ", " + text(cy) +
                 " ((width - 1) / 2, (height - 1) / 2): phong's projection is centred"};
  const float flip = p.axes == CameraAxes::opencv ? -1.0f : 1.0f;
  Vec3 up = flip * y, backward = flip * z;
  Camera c = base;
  c.eye = column3(m, 3);
  c.target = c.eye - backward;
  c.up = up;
  c.projection = p.projection;
  if (p.projection == Projection::orthographic)
    c.ortho_height = float(height) / p.fy;
  else
    c.fov_y_deg = 2 * std::atan(float(height) / 2 / p.fy) * kDegrees;
  return c;
}

}  // namespace phong
