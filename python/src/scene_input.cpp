#include "scene_input.hpp"

#include "arrays.hpp"
#include "phong/mesh/mesh.hpp"
#include "phong/scene/builtin.hpp"

#include <filesystem>
#include <map>
#include <memory>

namespace phong::python {

namespace {

// What messages call a scene given as a dict: the argument's name.
constexpr const char* kDictSceneName = "scene";
// Stands in the JSON text for a mesh given as arrays; replaced after parsing, never opened.
constexpr const char* kArraysPlaceholder = "<arrays>";

std::shared_ptr<TriangleMesh> read_mesh_arrays(py::handle value, const std::string& name) {
  if (!py::isinstance<py::dict>(value))
    throw py::type_error(name +
                         ": expected a file name or a dict with positions, indices and "
                         "optional normals, colors and uvs");
  auto d = py::reinterpret_borrow<py::dict>(value);
  for (auto item : d) {
    std::string key = py::str(item.first).cast<std::string>();
    if (key != "positions" && key != "indices" && key != "normals" && key != "colors" &&
        key != "uvs")
      throw py::value_error(name + ": unknown key \"" + key +
                            "\" (expected positions, indices, normals, colors, uvs)");
  }
  if (!d.contains("positions") || !d.contains("indices"))
    throw py::value_error(name + ": needs \"positions\" (V, 3) and \"indices\" (T, 3)");
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->positions = read_vec3_rows(d["positions"], name + "['positions']", SingleRow::refused);
  std::size_t vertices = mesh->positions.size();
  mesh->triangles = read_index_rows(d["indices"], name + "['indices']");
  if (d.contains("normals") && !d["normals"].is_none())
    mesh->normals =
        read_vec3_rows(d["normals"], name + "['normals']", SingleRow::refused, vertices);
  if (d.contains("colors") && !d["colors"].is_none()) {
    auto colors = read_vec3_rows(d["colors"], name + "['colors']", SingleRow::refused, vertices);
    for (const Vec3& c : colors) mesh->colors.push_back({c.x, c.y, c.z});
  }
  if (d.contains("uvs") && !d["uvs"].is_none())
    mesh->uvs = read_vec2_rows(d["uvs"], name + "['uvs']", vertices);
  return mesh;
}

// numpy values inside a scene dict become plain JSON numbers and lists.
py::object json_default(py::handle value) {
  if (py::isinstance<py::array>(value)) return value.attr("tolist")();
  py::module_ np = py::module_::import("numpy");
  if (py::isinstance(value, np.attr("generic"))) return value.attr("item")();
  if (py::isinstance(value, py::module_::import("os").attr("PathLike")))
    return py::module_::import("os").attr("fspath")(value);
  throw py::type_error(std::string(kDictSceneName) + ": " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                       " is not a value a scene file can hold");
}

Scene read_scene_dict(const py::dict& dict) {
  // A shallow copy with each arrays mesh replaced by the placeholder; the arrays are kept by
  // object index, which parse_scene preserves (it reads the objects in order).
  // (py::dict(x) and py::list(x) of a dict or list borrow it: the copies are made with copy().)
  py::dict copy = dict.attr("copy")();
  std::map<std::size_t, std::shared_ptr<TriangleMesh>> meshes;
  if (copy.contains("objects") && py::isinstance<py::list>(copy["objects"])) {
    py::list objects = copy["objects"].attr("copy")();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (!py::isinstance<py::dict>(objects[i])) continue;
      py::dict object = objects[i].attr("copy")();
      py::object mesh = object.contains("mesh") ? py::object(object["mesh"]) : py::none();
      if (mesh.is_none() || py::isinstance<py::str>(mesh) ||
          py::isinstance(mesh, py::module_::import("os").attr("PathLike")))
        continue;
      meshes[i] = read_mesh_arrays(mesh, "scene['objects'][" + std::to_string(i) + "]['mesh']");
      object["mesh"] = kArraysPlaceholder;
      objects[i] = object;
    }
    copy["objects"] = objects;
  }
  std::string text = py::module_::import("json")
                         .attr("dumps")(copy, py::arg("default") = py::cpp_function(json_default))
                         .cast<std::string>();
  auto parsed = parse_scene(text, kDictSceneName, std::filesystem::current_path());
  if (!parsed) throw InputError(parsed.error().message);
  Scene scene = std::move(parsed).value();
  scene.file = kDictSceneName;
  for (auto& [index, mesh] : meshes) scene.objects[index].source = MeshDataSpec{mesh, "arrays"};
  return scene;
}

}  // namespace

void warn_all(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
}

Scene read_scene(py::handle scene) {
  Scene out;
  if (scene.is_none()) {
    out = builtin_scene();
  } else if (py::isinstance<py::dict>(scene)) {
    out = read_scene_dict(py::reinterpret_borrow<py::dict>(scene));
  } else if (py::isinstance<py::str>(scene) ||
             py::isinstance(scene, py::module_::import("os").attr("PathLike"))) {
    std::string path = py::str(py::module_::import("os").attr("fspath")(scene)).cast<std::string>();
    auto loaded = load_scene(path);
    if (!loaded) throw InputError(loaded.error().message);
    out = std::move(loaded).value();
  } else {
    throw py::type_error("scene: expected None (the built-in scene), a path or a dict, got " +
                         py::str(py::type::of(scene).attr("__name__")).cast<std::string>());
  }
  warn_all(out.warnings);
  return out;
}

}  // namespace phong::python
