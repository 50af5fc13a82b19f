#include "json_values.hpp"
#include "phong/report/report.hpp"

#include <initializer_list>
#include <optional>
#include <string>

namespace phong::report {

namespace {

using Values = std::vector<double>;

struct Named {
  const char* name;
  const Values& values;
};

// Every vector has between min_dim and max_dim components, and all have the first's.
std::optional<Error> check_dimensions(std::initializer_list<Named> vectors, std::size_t min_dim,
                                      std::size_t max_dim) {
  const Named& first = *vectors.begin();
  for (const Named& v : vectors) {
    std::size_t n = v.values.size();
    if (n < min_dim || n > max_dim)
      return Error{std::string(v.name) + " has " + std::to_string(n) + " components; expected " +
                   std::to_string(min_dim) + " to " + std::to_string(max_dim)};
    if (n != first.values.size())
      return Error{std::string(v.name) + " has " + std::to_string(n) + " components but " +
                   first.name + " has " + std::to_string(first.values.size())};
  }
  return std::nullopt;
}

template <FloatVector V>
V to_vec(const Values& values) {
  V v;
  for (std::size_t i = 0; i < values.size() && i < V::kSize; ++i) v[i] = values[i];
  return v;
}

template <FloatVector V>
Values to_values(const V& v, std::size_t dim) {
  Values out;
  for (std::size_t i = 0; i < dim; ++i) out.push_back(v[i]);
  return out;
}

// Runs f with the arguments as Vec2d, Vec3d or Vec4d (a scalar rides in a Vec2d with y = 0:
// every formula here is a sum over components, so the padding changes nothing).
template <class F>
auto with_vectors(std::size_t dim, F&& f) {
  if (dim <= 2) return f(Vec2d{});
  if (dim == 3) return f(Vec3d{});
  return f(Vec4d{});
}

}  // namespace

Result<LerpAnswer> lerp_vectors(const Values& x1, const Values& x2, double alpha) {
  if (auto e = check_dimensions({{"x1", x1}, {"x2", x2}}, 1, 4)) return *e;
  std::size_t dim = x1.size();
  return LerpAnswer{with_vectors(dim, [&](auto zero) {
    using V = decltype(zero);
    return to_values(lerp(to_vec<V>(x1), to_vec<V>(x2), alpha), dim);
  })};
}

Result<InverseLerpAnswer> inverse_lerp_vectors(const Values& x1, const Values& x2,
                                               const Values& u) {
  if (auto e = check_dimensions({{"x1", x1}, {"x2", x2}, {"u", u}}, 1, 4)) return *e;
  std::size_t dim = x1.size();
  return with_vectors(dim, [&](auto zero) {
    using V = decltype(zero);
    V p1 = to_vec<V>(x1), p2 = to_vec<V>(x2), q = to_vec<V>(u);
    auto r = inverse_lerp(p1, p2, q);
    return InverseLerpAnswer{r.alpha, to_values(r.closest, dim), length(q - r.closest),
                             r.degeneracy};
  });
}

Result<BarycentricAnswer> barycentric_vectors(const Values& a, const Values& b, const Values& c,
                                              const Values& p) {
  if (auto e = check_dimensions({{"a", a}, {"b", b}, {"c", c}, {"p", p}}, 2, 3)) return *e;
  std::size_t dim = a.size();
  BarycentricT<double> coords =
      dim == 2
          ? barycentric(to_vec<Vec2d>(a), to_vec<Vec2d>(b), to_vec<Vec2d>(c), to_vec<Vec2d>(p))
          : barycentric(to_vec<Vec3d>(a), to_vec<Vec3d>(b), to_vec<Vec3d>(c), to_vec<Vec3d>(p));
  Values point = with_vectors(dim, [&](auto zero) {
    using V = decltype(zero);
    return to_values(interpolate(coords.coords, to_vec<V>(a), to_vec<V>(b), to_vec<V>(c)), dim);
  });
  return BarycentricAnswer{coords.coords, coords.inside(), std::move(point), coords.degeneracy};
}

std::string lerp_json(const LerpAnswer& a, int indent) {
  return text_of(Json{{"point", json_of(a.point)}}, indent);
}

std::string inverse_lerp_json(const InverseLerpAnswer& a, int indent) {
  Json j{{"alpha", tidy_number(a.alpha)},
         {"closest", json_of(a.closest)},
         {"distance", tidy_number(a.distance)}};
  if (a.degeneracy != Degeneracy::none) j["degenerate"] = describe(a.degeneracy);
  return text_of(j, indent);
}

std::string barycentric_json(const BarycentricAnswer& a, int indent) {
  Json j{{"coords", json_of(Values(a.coords.begin(), a.coords.end()))},
         {"inside", a.inside},
         {"point", json_of(a.point)}};
  if (a.degeneracy != Degeneracy::none) j["degenerate"] = describe(a.degeneracy);
  return text_of(j, indent);
}

}  // namespace phong::report
