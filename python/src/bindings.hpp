// Each file of the module adds its functions to it.
#pragma once

#include <pybind11/pybind11.h>

namespace phong::python {

void bind_shade(pybind11::module_& m);
void bind_render(pybind11::module_& m);  // render, explain
void bind_mesh(pybind11::module_& m);    // load_mesh
void bind_interpolation(pybind11::module_& m);

}  // namespace phong::python
