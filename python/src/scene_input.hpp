// The `scene` argument of every function: None (the built-in scene), a path to a scene file, or
// a dict in the scene-file format. A dict is written out as JSON text and parsed by the library,
// so its errors are the command line's, with JSON pointers ("scene /lights/0/cutoff_deg: ...").
// An object's "mesh" may be a dict of arrays (positions, indices, optional normals, colors and
// uvs, as load_mesh returns them) instead of a file name.
// A path to a model (.obj, .ply, .stl, .gltf, .glb), or the dict {"objects": [{"mesh":
// "bunny.obj"}]} that names nothing else, is the scene `phong render bunny.obj` makes for it
// (framing, light rig, view and up), from the library's open_scene_source as the command line's.
#pragma once

#include "phong/frontend/scene_edits.hpp"
#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"
#include "phong/scene/world.hpp"

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace phong::python {

namespace py = pybind11;

// Bad input the command line would refuse with exit code 2; Python sees phong.InputError,
// a ValueError, with the command line's message.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The command line's --view, --up, --set and --confine, as keyword arguments.
struct SceneReading {
  std::optional<std::string> view, up;        // for a model only, as --view and --up
  std::pair<int, int> model_size{1024, 768};  // a model is framed for this aspect ratio
  std::vector<SceneEdit> edits;               // set={pointer: value}, in the dict's order
  MeshLimits limits = {};                     // confine= as paths.confine, for a model only
};

// confine=None or a folder (str or os.PathLike), as --confine DIR.
ModelPathPolicy read_confine(py::handle confine);

// set={"/materials/red/shininess": 64, ...}: each value is written as JSON, as --set takes it.
std::vector<SceneEdit> read_scene_edits(py::handle set);

Scene read_scene(py::handle scene, const SceneReading& reading = {});

// The model files of the module's renders: a script that renders one model many times (a
// grader's parameter sweep, a data set's views) reads it once, and again only when the file
// changes. A few are kept, so a script that walks through many models does not keep them all.
// Used only with the GIL held.
std::shared_ptr<MeshFiles> kept_model_files();

// Loader and scene warnings go to Python's warnings module, as the CLI prints them on stderr.
void warn_all(const std::vector<std::string>& warnings);

}  // namespace phong::python
