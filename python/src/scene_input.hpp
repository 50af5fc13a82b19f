// The `scene` argument of every function: None (the built-in scene), a path to a scene file, or
// a dict in the scene-file format. A dict is written out as JSON text and parsed by the library,
// so its errors are the command line's, with JSON pointers ("scene /lights/0/cutoff_deg: ...").
// An object's "mesh" may be a dict of arrays (positions, indices, optional normals, colors and
// uvs, as load_mesh returns them) instead of a file name.
#pragma once

#include "phong/scene/scene.hpp"

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

namespace phong::python {

namespace py = pybind11;

// Bad input the command line would refuse with exit code 2; Python sees phong.InputError,
// a ValueError, with the command line's message.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Scene read_scene(py::handle scene);

// Loader and scene warnings go to Python's warnings module, as the CLI prints them on stderr.
void warn_all(const std::vector<std::string>& warnings);

}  // namespace phong::python
