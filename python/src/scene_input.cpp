#include "scene_input.hpp"

#include "arrays.hpp"
#include "phong/frontend/scene_source.hpp"
#include "phong/mesh/mesh.hpp"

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

Scene read_scene_dict(const py::dict& dict, const std::vector<SceneEdit>& edits) {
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
  auto parsed =
      parse_scene_with_edits(text, kDictSceneName, std::filesystem::current_path(), edits);
  if (!parsed) throw InputError(parsed.error().message);
  Scene scene = std::move(parsed).value();
  scene.file = kDictSceneName;
  for (auto& [index, mesh] : meshes) scene.objects[index].source = MeshDataSpec{mesh, "arrays"};
  return scene;
}

bool is_path(py::handle value) {
  return py::isinstance<py::str>(value) ||
         py::isinstance(value, py::module_::import("os").attr("PathLike"));
}

std::string path_text(py::handle value) {
  return py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
}

// {"objects": [{"mesh": PATH}]} and nothing else: the model at PATH, as if PATH were given.
std::optional<std::string> bare_model_path(const py::dict& dict) {
  if (dict.size() != 1 || !dict.contains("objects")) return std::nullopt;
  py::object objects = dict["objects"];
  if (!py::isinstance<py::list>(objects) && !py::isinstance<py::tuple>(objects))
    return std::nullopt;
  if (py::len(objects) != 1) return std::nullopt;
  py::object object = objects[py::int_(0)];
  if (!py::isinstance<py::dict>(object)) return std::nullopt;
  auto o = py::reinterpret_borrow<py::dict>(object);
  if (o.size() != 1 || !o.contains("mesh") || !is_path(o["mesh"])) return std::nullopt;
  std::string path = path_text(o["mesh"]);
  if (!is_model_path(path)) return std::nullopt;
  return path;
}

template <class T, class Parse>
T read_choice(const char* name, const std::optional<std::string>& text, Parse&& parse,
              const char* choices, T fallback) {
  if (!text) return fallback;
  auto value = parse(*text);
  if (!value) throw InputError(std::string(name) + ": \"" + *text + "\" is not one of " + choices);
  return *value;
}

Scene read_model_scene(const std::string& path, const SceneReading& reading) {
  ModelSceneOptions options;
  options.view = read_choice("view", reading.view, parse_view_preset, kViewPresetNames,
                             ViewPreset::three_quarter);
  options.up = read_choice("up", reading.up, parse_up_axis, kUpAxisNames, UpAxis::plus_y);
  std::tie(options.width, options.height) = reading.model_size;
  auto source = open_scene_source(path, options, reading.limits, {}, kept_model_files());
  if (!source) throw InputError(source.error().message);
  auto scene = parse_scene_source(source.value(), reading.edits);
  if (!scene) throw InputError(scene.error().message);
  return std::move(scene).value();
}

// confine holds for scenes as for models: prepare_scene checks every path a scene names.
void refuse_model_options(const SceneReading& reading) {
  if (reading.view)
    throw InputError(std::string("view: frames a model (") + kModelExtensions +
                     "); a scene keeps its own camera (change it with "
                     "set={\"/camera/eye\": [x, y, z]})");
  if (reading.up)
    throw InputError(std::string("up: turns a model (") + kModelExtensions +
                     "); a scene turns its objects with their transform "
                     "(set={\"/objects/0/transform/rotate_deg\": [x, y, z]})");
}

}  // namespace

std::shared_ptr<MeshFiles> kept_model_files() {
  static auto files = std::make_shared<MeshFiles>(4);
  return files;
}

ModelPathPolicy read_confine(py::handle confine) {
  ModelPathPolicy policy;
  if (confine.is_none()) return policy;
  const std::string folder = path_text(confine);
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw InputError("confine: \"" + folder + "\" is not a folder");
  policy.confine = folder;
  return policy;
}

std::vector<SceneEdit> read_scene_edits(py::handle set) {
  std::vector<SceneEdit> edits;
  if (set.is_none()) return edits;
  if (!py::isinstance<py::dict>(set))
    throw py::type_error(
        "set: expected a dict of JSON pointers and values, such as "
        "{\"/materials/red/shininess\": 64}, got " +
        py::str(py::type::of(set).attr("__name__")).cast<std::string>());
  py::object dumps = py::module_::import("json").attr("dumps");
  for (auto item : py::reinterpret_borrow<py::dict>(set)) {
    if (!py::isinstance<py::str>(item.first))
      throw py::type_error("set: each key is a JSON pointer (a str), such as \"/camera/eye\"");
    std::string pointer = item.first.cast<std::string>();
    std::string value =
        dumps(item.second, py::arg("default") = py::cpp_function(json_default)).cast<std::string>();
    auto edit = parse_scene_edit(pointer + "=" + value, "set");
    if (!edit) throw InputError(edit.error().message);
    edits.push_back(std::move(edit).value());
  }
  return edits;
}

void warn_all(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
}

Scene read_scene(py::handle scene, const SceneReading& reading) {
  Scene out;
  std::optional<std::string> model;
  if (is_path(scene) && is_model_path(path_text(scene)))
    model = path_text(scene);
  else if (py::isinstance<py::dict>(scene))
    model = bare_model_path(py::reinterpret_borrow<py::dict>(scene));
  if (!model) refuse_model_options(reading);

  if (model) {
    out = read_model_scene(*model, reading);
  } else if (scene.is_none()) {
    auto parsed = parse_scene_source(open_scene_source({}).value(), reading.edits);
    if (!parsed) throw InputError(parsed.error().message);
    out = std::move(parsed).value();
  } else if (py::isinstance<py::dict>(scene)) {
    out = read_scene_dict(py::reinterpret_borrow<py::dict>(scene), reading.edits);
  } else if (is_path(scene)) {
    auto loaded = load_scene_with_edits(path_text(scene), reading.edits);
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
