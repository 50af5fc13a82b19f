// phong.load_mesh: a model file as numpy arrays, the form a scene object's "mesh" also takes.
#include "arrays.hpp"
#include "bindings.hpp"
#include "phong/mesh/load.hpp"
#include "scene_input.hpp"

#include <pybind11/stl.h>

#include <cstring>

namespace phong::python {

namespace {

template <class T>
py::object rows_array(const std::vector<T>& rows) {
  static_assert(sizeof(T) == T::kSize * sizeof(float), "packed rows of floats");
  py::array_t<float> out = new_float_array({py::ssize_t(rows.size()), py::ssize_t(T::kSize)});
  if (!rows.empty()) std::memcpy(out.mutable_data(), rows.data(), rows.size() * sizeof(T));
  return out;
}

py::dict load_mesh_arrays(py::handle path_arg, std::optional<float> crease_angle_deg,
                          py::handle confine) {
  std::string path =
      py::str(py::module_::import("os").attr("fspath")(path_arg)).cast<std::string>();
  if (crease_angle_deg && !(*crease_angle_deg >= 0 && *crease_angle_deg <= 180))
    throw InputError("crease_angle_deg: " + std::to_string(*crease_angle_deg) +
                     " is not in [0, 180]");
  MeshLimits limits;
  limits.paths = read_confine(confine);
  Result<LoadedMesh> loaded = Error{};
  {
    py::gil_scoped_release release;
    loaded = load_mesh(path, limits);
    if (loaded && loaded.value().mesh.normals.empty() && crease_angle_deg)
      generate_normals(loaded.value().mesh, *crease_angle_deg);
  }
  if (!loaded) throw InputError(loaded.error().message);
  warn_all(loaded.value().warnings);
  const TriangleMesh& mesh = loaded.value().mesh;
  py::dict out;
  out["positions"] = rows_array(mesh.positions);
  out["normals"] = mesh.normals.empty() ? py::none() : rows_array(mesh.normals);
  py::array_t<std::uint32_t> indices(
      std::vector<py::ssize_t>{py::ssize_t(mesh.triangles.size()), 3});
  if (!mesh.triangles.empty())
    std::memcpy(indices.mutable_data(), mesh.triangles.data(),
                mesh.triangles.size() * 3 * sizeof(std::uint32_t));
  out["indices"] = indices;
  out["colors"] = mesh.colors.empty() ? py::none() : rows_array(mesh.colors);
  out["uvs"] = mesh.uvs.empty() ? py::none() : rows_array(mesh.uvs);
  return out;
}

}  // namespace

void bind_mesh(py::module_& m) {
  m.def("load_mesh", &load_mesh_arrays, py::arg("path"), py::arg("crease_angle_deg") = 60.0f,
        py::kw_only(), py::arg("confine") = py::none(),
        R"doc(load_mesh(path, crease_angle_deg=60.0, *, confine=None)

Loads an OBJ, PLY or STL file with phong's loaders (every index and number checked) and
returns a dict of arrays:

positions  (V, 3) float32, object space
normals    (V, 3) float32, unit; a file without normals gets them generated as a scene
           object with this crease_angle_deg would (vertices on sharper edges are split);
           None if the file has none and crease_angle_deg is None
indices    (T, 3) uint32, counter-clockwise triangles
colors     (V, 3) float32 per-vertex colours, or None
uvs        (V, 2) float32 texture coordinates (s, t), (0, 0) the image's bottom-left corner
           (OBJ vt, PLY u v), or None

The dict is what a scene object's "mesh" may be instead of a file name:
``{"objects": [{"mesh": phong.load_mesh("bunny.obj"), "material": "red"}]}``; a scene
material's "diffuse_map" is sampled at its uvs. The file's own (MTL) materials, and their
maps, are not part of it. confine is render's: the file, and the MTL libraries it reads, must
resolve inside that folder. Raises phong.InputError with the loader's message
("file:line:column: reason").)doc");
}

}  // namespace phong::python
