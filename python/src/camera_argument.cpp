#include "camera_argument.hpp"

#include "arrays.hpp"
#include "scene_input.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace phong::python {

namespace {

py::array_t<double> matrix_argument(py::handle value, const std::string& name, py::ssize_t n) {
  py::array_t<double> a = as_float64(value, "camera['" + name + "']");
  if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != n)
    throw py::value_error("camera['" + name + "']: expected shape (" + std::to_string(n) + ", " +
                          std::to_string(n) + "), got " + shape_text(a));
  auto u = a.unchecked<2>();
  for (py::ssize_t r = 0; r < n; ++r)
    for (py::ssize_t c = 0; c < n; ++c)
      if (!std::isfinite(u(r, c))) throw py::value_error("camera['" + name + "']: is not finite");
  return a;
}

float number_argument(py::handle value, const std::string& name) {
  double v = 0;
  try {
    v = value.cast<double>();
  } catch (py::cast_error&) {
    throw py::type_error("camera['" + name + "']: expected a number");
  }
  if (!std::isfinite(v)) throw py::value_error("camera['" + name + "']: is not finite");
  return float(v);
}

bool is_camera_key(const std::string& key) {
  return (std::string(", ") + kCameraKeys + ", ").find(", " + key + ", ") != std::string::npos;
}

}  // namespace

CameraAxes axes_of_camera_argument(py::handle camera) {
  if (!py::isinstance<py::dict>(camera)) return CameraAxes::opencv;
  auto d = py::reinterpret_borrow<py::dict>(camera);
  if (!d.contains("convention")) return CameraAxes::opencv;
  return parse_camera_axes(py::str(d["convention"]).cast<std::string>())
      .value_or(CameraAxes::opencv);
}

void apply_camera_argument(py::handle camera, Scene& scene) {
  if (!py::isinstance<py::dict>(camera))
    throw py::type_error(std::string("camera: expected a dict with ") + kCameraKeys);
  auto d = py::reinterpret_borrow<py::dict>(camera);
  for (auto item : d) {
    std::string key = py::str(item.first).cast<std::string>();
    if (!is_camera_key(key))
      throw InputError("camera: unknown key \"" + key + "\" (expected " + kCameraKeys + ")");
  }
  Camera base = scene.camera;
  if (d.contains("projection")) {
    std::string name = py::str(d["projection"]).cast<std::string>();
    auto projection = parse_projection(name);
    if (!projection)
      throw InputError("camera: projection \"" + name + "\" is not perspective or orthographic");
    // A camera made orthographic here needs its extent: the scene's perspective one says nothing
    // about it.
    const bool extent_given =
        d.contains("ortho_height") || d.contains("K") || d.contains("fx") || d.contains("fy");
    if (*projection == Projection::orthographic && base.projection != *projection && !extent_given)
      throw InputError(
          "camera: projection \"orthographic\" needs its extent: ortho_height (world units the "
          "image spans vertically) or K, fx, fy (pixels per world unit)");
    base.projection = *projection;
  }
  if (d.contains("ortho_height")) {
    if (base.projection != Projection::orthographic)
      throw InputError("camera: ortho_height is for \"projection\": \"orthographic\"");
    base.ortho_height = number_argument(d["ortho_height"], "ortho_height");
    if (!(base.ortho_height > 0))
      throw InputError("camera: ortho_height must be positive, got " +
                       std::to_string(base.ortho_height));
  }
  const int width = scene.image.width, height = scene.image.height;
  for (const char* side : {"width", "height"})
    if (d.contains(side)) {
      auto v = std::int64_t(number_argument(d[side], side));
      if (v != (std::string(side) == "width" ? width : height))
        throw InputError(std::string("camera: ") + side + " " + std::to_string(v) +
                         " is not the image's (" + std::to_string(width) + "x" +
                         std::to_string(height) + "; render's width= and height= set it)");
    }
  CameraAxes axes = CameraAxes::opencv;
  if (d.contains("convention")) {
    std::string name = py::str(d["convention"]).cast<std::string>();
    auto parsed = parse_camera_axes(name);
    if (!parsed) throw InputError("camera: convention \"" + name + "\" is not opencv or opengl");
    axes = *parsed;
  } else if (d.contains("world_from_camera")) {
    throw InputError(
        "camera: world_from_camera needs its convention named: \"opencv\" (x right, y down, z "
        "forward) or \"opengl\" (x right, y up, z backward)");
  }
  PinholeCamera p = pinhole_of(base, width, height, axes);
  // K, fx, fy, cx, cy: each may be given, K and the numbers both (as with_camera returns them)
  // when they agree.
  if (d.contains("K")) {
    auto u = matrix_argument(d["K"], "K", 3).unchecked<2>();
    if (u(0, 1) != 0 || u(1, 0) != 0 || u(2, 0) != 0 || u(2, 1) != 0 || u(2, 2) != 1)
      throw InputError("camera['K']: expected [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]");
    p.fx = float(u(0, 0)), p.fy = float(u(1, 1)), p.cx = float(u(0, 2)), p.cy = float(u(1, 2));
  }
  const std::pair<const char*, float*> numbers[] = {
      {"fx", &p.fx}, {"fy", &p.fy}, {"cx", &p.cx}, {"cy", &p.cy}};
  for (auto [name, value] : numbers) {
    if (!d.contains(name)) continue;
    float v = number_argument(d[name], name);
    if (d.contains("K") && std::abs(v - *value) > 1e-6f * std::max(1.0f, std::abs(v)))
      throw InputError(std::string("camera: ") + name + " and K disagree");
    *value = v;
  }
  const float from_k = focal_length_of(base, height);  // ortho_height's, when given
  if (d.contains("ortho_height") && std::abs(p.fy - from_k) > 1e-5f * from_k)
    throw InputError("camera: ortho_height " + std::to_string(base.ortho_height) +
                     " and fy disagree (fy = height / ortho_height)");
  if (d.contains("world_from_camera")) {
    auto u = matrix_argument(d["world_from_camera"], "world_from_camera", 4).unchecked<2>();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) p.world_from_camera(r, c) = float(u(r, c));
  }
  auto made = camera_of(p, width, height, base);
  if (!made) throw InputError("camera: " + made.error().message);
  scene.camera = made.value();
  if (d.contains("near")) scene.camera.near = number_argument(d["near"], "near");
  if (d.contains("far")) scene.camera.far = number_argument(d["far"], "far");
  // As a scene file has them: an orthographic view may start at the eye.
  const bool orthographic = scene.camera.projection == Projection::orthographic;
  if (!(orthographic ? scene.camera.near >= 0 : scene.camera.near > 0) ||
      !(scene.camera.far > scene.camera.near))
    throw InputError(orthographic ? "camera: near and far must satisfy 0 <= near < far"
                                  : "camera: near and far must satisfy 0 < near < far");
}

py::dict camera_dict(const Camera& camera, int width, int height, CameraAxes axes) {
  PinholeCamera p = pinhole_of(camera, width, height, axes);
  py::array_t<double> k(std::vector<py::ssize_t>{3, 3}), pose(std::vector<py::ssize_t>{4, 4});
  auto km = k.mutable_unchecked<2>();
  const double values[3][3] = {{p.fx, 0, p.cx}, {0, p.fy, p.cy}, {0, 0, 1}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) km(r, c) = values[r][c];
  auto pm = pose.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) pm(r, c) = p.world_from_camera(r, c);
  py::dict d;
  d["projection"] = name_of(camera.projection);
  if (camera.projection == Projection::orthographic) d["ortho_height"] = camera.ortho_height;
  d["width"] = width;
  d["height"] = height;
  d["K"] = k;
  d["fx"] = p.fx;
  d["fy"] = p.fy;
  d["cx"] = p.cx;
  d["cy"] = p.cy;
  d["world_from_camera"] = pose;
  d["convention"] = axes == CameraAxes::opencv ? "opencv" : "opengl";
  d["near"] = camera.near;
  d["far"] = camera.far;
  return d;
}

}  // namespace phong::python
