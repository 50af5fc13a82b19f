// phong.shade: the lighting equation at N points, as `phong shade` evaluates it at one.
#include "arrays.hpp"
#include "bindings.hpp"
#include "parallel_rows.hpp"
#include "phong/frontend/shading_query.hpp"
#include "phong/lighting/kernel.hpp"
#include "phong/report/report.hpp"
#include "scene_input.hpp"
#include "strided_rows.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <sstream>
#include <utility>

namespace phong::python {

namespace {

enum class NanPolicy { raise, propagate };

// An input row that cannot be shaded: a number that is not finite (propagated as NaN under
// nan_policy="propagate"), or a shininess outside the scene file's range (always an error).
struct BadRow {
  std::size_t row = 0;
  const StridedRows* argument = nullptr;
  bool out_of_range = false;
  float value = 0;
};

struct ShadeInputs {
  Scene scene;
  ChosenMaterial material;  // with the material arguments that are one for every point
  LightingOptions options;
  Shape leading;  // the broadcast shape of the points, without the trailing 3
  std::size_t rows = 0;
  StridedRows points, normals, eyes, diffuse, specular, shininess;
  Eye single_eye{};
  bool single_eye_finite = true;
  bool per_point_material = false;  // diffuse, specular or shininess varies by point
  NanPolicy nan_policy = NanPolicy::raise;
  std::size_t threads = 0;  // 0: one per hardware thread
};

constexpr float kMaxShininess = 1e4f;  // the scene file's limit (docs/scene-format.md)
bool shininess_in_range(float f) { return f >= 0 && f <= kMaxShininess; }

std::string shape_text(const Shape& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(shape[i]);
  }
  return s + (shape.size() == 1 ? ",)" : ")");
}

std::string number_text(float v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void throw_bad_row(const BadRow& bad) {
  const std::string where = bad.argument->name_of_row(bad.row);
  if (bad.out_of_range)
    throw py::value_error(where + ": " + number_text(bad.value) + " is outside [0, 10000]");
  throw py::value_error(where + ": is not finite");
}

ShadeInputs read_shade_inputs(py::handle scene, py::handle points, py::handle normals,
                              py::handle eye, const std::optional<std::string>& material,
                              const std::optional<std::string>& profile, py::handle diffuse,
                              py::handle specular, py::handle shininess,
                              const std::string& nan_policy) {
  ShadeInputs in;
  if (nan_policy == "propagate")
    in.nan_policy = NanPolicy::propagate;
  else if (nan_policy != "raise")
    throw InputError("nan_policy: \"" + nan_policy + "\" is not one of raise, propagate");
  in.scene = read_scene(scene);
  if (profile) {
    auto p = parse_profile(*profile);
    if (!p) throw InputError("profile: \"" + *profile + "\" is not one of notes, opengl, mesa");
    LightingRules over;
    over.profile = *p;
    in.scene.lighting = overlay(in.scene.lighting, over, true);
  }
  auto chosen = choose_material(in.scene, material.value_or(""));
  if (!chosen) throw InputError("material: " + chosen.error().message);
  in.material = std::move(chosen).value();
  in.options = resolve(in.scene.lighting);

  // The call's shape: numpy's broadcasting of every argument's rows.
  struct Argument {
    py::handle value;
    const char* name;
    int columns;
  };
  const Argument arguments[] = {{points, "points", 3},     {normals, "normals", 3},
                                {eye, "eye", 3},           {diffuse, "diffuse", 3},
                                {specular, "specular", 3}, {shininess, "shininess", 1}};
  std::string names;
  for (const Argument& a : arguments) {
    if (a.value.is_none()) continue;
    py::array array = numeric_array(a.value, a.name);
    Shape own = a.columns == 3 ? leading_shape_of_rows(array, a.name)
                               : Shape(array.shape(), array.shape() + array.ndim());
    Shape with_rows = own;
    if (a.columns == 3) with_rows.push_back(3);
    Shape so_far = in.leading;
    so_far.push_back(3);
    in.leading = names.empty() ? own
                               : broadcast_shapes(in.leading, own, a.name, shape_text(with_rows),
                                                  names + " " + shape_text(so_far));
    names += (names.empty() ? "" : ", ") + std::string(a.name);
  }
  in.rows = 1;
  for (py::ssize_t s : in.leading) in.rows *= std::size_t(s);
  StridedRows* views[] = {&in.points,  &in.normals,  &in.eyes,
                          &in.diffuse, &in.specular, &in.shininess};
  for (std::size_t k = 0; k < std::size(arguments); ++k)
    if (!arguments[k].value.is_none())
      *views[k] = StridedRows::view(arguments[k].value, arguments[k].name, arguments[k].columns,
                                    in.leading);

  // What is one for every point is read once, here.
  if (in.eyes.single()) {
    Vec3 e{};
    in.single_eye_finite = in.eyes.read(0, e);
    if (!in.single_eye_finite && in.nan_policy == NanPolicy::raise) throw_bad_row({0, &in.eyes});
    in.single_eye = eye_at(in.scene.camera, e);
  }
  Material& m = in.material.material;
  for (auto [rows, color] : {std::pair{&in.diffuse, &m.diffuse}, {&in.specular, &m.specular}}) {
    if (!rows->given()) continue;
    if (!rows->single()) {
      in.per_point_material = true;
      continue;
    }
    Vec3 c{};
    if (!rows->read(0, c)) throw_bad_row({0, rows});
    *color = {c.x, c.y, c.z};
  }
  if (in.shininess.given()) {
    if (!in.shininess.single()) {
      in.per_point_material = true;
    } else {
      float f = 0;
      if (!in.shininess.read(0, &f)) throw_bad_row({0, &in.shininess});
      if (!shininess_in_range(f)) throw_bad_row({0, &in.shininess, true, f});
      m.shininess = f;
    }
  }
  return in;
}

// What is shaded at row i: the point and eye as `phong shade` makes them from --point, --normal
// and --eye, and the material with the per-point arguments.
struct RowInputs {
  SurfacePoint point;
  Eye eye;
  Material material;
};

// Reads row i; the bad input, if any (the first of the arguments in their order).
std::optional<BadRow> read_row(const ShadeInputs& in, std::size_t i, RowInputs& out) {
  Vec3 x{}, n{}, e{};
  if (!in.points.read(i, x)) return BadRow{i, &in.points};
  if (!in.normals.read(i, n)) return BadRow{i, &in.normals};
  if (in.eyes.single()) {
    if (!in.single_eye_finite) return BadRow{i, &in.eyes};
    out.eye = in.single_eye;
  } else {
    if (!in.eyes.read(i, e)) return BadRow{i, &in.eyes};
    out.eye = eye_at(in.scene.camera, e);
  }
  out.point = surface_point_seen_from(x, n, out.eye.position);
  out.material = in.material.material;
  if (in.per_point_material) {
    Vec3 c{};
    if (in.diffuse.given() && !in.diffuse.single()) {
      if (!in.diffuse.read(i, c)) return BadRow{i, &in.diffuse};
      out.material.diffuse = {c.x, c.y, c.z};
    }
    if (in.specular.given() && !in.specular.single()) {
      if (!in.specular.read(i, c)) return BadRow{i, &in.specular};
      out.material.specular = {c.x, c.y, c.z};
    }
    if (in.shininess.given() && !in.shininess.single()) {
      float f = 0;
      if (!in.shininess.read(i, &f)) return BadRow{i, &in.shininess};
      if (!shininess_in_range(f)) return BadRow{i, &in.shininess, true, f};
      out.material.shininess = f;
    }
  }
  return std::nullopt;
}

// The first bad row the chunks found (each stops at its own first).
class FirstBadRow {
 public:
  void offer(const BadRow& bad) {
    std::lock_guard lock(mutex_);
    if (!first_ || bad.row < first_->row) first_ = bad;
  }
  const std::optional<BadRow>& first() const { return first_; }

 private:
  std::mutex mutex_;
  std::optional<BadRow> first_;
};

// Whether a bad row ends the call (else its outputs are NaN).
bool stops(const ShadeInputs& in, const BadRow& bad) {
  return in.nan_policy == NanPolicy::raise || bad.out_of_range;
}

template <FloatVector V>
void put(float* array, std::size_t i, const V& v) {
  for (std::size_t k = 0; k < V::kSize; ++k) array[V::kSize * i + k] = v[k];
}

void put_nan(float* array, std::size_t i, std::size_t size) {
  for (std::size_t k = 0; k < size; ++k)
    array[size * i + k] = std::numeric_limits<float>::quiet_NaN();
}

Shape with_columns(Shape shape) {
  shape.push_back(3);
  return shape;
}

// Throws what the chunks found: Ctrl-C's KeyboardInterrupt, or the first bad row.
void finish(bool completed, const FirstBadRow& bad) {
  if (!completed) throw py::error_already_set();
  if (bad.first()) throw_bad_row(*bad.first());
}

// Points go to the renderer's SIMD lighting kernel in blocks that stay in cache, read from the
// caller's arrays into the kernel's structure of arrays (PointArrays), per-point materials too
// (the kernel takes a diffuse, specular and exponent per point, giving each point the bits
// evaluate_lighting gives it).
constexpr std::size_t kBlockRows = 1024;

// One block's inputs and colours as the kernel takes them, and which of its rows were bad
// (lit with stand-in values, then written as NaN).
struct PointBlock {
  float position[3][kBlockRows], normal[3][kBlockRows], back[kBlockRows];
  float eye_position[3][kBlockRows], towards[3][kBlockRows];
  float diffuse[3][kBlockRows], specular[3][kBlockRows], shininess[kBlockRows];
  float color[3][kBlockRows];
  bool skipped[kBlockRows];
  PointArrays points;
  ShadedArrays shaded;

  explicit PointBlock(const ShadeInputs& in) {
    for (int c = 0; c < 3; ++c) {
      points.position[c] = position[c];
      points.normal[c] = normal[c];
      shaded.color[c] = color[c];
      if (!in.eyes.single())
        points.eye_position[c] = eye_position[c], points.towards_viewer[c] = towards[c];
      if (varies(in.diffuse)) points.diffuse[c] = diffuse[c];
      if (varies(in.specular)) points.specular[c] = specular[c];
    }
    points.back = back;
    if (varies(in.shininess)) points.shininess = shininess;
  }
  static bool varies(const StridedRows& rows) { return rows.given() && !rows.single(); }

  // Row k's values as read_row made them.
  void store(std::size_t k, const RowInputs& row) {
    for (std::size_t c = 0; c < 3; ++c) {
      position[c][k] = row.point.position[c];
      normal[c][k] = row.point.normal[c];
      eye_position[c][k] = row.eye.position[c];
      towards[c][k] = row.eye.towards_viewer[c];
      diffuse[c][k] = row.material.diffuse[c];
      specular[c][k] = row.material.specular[c];
    }
    back[k] = row.point.facing == Facing::back ? 1.0f : 0.0f;
    shininess[k] = row.material.shininess;
  }
};

// Rows [first, first + count) into the block, a column of an argument at a time; false where
// a row is bad (not finite, or a shininess out of range), which read_rows_one_by_one then finds.
bool read_rows_whole(const ShadeInputs& in, std::size_t first, std::size_t count, PointBlock& b) {
  float* position[3] = {b.position[0], b.position[1], b.position[2]};
  float* normal[3] = {b.normal[0], b.normal[1], b.normal[2]};
  bool clean =
      in.points.read_rows(first, count, position) & in.normals.read_rows(first, count, normal);
  if (in.eyes.single()) {
    clean &= in.single_eye_finite;
  } else {
    float* eye[3] = {b.eye_position[0], b.eye_position[1], b.eye_position[2]};
    clean &= in.eyes.read_rows(first, count, eye);
  }
  float* diffuse[3] = {b.diffuse[0], b.diffuse[1], b.diffuse[2]};
  float* specular[3] = {b.specular[0], b.specular[1], b.specular[2]};
  float* shininess[1] = {b.shininess};
  if (PointBlock::varies(in.diffuse)) clean &= in.diffuse.read_rows(first, count, diffuse);
  if (PointBlock::varies(in.specular)) clean &= in.specular.read_rows(first, count, specular);
  if (PointBlock::varies(in.shininess)) {
    clean &= in.shininess.read_rows(first, count, shininess);
    for (std::size_t k = 0; k < count; ++k) clean &= shininess_in_range(b.shininess[k]);
  }
  if (!clean) return false;
  auto point = [&b](std::size_t k) {
    return std::pair{Vec3{b.position[0][k], b.position[1][k], b.position[2][k]},
                     Vec3{b.normal[0][k], b.normal[1][k], b.normal[2][k]}};
  };
  if (in.eyes.single()) {
    const Vec3 eye = in.single_eye.position;  // a local: no store below can change it
    for (std::size_t k = 0; k < count; ++k) {
      const auto [x, n] = point(k);
      b.back[k] = float(faces_away_from(x, n, eye));  // no branch: facing is a coin toss
    }
  } else {
    for (std::size_t k = 0; k < count; ++k) {
      const Eye eye = eye_at(in.scene.camera,
                             {b.eye_position[0][k], b.eye_position[1][k], b.eye_position[2][k]});
      for (std::size_t c = 0; c < 3; ++c)
        b.eye_position[c][k] = eye.position[c], b.towards[c][k] = eye.towards_viewer[c];
      const auto [x, n] = point(k);
      b.back[k] = float(faces_away_from(x, n, eye.position));
    }
  }
  std::fill_n(b.skipped, count, false);
  return true;
}

// The same rows through read_row, one at a time, for a block with a bad row: false when one
// ends the call (offered to `bad`).
bool read_rows_one_by_one(const ShadeInputs& in, std::size_t first, std::size_t count,
                          PointBlock& b, FirstBadRow& bad) {
  RowInputs row{};
  for (std::size_t k = 0; k < count; ++k) {
    std::optional<BadRow> problem = read_row(in, first + k, row);
    b.skipped[k] = problem.has_value();
    if (problem && stops(in, *problem)) {
      bad.offer(*problem);
      return false;
    }
    if (problem) row = {SurfacePoint{}, in.single_eye, in.material.material};  // lit, then NaN
    b.store(k, row);
  }
  return true;
}

py::array_t<float> shade_colors(const ShadeInputs& in) {
  py::array_t<float> out = new_float_array(with_columns(in.leading));
  float* colors = out.mutable_data();
  FirstBadRow bad;
  bool completed = true;
  const LightingKernel& kernel = lighting_kernel();
  {
    py::gil_scoped_release release;
    completed = for_row_chunks(
        in.rows, in.threads,
        [&](std::size_t begin, std::size_t end, const std::atomic<bool>& stop) {
          auto block = std::make_unique<PointBlock>(in);
          for (std::size_t first = begin; first < end; first += kBlockRows) {
            if (stop) return;
            const std::size_t count = std::min(kBlockRows, end - first);
            if (!read_rows_whole(in, first, count, *block) &&
                !read_rows_one_by_one(in, first, count, *block, bad))
              return;
            kernel.shade_points(block->points, count, in.single_eye, in.material.material,
                                in.scene.lights, in.options, block->shaded);
            for (std::size_t k = 0; k < count; ++k) {
              if (block->skipped[k]) {
                put_nan(colors, first + k, 3);
                continue;
              }
              for (std::size_t c = 0; c < 3; ++c) colors[3 * (first + k) + c] = block->color[c][k];
            }
          }
        });
  }
  finish(completed, bad);
  return out;
}

// The arrays of one light's terms, named as in `phong shade --json`.
struct LightArrays {
  py::array_t<float> l, d, S, SP, A, n_dot_l, h_or_r, cosine, power, beta, rho_s, ambient, diffuse,
      specular;
};

py::dict shade_terms(const ShadeInputs& in) {
  auto vec3 = [&in] { return new_float_array(with_columns(in.leading)); };
  auto scalar = [&in] { return new_float_array(in.leading); };
  py::array_t<float> color = vec3(), unclamped = vec3(), emissive = vec3(), global_ambient = vec3(),
                     nn = vec3(), vv = vec3();
  py::array_t<bool> flipped(in.leading);
  std::vector<LightArrays> lights;
  for (std::size_t k = 0; k < in.scene.lights.size(); ++k)
    lights.push_back({vec3(), scalar(), scalar(), scalar(), scalar(), scalar(), vec3(), scalar(),
                      scalar(), scalar(), vec3(), vec3(), vec3(), vec3()});

  struct LightPointers {
    float *l, *d, *S, *SP, *A, *n_dot_l, *h_or_r, *cosine, *power, *beta, *rho_s, *ambient,
        *diffuse, *specular;
  };
  std::vector<LightPointers> lp;
  for (LightArrays& a : lights)
    lp.push_back({a.l.mutable_data(), a.d.mutable_data(), a.S.mutable_data(), a.SP.mutable_data(),
                  a.A.mutable_data(), a.n_dot_l.mutable_data(), a.h_or_r.mutable_data(),
                  a.cosine.mutable_data(), a.power.mutable_data(), a.beta.mutable_data(),
                  a.rho_s.mutable_data(), a.ambient.mutable_data(), a.diffuse.mutable_data(),
                  a.specular.mutable_data()});
  float *p_color = color.mutable_data(), *p_unclamped = unclamped.mutable_data(),
        *p_emissive = emissive.mutable_data(), *p_global = global_ambient.mutable_data(),
        *p_n = nn.mutable_data(), *p_v = vv.mutable_data();
  bool* p_flipped = flipped.mutable_data();
  FirstBadRow bad;
  bool completed = true;
  {
    py::gil_scoped_release release;
    completed = for_row_chunks(
        in.rows, in.threads,
        [&](std::size_t begin, std::size_t end, const std::atomic<bool>& stop) {
          RowInputs row{};
          for (std::size_t i = begin; i < end; ++i) {
            if ((i - begin) % kBlockRows == 0 && stop) return;
            if (std::optional<BadRow> b = read_row(in, i, row)) {
              if (stops(in, *b)) {
                bad.offer(*b);
                return;
              }
              for (float* a : {p_color, p_unclamped, p_emissive, p_global, p_n, p_v})
                put_nan(a, i, 3);
              p_flipped[i] = false;
              for (const LightPointers& a : lp) {
                for (float* v : {a.l, a.h_or_r, a.rho_s, a.ambient, a.diffuse, a.specular})
                  put_nan(v, i, 3);
                for (float* v : {a.d, a.S, a.SP, a.A, a.n_dot_l, a.cosine, a.power, a.beta})
                  put_nan(v, i, 1);
              }
              continue;
            }
            LightingBreakdown b =
                explain_lighting(row.point, row.eye, row.material, in.scene.lights, in.options);
            put(p_color, i, b.color);
            put(p_unclamped, i, b.unclamped);
            put(p_emissive, i, b.emissive);
            put(p_global, i, b.global_ambient);
            put(p_n, i, b.n);
            put(p_v, i, b.v);
            p_flipped[i] = b.normal_flipped;
            for (std::size_t k = 0; k < b.lights.size(); ++k) {
              const LightContribution& c = b.lights[k];
              const LightPointers& a = lp[k];
              put(a.l, i, c.l);
              a.d[i] = c.d;  // infinity for a directional light (null in the JSON)
              a.S[i] = c.S;
              a.SP[i] = c.SP;
              a.A[i] = c.A;
              a.n_dot_l[i] = c.n_dot_l;
              put(a.h_or_r, i, c.h_or_r);
              a.cosine[i] = c.specular_cosine;
              a.power[i] = c.specular_power;
              a.beta[i] = c.beta;
              put(a.rho_s, i, c.rho_s_effective);
              put(a.ambient, i, c.ambient);
              put(a.diffuse, i, c.diffuse);
              put(a.specular, i, c.specular);
            }
          }
        });
  }
  finish(completed, bad);
  const bool blinn = in.options.specular == SpecularModel::blinn;
  py::list light_list;
  for (std::size_t k = 0; k < lights.size(); ++k) {
    LightArrays& a = lights[k];
    py::dict j;
    j["index"] = k;
    j["type"] = name_of(in.scene.lights[k].type);
    j["l"] = a.l;
    j["d"] = a.d;
    j["S"] = a.S;
    j["SP"] = a.SP;
    j["A"] = a.A;
    j["n_dot_l"] = a.n_dot_l;
    j[blinn ? "h" : "r"] = a.h_or_r;
    j[blinn ? "h_dot_n" : "r_dot_v"] = a.cosine;
    j["specular_power"] = a.power;
    j["beta"] = a.beta;
    j["rho_s_effective"] = a.rho_s;
    j["ambient"] = a.ambient;
    j["diffuse"] = a.diffuse;
    j["specular"] = a.specular;
    light_list.append(j);
  }
  py::dict out;
  out["color"] = color;
  out["unclamped"] = unclamped;
  out["emissive"] = emissive;
  out["global_ambient"] = global_ambient;
  out["n"] = nn;
  out["v"] = vv;
  out["normal_flipped"] = flipped;
  out["options"] = py::module_::import("json").attr("loads")(report::options_json(in.options));
  out["lights"] = light_list;
  out["material"] = in.material.name;
  return out;
}

}  // namespace

void bind_shade(py::module_& m) {
  m.def(
      "shade",
      [](py::handle scene, py::handle points, py::handle normals, py::handle eye,
         std::optional<std::string> material, std::optional<std::string> profile, bool terms,
         std::optional<int> threads, py::handle diffuse, py::handle specular, py::handle shininess,
         const std::string& nan_policy) -> py::object {
        if (threads && (*threads < 1 || *threads > 1024))
          throw InputError("threads: " + std::to_string(*threads) + " is not in [1, 1024]");
        ShadeInputs in = read_shade_inputs(scene, points, normals, eye, material, profile, diffuse,
                                           specular, shininess, nan_policy);
        in.threads = std::size_t(threads.value_or(0));
        if (terms) return shade_terms(in);
        return shade_colors(in);
      },
      py::arg("scene"), py::arg("points"), py::arg("normals"), py::arg("eye"),
      py::arg("material") = py::none(), py::arg("profile") = py::none(), py::arg("terms") = false,
      py::kw_only(), py::arg("threads") = py::none(), py::arg("diffuse") = py::none(),
      py::arg("specular") = py::none(), py::arg("shininess") = py::none(),
      py::arg("nan_policy") = "raise",
      R"doc(shade(scene, points, normals, eye, material=None, profile=None, terms=False, *, threads=None, diffuse=None, specular=None, shininess=None, nan_policy="raise")

The lighting equation at many surface points at once, exactly as ``phong shade`` evaluates it
at one: the scene's lights, its ``lighting`` rules and one of its materials.

scene     None (the built-in scene), a path to a scene file, or a dict in the scene-file
          format (docs/scene-format.md).
points    (..., 3): the surface points x, world space: one point (3,), N points (N, 3), an
          image of points (H, W, 3).
normals   (..., 3): the surface normals n (normalised here; a zero normal gets no diffuse or
          specular). Facing is decided by the side the eye is on.
eye       (..., 3): the eye position per point, or one (3,) for all. The infinite viewer
          looks from it towards the scene camera's target, as ``phong shade --eye`` does.
          points, normals, eye and the material arrays broadcast as numpy broadcasts them
          ((3,) and (1, 3) are one row for every point); the result has their shape.
          Any real dtype: float32, float64 or integers, read in place (no copy). Every
          value is rounded to float32 (to nearest) and the equation is computed in float32,
          as the renderer computes it: a float64 input gives what its float32 rounding gives.
material  the name of one of the scene's materials; default its first (or OpenGL's
          default material in a scene without materials).
profile   "notes", "opengl" or "mesa": replaces the scene's profile; the rules the scene
          sets explicitly still apply over it (as ``phong shade --profile``).
terms     False: a float32 array of colours (..., 3), clamped per the rules.
          True: a dict of arrays named as in ``phong shade --json``: color, unclamped,
          emissive, global_ambient, n, v (..., 3); normal_flipped (...) bool; options
          (dict); material (str); lights: per light a dict with index, type and l, h or r,
          rho_s_effective, ambient, diffuse, specular (..., 3) and d (inf for a
          directional light, null in the JSON), S, SP, A, n_dot_l, h_dot_n or r_dot_v,
          specular_power, beta (...).

threads   worker threads (default one per core, and one below 32768 points, where a
          second costs more than it saves); the values are the same for every count.
diffuse, specular   (..., 3): rho_d and rho_s per point (or one (3,)), in place of the
          material's.
shininess (...): the exponent f per point (or one number), in [0, 10000].
nan_policy "raise": a number that is not finite is a ValueError naming the first such row
          ("points[2]: is not finite", "normals[1, 4]: ..."); "propagate": that point's
          outputs are NaN and the others are computed.

Colours come from the renderer's SIMD lighting kernel, per-point materials included (each
point the bits of the one-point equation, evaluate_lighting), the terms from the breakdown
`phong shade` prints. Inputs are read and converted on the worker threads
with the GIL released; Ctrl-C raises KeyboardInterrupt within about 20 ms.
Raises phong.InputError (a ValueError) for a bad scene, material, profile or nan_policy;
TypeError for an argument that is not real numbers and ValueError for a shape that does not
broadcast or a bad value, naming the argument.)doc");
}

}  // namespace phong::python
