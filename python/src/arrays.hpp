// numpy arrays in and out of the module. Inputs are checked here, once, so every message names
// the argument and says what was expected: "points: expected shape (N, 3), got (4, 2)".
#pragma once

#include "phong/math/vec.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phong::python {

namespace py = pybind11;

enum class SingleRow { refused, allowed };  // allowed: (3,) is one row for every point

// Rows of 3 numbers from a float32/float64 array of shape (N, 3), or (3,) where allowed (then
// one row is returned). A list or tuple is read as float64. rows: the N the caller needs, the
// mesh's count of positions (a mismatch says "has 2 rows but positions has 3").
std::vector<Vec3> read_vec3_rows(py::handle value, const std::string& name, SingleRow single,
                                 std::optional<std::size_t> rows = std::nullopt);

// Rows of 2 numbers (texture coordinates) from a float32/float64 array of shape (N, 2).
std::vector<Vec2> read_vec2_rows(py::handle value, const std::string& name,
                                 std::optional<std::size_t> rows = std::nullopt);

// Index triples from an integer array of shape (T, 3), each in [0, 2^32).
std::vector<std::array<std::uint32_t, 3>> read_index_rows(py::handle value,
                                                          const std::string& name);

// Any array-like as float64 (for the interpolation toolkit, which computes in double).
py::array_t<double> as_float64(py::handle value, const std::string& name);

// "(4, 2)", as numpy writes a shape.
std::string shape_text(const py::array& a);

// A new C-contiguous float32 array of the given shape.
py::array_t<float> new_float_array(std::vector<py::ssize_t> shape);

}  // namespace phong::python
