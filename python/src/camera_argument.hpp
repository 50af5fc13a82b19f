// render's camera={...} and with_camera: the scene camera as intrinsics and a pose
// (phong/frontend/pinhole_camera.hpp), in and out as numpy arrays.
#pragma once

#include "phong/frontend/pinhole_camera.hpp"
#include "phong/scene/scene.hpp"

#include <pybind11/pybind11.h>

namespace phong::python {

namespace py = pybind11;

inline constexpr const char* kCameraKeys =
    "projection, ortho_height, K, fx, fy, cx, cy, world_from_camera, convention, near, far, "
    "width, height";

// Replaces the scene's camera by camera (a dict with kCameraKeys) for the scene's image size;
// what the dict does not give stays the scene's. InputError or TypeError/ValueError naming the
// key otherwise.
void apply_camera_argument(py::handle camera, Scene& scene);

// The convention camera names, OpenCV's when it names none.
CameraAxes axes_of_camera_argument(py::handle camera);

// The camera a frame was drawn with, as a dict camera= takes.
py::dict camera_dict(const Camera& camera, int width, int height, CameraAxes axes);

}  // namespace phong::python
