// phong.lerp, phong.inverse_lerp, phong.barycentric: the toolkit over arrays of vectors. The
// arguments broadcast as numpy does over every axis but the last (the vector's components);
// each vector is handed to the report module, which applies the C++ rules, degenerate ones too.
#include "arrays.hpp"
#include "bindings.hpp"
#include "phong/report/report.hpp"

#include <pybind11/stl.h>

namespace phong::python {

namespace {

py::module_ numpy() { return py::module_::import("numpy"); }

struct Vectors {
  py::array_t<double> values;  // (M, D), C-contiguous
  std::size_t dim;
};

// Broadcasts the vector arguments (last axis: components) and any scalar arguments against each
// other; returns the common leading shape. A 0-d vector argument is a 1-component vector.
struct Broadcast {
  std::vector<py::ssize_t> leading;
  std::vector<Vectors> vectors;
  std::vector<py::array_t<double>> scalars;  // (M,)
  std::size_t rows = 0;
};

Broadcast broadcast(const std::vector<std::pair<std::string, py::handle>>& vector_args,
                    const std::vector<std::pair<std::string, py::handle>>& scalar_args) {
  std::vector<py::array_t<double>> vs, ss;
  py::list leading_shapes;
  for (const auto& [name, value] : vector_args) {
    py::array_t<double> a = as_float64(value, name);
    if (a.ndim() == 0) a = a.attr("reshape")(1).cast<py::array_t<double>>();
    py::tuple leading(a.ndim() - 1);
    for (py::ssize_t i = 0; i + 1 < a.ndim(); ++i) leading[std::size_t(i)] = py::int_(a.shape(i));
    leading_shapes.append(leading);
    vs.push_back(a);
  }
  for (const auto& [name, value] : scalar_args) {
    py::array_t<double> a = as_float64(value, name);
    leading_shapes.append(a.attr("shape"));
    ss.push_back(a);
  }
  py::tuple shape;
  try {
    shape = numpy().attr("broadcast_shapes")(*leading_shapes);
  } catch (py::error_already_set& e) {
    std::string names;
    for (const auto& [name, value] : vector_args) names += (names.empty() ? "" : ", ") + name;
    for (const auto& [name, value] : scalar_args) names += ", " + name;
    throw py::value_error(names + ": shapes do not broadcast (" + e.what() + ")");
  }
  Broadcast b;
  std::size_t rows = 1;
  for (py::handle d : shape) {
    b.leading.push_back(d.cast<py::ssize_t>());
    rows *= d.cast<std::size_t>();
  }
  b.rows = rows;
  for (py::array_t<double>& a : vs) {
    auto dim = a.shape(a.ndim() - 1);
    py::tuple full(shape.size() + 1);
    for (std::size_t i = 0; i < shape.size(); ++i) full[i] = shape[i];
    full[shape.size()] = dim;
    py::object dense = numpy().attr("ascontiguousarray")(numpy().attr("broadcast_to")(a, full));
    b.vectors.push_back({dense.attr("reshape")(py::ssize_t(rows), dim).cast<py::array_t<double>>(),
                         std::size_t(dim)});
  }
  for (py::array_t<double>& a : ss) {
    py::object dense = numpy().attr("ascontiguousarray")(numpy().attr("broadcast_to")(a, shape));
    b.scalars.push_back(dense.attr("reshape")(py::ssize_t(rows)).cast<py::array_t<double>>());
  }
  return b;
}

std::vector<double> row(const Vectors& v, std::size_t i) {
  const double* p = v.values.data() + i * v.dim;
  return {p, p + v.dim};
}

// The report functions check dimensions per call; one call on zeros gives their message once
// for the whole array (every row has the same dimensions).
template <class F>
void check_dimensions(F&& call) {
  auto r = call();
  if (!r) throw py::value_error(r.error().message);
}

py::array_t<double> new_double_array(std::vector<py::ssize_t> leading,
                                     std::optional<std::size_t> dim) {
  if (dim) leading.push_back(py::ssize_t(*dim));
  return py::array_t<double>(leading);
}

py::array degeneracy_array(const std::vector<Degeneracy>& d,
                           const std::vector<py::ssize_t>& shape) {
  py::list names;
  for (Degeneracy x : d) names.append(x == Degeneracy::none ? "" : describe(x));
  return numpy()
      .attr("array")(names, "str")
      .attr("reshape")(py::tuple(py::cast(shape)))
      .cast<py::array>();
}

py::object lerp_arrays(py::handle x1, py::handle x2, py::handle alpha) {
  Broadcast b = broadcast({{"x1", x1}, {"x2", x2}}, {{"alpha", alpha}});
  const Vectors &v1 = b.vectors[0], &v2 = b.vectors[1];
  check_dimensions([&] {
    return report::lerp_vectors(std::vector<double>(v1.dim), std::vector<double>(v2.dim), 0);
  });
  py::array_t<double> out = new_double_array(b.leading, v1.dim);
  double* p = out.mutable_data();
  const double* a = b.scalars[0].data();
  for (std::size_t i = 0; i < b.rows; ++i) {
    auto r = report::lerp_vectors(row(v1, i), row(v2, i), a[i]);
    std::copy(r.value().point.begin(), r.value().point.end(), p + i * v1.dim);
  }
  return out;
}

py::object inverse_lerp_arrays(py::handle x1, py::handle x2, py::handle u) {
  Broadcast b = broadcast({{"x1", x1}, {"x2", x2}, {"u", u}}, {});
  const Vectors &v1 = b.vectors[0], &v2 = b.vectors[1], &vu = b.vectors[2];
  check_dimensions([&] {
    return report::inverse_lerp_vectors(std::vector<double>(v1.dim), std::vector<double>(v2.dim),
                                        std::vector<double>(vu.dim));
  });
  py::array_t<double> alpha = new_double_array(b.leading, std::nullopt),
                      closest = new_double_array(b.leading, v1.dim),
                      distance = new_double_array(b.leading, std::nullopt);
  std::vector<Degeneracy> degeneracy(b.rows);
  double *pa = alpha.mutable_data(), *pc = closest.mutable_data(), *pd = distance.mutable_data();
  for (std::size_t i = 0; i < b.rows; ++i) {
    auto r = report::inverse_lerp_vectors(row(v1, i), row(v2, i), row(vu, i)).value();
    pa[i] = r.alpha;
    std::copy(r.closest.begin(), r.closest.end(), pc + i * v1.dim);
    pd[i] = r.distance;
    degeneracy[i] = r.degeneracy;
  }
  return py::module_::import("phong").attr("InverseLerp")(alpha, closest, distance,
                                                          degeneracy_array(degeneracy, b.leading));
}

py::object barycentric_arrays(py::handle a, py::handle b_, py::handle c, py::handle p) {
  Broadcast b = broadcast({{"a", a}, {"b", b_}, {"c", c}, {"p", p}}, {});
  const Vectors &va = b.vectors[0], &vb = b.vectors[1], &vc = b.vectors[2], &vp = b.vectors[3];
  check_dimensions([&] {
    return report::barycentric_vectors(std::vector<double>(va.dim), std::vector<double>(vb.dim),
                                       std::vector<double>(vc.dim), std::vector<double>(vp.dim));
  });
  py::array_t<double> coords = new_double_array(b.leading, 3),
                      point = new_double_array(b.leading, va.dim);
  py::array_t<bool> inside(b.leading);
  std::vector<Degeneracy> degeneracy(b.rows);
  double *pc = coords.mutable_data(), *pp = point.mutable_data();
  bool* pi = inside.mutable_data();
  for (std::size_t i = 0; i < b.rows; ++i) {
    auto r = report::barycentric_vectors(row(va, i), row(vb, i), row(vc, i), row(vp, i)).value();
    std::copy(r.coords.begin(), r.coords.end(), pc + 3 * i);
    std::copy(r.point.begin(), r.point.end(), pp + i * va.dim);
    pi[i] = r.inside;
    degeneracy[i] = r.degeneracy;
  }
  return py::module_::import("phong").attr("Barycentric")(coords, inside, point,
                                                          degeneracy_array(degeneracy, b.leading));
}

}  // namespace

void bind_interpolation(py::module_& m) {
  m.def("lerp", &lerp_arrays, py::arg("x1"), py::arg("x2"), py::arg("alpha"),
        R"doc(lerp(x1, x2, alpha)

(1 - alpha) x1 + alpha x2 for every real alpha (outside [0, 1] it extrapolates), exact at
both ends. x1, x2: arrays of vectors of 1 to 4 components (last axis), or numbers; alpha:
numbers. Everything but the last axis broadcasts as numpy does. Returns float64 of the
broadcast shape, with the components as the last axis.)doc");

  m.def("inverse_lerp", &inverse_lerp_arrays, py::arg("x1"), py::arg("x2"), py::arg("u"),
        R"doc(inverse_lerp(x1, x2, u)

The notes' robust inverse lerp, by dot products (never per component):
alpha = (u - x1).(x2 - x1) / |x2 - x1|^2 and closest = lerp(x1, x2, alpha), the point of the
line nearest u. Vectors of 1 to 4 components in the last axis; the rest broadcasts.

Returns phong.InverseLerp(alpha, closest, distance, degenerate): alpha and distance (from u
to the line) of the broadcast shape, closest with the components as the last axis, and
degenerate a str array, "" or why ("zero-length segment (x1 == x2)": then alpha = 0 and
closest = x1). E.g. inverse_lerp((1, 0), (4, 1), (0, 0)) gives alpha -0.3, closest (0.1, -0.3).)doc");

  m.def("barycentric", &barycentric_arrays, py::arg("a"), py::arg("b"), py::arg("c"), py::arg("p"),
        R"doc(barycentric(a, b, c, p)

Barycentric coordinates (alpha, beta, gamma) of p in the triangle abc, in 2D or 3D (last
axis), from dot products: a point off the plane gets the coordinates of its projection.
Everything but the last axis broadcasts.

Returns phong.Barycentric(coords, inside, point, degenerate): coords (..., 3); inside (...)
bool, all three >= 0; point alpha a + beta b + gamma c (p projected onto the plane);
degenerate "" or why: a zero-area triangle gets the nearest point on its longest edge, one
whose vertices coincide (1, 0, 0).)doc");
}

}  // namespace phong::python
