#include "arrays.hpp"

#include <cmath>
#include <limits>

namespace phong::python {

namespace {

py::module_ numpy() { return py::module_::import("numpy"); }

// By value, not by identity: an array that went through pickle (multiprocessing, Dask, joblib)
// carries a dtype object of its own that equals numpy's float64 without being it.
bool has_dtype_of(const py::array& a, const py::dtype& wanted) { return a.dtype().equal(wanted); }

bool is_float_array(const py::array& a) {
  return has_dtype_of(a, py::dtype::of<float>()) || has_dtype_of(a, py::dtype::of<double>());
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// An ndarray stays as it is (its dtype is checked by the caller); anything else goes through
// numpy.asarray with the given dtype, and a failure names the argument.
py::array to_array(py::handle value, const std::string& name, const char* dtype) {
  if (py::isinstance<py::array>(value)) return py::reinterpret_borrow<py::array>(value);
  try {
    return numpy().attr("asarray")(value, dtype).cast<py::array>();
  } catch (py::error_already_set& e) {
    throw py::type_error(name + ": expected an array of " + dtype + ", got " +
                         py::str(py::type::of(value).attr("__name__")).cast<std::string>() + " (" +
                         e.what() + ")");
  }
}

// a is C-contiguous with n rows of Row::kSize.
template <class T, class Row>
void copy_rows(const py::array& a, std::size_t n, bool single, const std::string& name,
               std::vector<Row>& out) {
  constexpr std::size_t k = Row::kSize;
  const T* data = static_cast<const T*>(a.data());
  for (std::size_t i = 0; i < n; ++i) {
    const T* row = data + k * i;
    for (std::size_t c = 0; c < k; ++c) {
      if (!std::isfinite(row[c]))
        throw py::value_error(name + (single ? "" : "[" + std::to_string(i) + "]") +
                              ": is not finite");
      out[i][c] = float(row[c]);
    }
  }
}

// Rows of Row::kSize numbers: read_vec3_rows and read_vec2_rows.
template <class Row>
std::vector<Row> read_rows(py::handle value, const std::string& name, SingleRow single,
                           std::optional<std::size_t> rows) {
  constexpr auto k = py::ssize_t(Row::kSize);
  const std::string columns = std::to_string(k);
  py::array a = to_array(value, name, "float64");
  const std::string expected = single == SingleRow::allowed
                                   ? "(N, " + columns + ") or (" + columns + ",)"
                                   : "(N, " + columns + ")";
  if (!is_float_array(a))
    throw py::type_error(name + ": expected a float32 or float64 array of shape " + expected +
                         ", got dtype " + dtype_text(a));
  bool one = single == SingleRow::allowed && a.ndim() == 1 && a.shape(0) == k;
  if (!one && !(a.ndim() == 2 && a.shape(1) == k))
    throw py::value_error(name + ": expected shape " + expected + ", got " + shape_text(a));
  std::size_t n = one ? 1 : std::size_t(a.shape(0));
  if (!one && rows && n != *rows)
    throw py::value_error(name + ": has " + std::to_string(n) + " rows but positions has " +
                          std::to_string(*rows));
  std::vector<Row> out(n);
  py::array dense = numpy().attr("ascontiguousarray")(a);
  if (has_dtype_of(a, py::dtype::of<float>()))
    copy_rows<float>(dense, n, one, name, out);
  else
    copy_rows<double>(dense, n, one, name, out);
  return out;
}

}  // namespace

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::vector<Vec3> read_vec3_rows(py::handle value, const std::string& name, SingleRow single,
                                 std::optional<std::size_t> rows) {
  return read_rows<Vec3>(value, name, single, rows);
}

std::vector<Vec2> read_vec2_rows(py::handle value, const std::string& name,
                                 std::optional<std::size_t> rows) {
  return read_rows<Vec2>(value, name, SingleRow::refused, rows);
}

std::vector<std::array<std::uint32_t, 3>> read_index_rows(py::handle value,
                                                          const std::string& name) {
  py::array a = to_array(value, name, "int64");
  if (a.dtype().kind() != 'i' && a.dtype().kind() != 'u')
    throw py::type_error(name + ": expected an integer array of shape (T, 3), got dtype " +
                         dtype_text(a));
  if (!(a.ndim() == 2 && a.shape(1) == 3))
    throw py::value_error(name + ": expected shape (T, 3), got " + shape_text(a));
  // Every integer dtype fits in int64 except uint64 above 2^63, which is out of range anyway.
  py::array_t<std::int64_t> wide =
      numpy().attr("asarray")(a, "int64").cast<py::array_t<std::int64_t>>();
  if (a.dtype().kind() == 'u' && a.itemsize() == 8 && a.size() > 0 &&
      numpy().attr("max")(a).cast<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
    throw py::value_error(name + ": indices must be below 2^32");
  auto u = wide.unchecked<2>();
  std::vector<std::array<std::uint32_t, 3>> out(std::size_t(u.shape(0)));
  for (py::ssize_t t = 0; t < u.shape(0); ++t)
    for (py::ssize_t k = 0; k < 3; ++k) {
      std::int64_t v = u(t, k);
      if (v < 0 || v > std::int64_t(std::numeric_limits<std::uint32_t>::max()))
        throw py::value_error(name + "[" + std::to_string(t) + "]: index " + std::to_string(v) +
                              " is not in [0, 2^32)");
      out[std::size_t(t)][std::size_t(k)] = std::uint32_t(v);
    }
  return out;
}

py::array_t<double> as_float64(py::handle value, const std::string& name) {
  py::array a = to_array(value, name, "float64");
  if (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u')
    throw py::type_error(name + ": expected a numeric array, got dtype " + dtype_text(a));
  return numpy().attr("asarray")(a, "float64").cast<py::array_t<double>>();
}

py::array_t<float> new_float_array(std::vector<py::ssize_t> shape) {
  return py::array_t<float>(shape);
}

}  // namespace phong::python
