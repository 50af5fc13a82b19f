// The Python module phong._phong, re-exported by the package phong (python/phong/__init__.py).
// Every function calls the library; nothing here computes lighting, geometry or JSON itself.
#include "bindings.hpp"
#include "scene_input.hpp"

#include <pybind11/pybind11.h>

namespace py = pybind11;

PYBIND11_MODULE(_phong, m) {
  // Each docstring opens with its own signature, written for people.
  py::options options;
  options.disable_function_signatures();
  m.doc() = "phong: the classic Phong lighting model (C++ library bindings).";
  m.attr("__version__") = PHONG_VERSION;
  py::register_exception<phong::python::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad input, with the command line's message (file:line:column or a JSON pointer).";
  m.attr("InputError").attr("__module__") = "phong";
  phong::python::bind_shade(m);
  phong::python::bind_render(m);
  phong::python::bind_mesh(m);
  phong::python::bind_interpolation(m);
}
