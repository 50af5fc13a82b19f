// The arguments of phong.shade as numpy users give them: any real dtype (float32, float64, the
// integers), any shape (..., 3) that broadcasts with the others (a (3,) normal or eye is one
// for every point, (1, 3) against (N, 3), (H, W, 3) images of points), read in place through
// the array's strides, with no copy. Checked with the GIL held; read on any thread without it,
// so the conversion of a large call runs on the worker threads.
#pragma once

#include "phong/math/vec.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace phong::python {

namespace py = pybind11;

using Shape = std::vector<py::ssize_t>;

// Rows of `columns` numbers (3, or 1 for a number a point) over the call's points.
class StridedRows {
 public:
  StridedRows() = default;

  // One row into out[0, columns), as read_rows reads it.
  bool read(std::size_t row, float* out) const {
    float* columns[3] = {out, nullptr, nullptr};
    for (int c = 1; c < columns_; ++c) columns[c] = out + c;
    return read_rows(row, 1, columns);
  }
  bool read(std::size_t row, Vec3& out) const { return read(row, &out.x); }
  // Rows [first, first + count), column c into columns[c][0, count), each value rounded to
  // float (float64 to nearest, as numpy's astype(float32)); false when one of them is not
  // finite. One loop per dtype, with no branch on it per value.
  bool read_rows(std::size_t first, std::size_t count, float* const* columns) const {
    switch (type_) {
      case Type::f32: return read_rows_as<float>(first, count, columns);
      case Type::f64: return read_rows_as<double>(first, count, columns);
      case Type::i8: return read_rows_as<std::int8_t>(first, count, columns);
      case Type::i16: return read_rows_as<std::int16_t>(first, count, columns);
      case Type::i32: return read_rows_as<std::int32_t>(first, count, columns);
      case Type::i64: return read_rows_as<std::int64_t>(first, count, columns);
      case Type::u8: return read_rows_as<std::uint8_t>(first, count, columns);
      case Type::u16: return read_rows_as<std::uint16_t>(first, count, columns);
      case Type::u32: return read_rows_as<std::uint32_t>(first, count, columns);
      case Type::u64: return read_rows_as<std::uint64_t>(first, count, columns);
    }
    return false;
  }

  bool given() const { return data_ != nullptr; }
  // The same row for every point: (3,), (1, 3), or broadcast along every axis.
  bool single() const { return row_stride_ == 0; }
  // "normals[4]" or "normals[2, 7]": the argument's own index of the call's point row, or
  // "normals" when it has one row.
  std::string name_of_row(std::size_t row) const;

  // value as an array with shape (..., columns) (columns 1: shape (...)), broadcast to the
  // call's leading shape `points` (its shape without the trailing 3).
  static StridedRows view(py::handle value, const std::string& name, int columns,
                          const Shape& points);

 private:
  template <class T>
  static float as_float(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);  // numpy allows unaligned arrays
    return float(v);
  }
  template <class T>
  bool read_rows_as(std::size_t first, std::size_t count, float* const* columns) const {
    return columns_ == 3 ? read_columns<T, 3>(first, count, columns)
                         : read_columns<T, 1>(first, count, columns);
  }
  template <class T, int kColumns>
  bool read_columns(std::size_t first, std::size_t count, float* const* columns) const {
    float* out[kColumns];  // read once: the stores could alias the caller's array of them
    for (int c = 0; c < kColumns; ++c) out[c] = columns[c];
    const py::ssize_t row_stride = row_stride_, column_stride = column_stride_;
    unsigned finite = 1;
    const char* p = data_ + py::ssize_t(first) * row_stride;
    for (std::size_t k = 0; k < count; ++k, p += row_stride)
      for (int c = 0; c < kColumns; ++c) {
        const float v = as_float<T>(p + c * column_stride);
        out[c][k] = v;
        finite &= unsigned(std::isfinite(v));
      }
    return finite != 0;
  }

  enum class Type { f32, f64, i8, i16, i32, i64, u8, u16, u32, u64 };
  py::array keep_;  // the array the pointer reads
  const char* data_ = nullptr;
  py::ssize_t row_stride_ = 0, column_stride_ = 0;
  int columns_ = 3;
  Type type_ = Type::f64;
  std::string name_;
  Shape own_leading_;     // the argument's own leading shape
  Shape points_leading_;  // the call's
};

// The argument as a numeric array, for its shape: a list or tuple through numpy.asarray; a
// TypeError naming it for anything that is not real numbers.
py::array numeric_array(py::handle value, const std::string& name);

// The leading shape of an argument of shape (..., 3): a ValueError naming it otherwise.
Shape leading_shape_of_rows(const py::array& a, const std::string& name);

// numpy's broadcasting of two leading shapes; a ValueError naming the argument that does not
// fit ("normals: shape (5, 3) does not broadcast with points (4, 3)").
Shape broadcast_shapes(const Shape& so_far, const Shape& next, const std::string& next_name,
                       const std::string& next_shape_text, const std::string& so_far_text);

}  // namespace phong::python
