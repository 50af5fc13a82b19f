// phong.shade: the lighting equation at N points, as `phong shade` evaluates it at one.
#include "arrays.hpp"
#include "bindings.hpp"
#include "parallel_rows.hpp"
#include "phong/frontend/shading_query.hpp"
#include "phong/lighting/batch.hpp"
#include "phong/report/report.hpp"
#include "scene_input.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <span>

namespace phong::python {

namespace {

struct ShadeInputs {
  Scene scene;
  ChosenMaterial material;
  LightingOptions options;
  std::vector<Vec3> points, normals, eyes;  // normals and eyes: N rows, or 1 for every point
  std::size_t threads = 0;                  // 0: one per hardware thread
};

ShadeInputs read_shade_inputs(py::handle scene, py::handle points, py::handle normals,
                              py::handle eye, const std::optional<std::string>& material,
                              const std::optional<std::string>& profile) {
  ShadeInputs in;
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
  in.points = read_vec3_rows(points, "points", SingleRow::refused);
  in.normals = read_vec3_rows(normals, "normals", SingleRow::allowed, in.points.size());
  in.eyes = read_vec3_rows(eye, "eye", SingleRow::allowed, in.points.size());
  return in;
}

// The point and eye of row i, as `phong shade` makes them from --point, --normal and --eye.
struct RowQuery {
  const ShadeInputs& in;
  Eye single_eye;

  explicit RowQuery(const ShadeInputs& inputs)
      : in(inputs), single_eye(eye_at(inputs.scene.camera, inputs.eyes[0])) {}
  SurfacePoint point(std::size_t i) const {
    return surface_point_seen_from(in.points[i], in.normals[in.normals.size() == 1 ? 0 : i],
                                   in.eyes[in.eyes.size() == 1 ? 0 : i]);
  }
  Eye eye(std::size_t i) const {
    return in.eyes.size() == 1 ? single_eye : eye_at(in.scene.camera, in.eyes[i]);
  }
};

template <FloatVector V>
void put(float* array, std::size_t i, const V& v) {
  for (std::size_t k = 0; k < V::kSize; ++k) array[V::kSize * i + k] = v[k];
}

// Points go to the renderer's SIMD kernel (evaluate_lighting_batch) in blocks that stay in
// cache; each block's points and eyes are made as `phong shade` makes them.
constexpr std::size_t kBlockRows = 2048;

py::array_t<float> shade_colors(const ShadeInputs& in) {
  const std::size_t n = in.points.size();
  py::array_t<float> out = new_float_array({py::ssize_t(n), 3});
  float* colors = out.mutable_data();
  RowQuery query(in);
  {
    py::gil_scoped_release release;
    for_row_chunks(n, in.threads, [&](std::size_t begin, std::size_t end) {
      std::vector<SurfacePoint> points(kBlockRows);
      std::vector<Eye> eyes(in.eyes.size() == 1 ? 1 : kBlockRows, query.single_eye);
      std::vector<Color> block(kBlockRows);
      for (std::size_t first = begin; first < end; first += kBlockRows) {
        std::size_t count = std::min(kBlockRows, end - first);
        for (std::size_t k = 0; k < count; ++k) points[k] = query.point(first + k);
        if (eyes.size() > 1)
          for (std::size_t k = 0; k < count; ++k) eyes[k] = query.eye(first + k);
        evaluate_lighting_batch(
            std::span(points).first(count), std::span(eyes).first(eyes.size() == 1 ? 1 : count),
            in.material.material, in.scene.lights, in.options, std::span(block).first(count));
        for (std::size_t k = 0; k < count; ++k) put(colors, first + k, block[k]);
      }
    });
  }
  return out;
}

// The arrays of one light's terms, named as in `phong shade --json`.
struct LightArrays {
  py::array_t<float> l, d, S, SP, A, n_dot_l, h_or_r, cosine, power, beta, rho_s, ambient, diffuse,
      specular;
};

py::dict shade_terms(const ShadeInputs& in) {
  const auto n = py::ssize_t(in.points.size());
  auto vec3 = [n] { return new_float_array({n, 3}); };
  auto scalar = [n] { return new_float_array({n}); };
  py::array_t<float> color = vec3(), unclamped = vec3(), emissive = vec3(), global_ambient = vec3(),
                     nn = vec3(), vv = vec3();
  py::array_t<bool> flipped(std::vector<py::ssize_t>{n});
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
  RowQuery query(in);
  {
    py::gil_scoped_release release;
    for_row_chunks(std::size_t(n), in.threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        LightingBreakdown b = explain_lighting(query.point(i), query.eye(i), in.material.material,
                                               in.scene.lights, in.options);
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
         std::optional<int> threads) -> py::object {
        if (threads && (*threads < 1 || *threads > 1024))
          throw InputError("threads: " + std::to_string(*threads) + " is not in [1, 1024]");
        ShadeInputs in = read_shade_inputs(scene, points, normals, eye, material, profile);
        in.threads = std::size_t(threads.value_or(0));
        if (terms) return shade_terms(in);
        return shade_colors(in);
      },
      py::arg("scene"), py::arg("points"), py::arg("normals"), py::arg("eye"),
      py::arg("material") = py::none(), py::arg("profile") = py::none(), py::arg("terms") = false,
      py::kw_only(), py::arg("threads") = py::none(),
      R"doc(shade(scene, points, normals, eye, material=None, profile=None, terms=False, *, threads=None)

The lighting equation at N surface points at once, exactly as ``phong shade`` evaluates it
at one: the scene's lights, its ``lighting`` rules and one of its materials.

scene     None (the built-in scene), a path to a scene file, or a dict in the scene-file
          format (docs/scene-format.md).
points    (N, 3) float32 or float64: the surface points x, world space.
normals   (N, 3) or (3,): the surface normals n (normalised here; a zero normal gets no
          diffuse or specular). Facing is decided by the side the eye is on.
eye       (N, 3) or (3,): the eye position per point, or one for all. The infinite viewer
          looks from it towards the scene camera's target, as ``phong shade --eye`` does.
material  the name of one of the scene's materials; default its first (or OpenGL's
          default material in a scene without materials).
profile   "notes", "opengl" or "mesa": replaces the scene's profile; the rules the scene
          sets explicitly still apply over it (as ``phong shade --profile``).
terms     False: an (N, 3) float32 array of colours, clamped per the rules.
          True: a dict of arrays named as in ``phong shade --json``: color, unclamped,
          emissive, global_ambient, n, v (N, 3); normal_flipped (N,) bool; options (dict);
          material (str); lights: per light a dict with index, type and l, h or r,
          rho_s_effective, ambient, diffuse, specular (N, 3) and d (inf for a directional
          light, null in the JSON), S, SP, A, n_dot_l, h_dot_n or r_dot_v, specular_power,
          beta (N,).

threads   worker threads (default one per core); the values are the same for every count.

Colours come from the renderer's SIMD lighting kernel (evaluate_lighting_batch), the terms
from the breakdown `phong shade` prints; both run with the GIL released.
Raises phong.InputError (a ValueError) for a bad scene, material or profile; TypeError for a
wrong dtype and ValueError for a wrong shape or a number that is not finite, naming the
argument.)doc");
}

}  // namespace phong::python
