#include "strided_rows.hpp"

#include "arrays.hpp"

#include <cmath>

namespace phong::python {

namespace {

py::module_ numpy() { return py::module_::import("numpy"); }

std::string type_name(py::handle value) {
  return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

py::ssize_t product(const Shape& shape) {
  py::ssize_t n = 1;
  for (py::ssize_t s : shape) n *= s;
  return n;
}

}  // namespace

py::array numeric_array(py::handle value, const std::string& name) {
  py::array a;
  if (py::isinstance<py::array>(value)) {
    a = py::reinterpret_borrow<py::array>(value);
  } else {
    try {
      a = numpy().attr("asarray")(value).cast<py::array>();
    } catch (py::error_already_set& e) {
      throw py::type_error(name + ": expected an array of numbers, got " + type_name(value) + " (" +
                           e.what() + ")");
    }
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(name + ": expected a float or integer array, got dtype " +
                         py::str(a.dtype()).cast<std::string>());
  // Read in place: float32, float64 and the integers in this machine's byte order. Others
  // (float16, long double, a byte-swapped array) are converted to float64 first.
  const bool native = a.dtype().attr("isnative").cast<bool>();
  const auto size = a.itemsize();
  if (!native || (kind == 'f' && size != 4 && size != 8))
    a = numpy().attr("asarray")(a, "float64").cast<py::array>();
  return a;
}

Shape leading_shape_of_rows(const py::array& a, const std::string& name) {
  if (a.ndim() < 1 || a.shape(a.ndim() - 1) != 3)
    throw py::value_error(name + ": expected shape (3,), (N, 3) or (..., 3), got " +
                          python::shape_text(a));
  return Shape(a.shape(), a.shape() + a.ndim() - 1);
}

Shape broadcast_shapes(const Shape& so_far, const Shape& next, const std::string& next_name,
                       const std::string& next_shape_text, const std::string& so_far_text) {
  Shape out(std::max(so_far.size(), next.size()), 1);
  for (std::size_t k = 0; k < out.size(); ++k) {
    // Aligned from the last axis, as numpy broadcasts.
    py::ssize_t a = k < so_far.size() ? so_far[so_far.size() - 1 - k] : 1;
    py::ssize_t b = k < next.size() ? next[next.size() - 1 - k] : 1;
    if (a != b && a != 1 && b != 1)
      throw py::value_error(next_name + ": shape " + next_shape_text + " does not broadcast with " +
                            so_far_text);
    out[out.size() - 1 - k] = a == 1 ? b : a;
  }
  return out;
}

StridedRows StridedRows::view(py::handle value, const std::string& name, int columns,
                              const Shape& points) {
  StridedRows r;
  r.name_ = name;
  r.columns_ = columns;
  r.points_leading_ = points;
  py::array a = numeric_array(value, name);
  r.own_leading_ =
      columns == 3 ? leading_shape_of_rows(a, name) : Shape(a.shape(), a.shape() + a.ndim());
  const std::size_t offset = points.size() - r.own_leading_.size();  // the caller broadcast it

  // The stride of each of the call's leading axes: 0 where the argument has no such axis or
  // one of size 1 (numpy's broadcast_to).
  Shape strides(points.size(), 0);
  for (std::size_t d = offset; d < points.size(); ++d)
    if (r.own_leading_[d - offset] != 1) strides[d] = a.strides(py::ssize_t(d - offset));
  // The axes collapse to one row stride when each axis of more than one row steps by the
  // next one's whole extent (a C-contiguous array, or one row broadcast everywhere).
  std::optional<std::size_t> inner;
  bool collapses = true;
  for (std::size_t d = points.size(); d-- > 0;) {
    if (points[d] == 1) continue;
    if (inner && strides[d] != strides[*inner] * points[*inner]) collapses = false;
    inner = d;
  }
  py::ssize_t last_axis_stride = columns == 3 ? a.strides(a.ndim() - 1) : 0;
  if (!collapses) {
    // Rare (an axis broadcast between two that are not): a C-contiguous copy, made here.
    py::list full;
    for (py::ssize_t size : points) full.append(size);
    if (columns == 3) full.append(3);
    a = numpy()
            .attr("ascontiguousarray")(numpy().attr("broadcast_to")(a, py::tuple(full)))
            .cast<py::array>();
    r.row_stride_ = columns * a.itemsize();
    last_axis_stride = columns == 3 ? a.itemsize() : 0;
  } else {
    std::size_t last = points.size();
    for (std::size_t d = points.size(); d-- > 0;)
      if (points[d] != 1) {
        last = d;
        break;
      }
    r.row_stride_ = last < points.size() ? strides[last] : 0;
  }
  r.column_stride_ = last_axis_stride;
  r.keep_ = a;
  r.data_ = static_cast<const char*>(a.data());
  const char kind = a.dtype().kind();
  const auto size = a.itemsize();
  if (kind == 'f')
    r.type_ = size == 4 ? Type::f32 : Type::f64;
  else if (kind == 'i')
    r.type_ = size == 1 ? Type::i8 : size == 2 ? Type::i16 : size == 4 ? Type::i32 : Type::i64;
  else
    r.type_ = size == 1 ? Type::u8 : size == 2 ? Type::u16 : size == 4 ? Type::u32 : Type::u64;
  return r;
}

std::string StridedRows::name_of_row(std::size_t row) const {
  if (product(own_leading_) == 1) return name_;
  Shape index(points_leading_.size());
  auto rest = py::ssize_t(row);
  for (std::size_t d = points_leading_.size(); d-- > 0;) {
    index[d] = rest % points_leading_[d];
    rest /= points_leading_[d];
  }
  const std::size_t offset = points_leading_.size() - own_leading_.size();
  std::string s = name_ + "[";
  for (std::size_t d = 0; d < own_leading_.size(); ++d)
    s += (d ? ", " : "") + std::to_string(own_leading_[d] == 1 ? 0 : index[d + offset]);
  return s + "]";
}

}  // namespace phong::python
