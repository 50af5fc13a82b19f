// The scene camera as computer-vision tools write one: intrinsics K (fx, fy, cx, cy in pixels)
// and a pose world_from_camera, in OpenCV's axes (x right, y down, z forward) or OpenGL's
// (x right, y up, z backward). Pixel coordinates are OpenCV's: the centre of the top-left pixel
// is (0, 0), so the centre of a W x H image is ((W - 1) / 2, (H - 1) / 2).
// phong's projections are gluPerspective's and a centred glOrtho: square pixels and the principal
// point at the image centre, so only such intrinsics can be given (fx = fy, cx and cy at the
// centre). An orthographic camera's K is the affine one: u = fx X + cx, v = fy Y + cy for a
// point (X, Y, Z) in camera axes, fx in pixels per world unit (the image height over
// ortho_height).
#pragma once

#include "phong/math/mat.hpp"
#include "phong/result.hpp"
#include "phong/scene/scene.hpp"

#include <optional>
#include <string_view>

namespace phong {

enum class CameraAxes { opencv, opengl };
std::optional<CameraAxes> parse_camera_axes(std::string_view name);  // "opencv", "opengl"

struct PinholeCamera {
  float fx = 0, fy = 0, cx = 0, cy = 0;  // pixels (orthographic fx, fy: pixels per world unit)
  Mat4 world_from_camera;                // rotation and the eye, in `axes`
  CameraAxes axes = CameraAxes::opencv;
  Projection projection = Projection::perspective;
};

// The focal length in pixels of a camera's projection for an image `height` pixels tall: a
// perspective one's (H / 2) / tan(fov_y / 2), an orthographic one's H / ortho_height.
float focal_length_of(const Camera& camera, int height);

// The pinhole the renderer projects with for a width x height image.
PinholeCamera pinhole_of(const Camera& camera, int width, int height,
                         CameraAxes axes = CameraAxes::opencv);

// The camera for the pinhole, in its projection (near and far kept from `base`, and the other
// projection's extent). An Error when the pose's rotation
// is not orthonormal (within 1e-4) or the intrinsics are not ones the projection has (fx and fy
// equal and cx, cy at the centre, within 1e-3 pixels or relative), naming the value.
Result<Camera> camera_of(const PinholeCamera& pinhole, int width, int height,
                         const Camera& base = {});

}  // namespace phong
