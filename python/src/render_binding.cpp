// phong.render and phong.explain: a scene drawn by the renderer, and the pixel probe.
#include "arrays.hpp"
#include "bindings.hpp"
#include "camera_argument.hpp"
#include "phong/frontend/model_scene.hpp"
#include "phong/frontend/prepared_scene.hpp"
#include "phong/frontend/render_overrides.hpp"
#include "phong/report/report.hpp"
#include "scene_input.hpp"

#include <pybind11/stl.h>

#include <cstring>

namespace phong::python {

namespace {

// What `phong render` and `phong explain` take as flags, given here as keyword arguments.
// Size, shading and samples are the library's RenderOverrides, checked there as the command
// line's and the page's are.
struct RenderOptions {
  RenderOverrides frame;
  std::optional<int> threads;
  AovSelection aovs;
  SceneReading reading;  // view, up, set
  py::object camera = py::none();
};

PreparedScene prepared_scene_of(py::handle scene_arg, RenderOptions o, OutputKind output) {
  if (auto e = check_render_overrides(o.frame)) throw InputError(e->message);
  // A model is framed for the image's aspect ratio, as `phong render --size` frames it (the
  // sides were checked: they fit an int).
  ModelSceneOptions defaults;
  o.reading.model_size = {int(o.frame.width.value_or(defaults.width)),
                          int(o.frame.height.value_or(defaults.height))};
  Scene scene = read_scene(scene_arg, o.reading);
  if (auto e = apply_render_overrides(o.frame, scene)) throw InputError(e->message);
  if (!o.camera.is_none()) apply_camera_argument(o.camera, scene);
  if (o.threads && (*o.threads < 1 || *o.threads > 1024))
    throw InputError("threads: " + std::to_string(*o.threads) + " is outside [1, 1024]");
  auto frame = prepare_scene(std::move(scene), output, o.reading.limits, kept_model_files().get());
  if (!frame) throw InputError(frame.error().message);
  PreparedScene f = std::move(frame).value();
  warn_all(f.world.warnings);
  f.settings.threads = o.threads.value_or(0);
  f.settings.aovs = o.aovs;
  return f;
}

AovSelection read_aovs(py::handle names) {
  AovSelection a;
  if (py::isinstance<py::str>(names))
    throw py::type_error(
        "aovs: expected a sequence of names such as (\"diffuse\", \"depth\"), got a str");
  for (py::handle item : names) {
    std::string name = py::str(item).cast<std::string>();
    if (!select_aov(a, name)) throw InputError("aovs: \"" + name + "\" is not one of " + kAovNames);
  }
  return a;
}

static_assert(sizeof(Color) == 3 * sizeof(float), "Image pixels are packed RGB floats");

py::array_t<float> image_array(const Image& image) {
  py::array_t<float> out = new_float_array({image.height, image.width, 3});
  std::memcpy(out.mutable_data(), image.pixels.data(), image.pixels.size() * sizeof(Color));
  return out;
}

// A transparent frame (RenderSettings::transparent_background): straight RGB and its alpha.
py::array_t<float> rgba_array(const Image& image, const Image& alpha) {
  py::array_t<float> out = new_float_array({image.height, image.width, 4});
  float* p = out.mutable_data();
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const Color& c = image.pixels[i];
    p[4 * i] = c.r, p[4 * i + 1] = c.g, p[4 * i + 2] = c.b, p[4 * i + 3] = alpha.pixels[i].r;
  }
  return out;
}

// One number a pixel (the renderer repeats it in every channel).
py::array_t<float> one_value_array(const Image& image) {
  py::array_t<float> out(std::vector<py::ssize_t>{image.height, image.width});
  float* p = out.mutable_data();
  for (std::size_t i = 0; i < image.pixels.size(); ++i) p[i] = image.pixels[i].r;
  return out;
}

py::array_t<std::uint32_t> id_array(const IdImage& image) {
  py::array_t<std::uint32_t> out(std::vector<py::ssize_t>{image.height, image.width});
  std::memcpy(out.mutable_data(), image.ids.data(), image.ids.size() * sizeof(std::uint32_t));
  return out;
}

py::object aov_array(const RenderOutput& out, const AovSlot& slot) {
  switch (slot.values) {
    case AovValues::three: return image_array(*(out.*slot.image));
    case AovValues::one: return one_value_array(*(out.*slot.image));
    case AovValues::id: return id_array(*(out.*slot.ids));
  }
  return py::none();
}

// Sizes and samples as 64-bit numbers, so that the library's check (not pybind11's conversion)
// refuses one too large for an int, with its message.
using Number = std::optional<std::int64_t>;

SceneReading scene_reading(std::optional<std::string> view, std::optional<std::string> up,
                           py::handle set, py::handle confine) {
  SceneReading reading{std::move(view), std::move(up), {}, read_scene_edits(set)};
  reading.limits.paths = read_confine(confine);
  return reading;
}

py::object render_frame(py::handle scene, Number width, Number height,
                        std::optional<std::string> shading, Number samples,
                        std::optional<int> threads, py::handle aovs,
                        std::optional<std::string> view, std::optional<std::string> up,
                        py::handle set, py::object camera, bool with_camera, py::handle confine) {
  RenderOptions o{{width, height, shading, samples},
                  threads,
                  read_aovs(aovs),
                  scene_reading(std::move(view), std::move(up), set, confine),
                  camera};
  PreparedScene frame = prepared_scene_of(scene, o, OutputKind::floating_point);
  RenderOutput out;
  {
    // A Ctrl-C (or another signal with a Python handler) is looked for between tiles: the
    // frame stops there and the handler's exception is raised.
    py::gil_scoped_release release;
    out = render(frame.input(), {}, [] {
      py::gil_scoped_acquire hold;
      return PyErr_CheckSignals() != 0;
    });
  }
  if (out.stats.cancelled) throw py::error_already_set();
  py::array_t<float> color = out.alpha ? rgba_array(out.color, *out.alpha) : image_array(out.color);
  py::object used = py::none();
  if (with_camera)
    used = camera_dict(frame.scene.camera, frame.settings.width, frame.settings.height,
                       axes_of_camera_argument(camera));
  if (!o.aovs.any()) return with_camera ? py::object(py::make_tuple(color, used)) : color;
  py::dict extra;
  for (const AovSlot& slot : kAovSlots)
    if (slot.present_in(out)) extra[slot.name] = aov_array(out, slot);
  // What material_id k names: the frame's material k - 1; instance k: the object it places.
  if (o.aovs.material_id) extra["material_names"] = py::cast(frame.world.material_names);
  if (o.aovs.instance_id) {
    std::vector<std::uint32_t> object_ids;
    for (std::uint32_t object : frame.world.instance_objects) object_ids.push_back(object + 1);
    extra["instance_objects"] = py::cast(object_ids);
    py::list nodes;
    for (const std::string& node : frame.world.instance_nodes)
      nodes.append(node.empty() ? py::object(py::none()) : py::object(py::str(node)));
    extra["instance_nodes"] = nodes;
  }
  return with_camera ? py::make_tuple(color, extra, used) : py::make_tuple(color, extra);
}

py::object explain_pixel_at(py::handle scene, int x, int y, Number width, Number height,
                            std::optional<std::string> shading, Number samples,
                            std::optional<std::string> view, std::optional<std::string> up,
                            py::handle set, py::handle confine) {
  RenderOptions o{{width, height, shading, samples},
                  std::nullopt,
                  {},
                  scene_reading(std::move(view), std::move(up), set, confine)};
  PreparedScene frame = prepared_scene_of(scene, o, OutputKind::fixed_point);
  auto check = [](const char* name, int v, int size) {
    if (v < 0 || v >= size)
      throw InputError(std::string(name) + ": " + std::to_string(v) + " is not a pixel in [0, " +
                       std::to_string(size - 1) + "]");
  };
  check("x", x, frame.settings.width);
  check("y", y, frame.settings.height);
  std::string text;
  {
    py::gil_scoped_release release;
    text = report::explain_json(frame, report::explain_pixel(frame, x, y));
  }
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace

void bind_render(py::module_& m) {
  m.def(
      "render", &render_frame, py::arg("scene") = py::none(), py::arg("width") = py::none(),
      py::arg("height") = py::none(), py::arg("shading") = py::none(),
      py::arg("samples") = py::none(), py::arg("threads") = py::none(),
      py::arg("aovs") = py::tuple(), py::kw_only(), py::arg("view") = py::none(),
      py::arg("up") = py::none(), py::arg("set") = py::none(), py::arg("camera") = py::none(),
      py::arg("with_camera") = false, py::arg("confine") = py::none(),
      R"doc(render(scene=None, width=None, height=None, shading=None, samples=None, threads=None, aovs=(), *, view=None, up=None, set=None, camera=None, with_camera=False, confine=None)

Renders the scene with phong's rasterizer and returns the frame as an (H, W, 3) float32
array, linear and unclamped: the values ``phong render -o out.exr`` writes (row 0 at the
top). Write it as a PNG with ``numpy.clip(image, 0, 1)`` and rounding (v * 255 + 0.5).

scene     None (the built-in scene), a path to a scene file, a path to a model (.obj,
          .ply, .stl), or a dict in the scene-file format; an object's "mesh" may be a dict
          of arrays (see load_mesh). A model, or {"objects": [{"mesh": "bunny.obj"}]} with
          nothing else in it, is drawn as ``phong render bunny.obj`` draws it: the camera
          framed on the model for the image's aspect ratio, the three-light rig, the
          model's MTL materials or the default one.
width, height, shading ("flat", "gouraud", "phong"), samples (1 to 64): override the
          scene's, as ``--size``, ``--shading`` and ``--samples`` do.
threads   worker threads (default one per core, and one below 2^20 samples a frame, about
          640x360 at 4 samples, where a second thread does not pay); the image is the same
          for every count.
aovs      names among "emissive", "ambient", "diffuse", "specular", "normal", "depth", "uv",
          "albedo", "window_depth", "coverage", "object_id", "instance_id", "material_id",
          "camera_normal". When any is given the result is (image, dict): each term image
          (H, W, 3), the world-space normal (H, W, 3), the depth along the view axis (H, W),
          0 where nothing is; window_depth (H, W) in [0, 1], 1 where nothing is; coverage
          (H, W), the fraction of the pixel's samples covered; object_id, instance_id and
          material_id (H, W) uint32, 0 where nothing is: 1 + the index of the scene's object,
          of the instance (one placement of a mesh: an object, or each node of a glTF model
          that places a mesh; the dict's "instance_objects"[k - 1] is instance k's object
          id, "instance_nodes"[k - 1] its glTF node, "/nodes/3", or None) and of the
          frame's material (named by the dict's "material_names") covering most of the
          pixel's samples (docs/cli.md, "Ids"); camera_normal (H, W, 3), the normal in
          OpenGL's camera axes (x right, y up, z towards the viewer).
view      for a model: the view it is framed from, one of three-quarter (default), front,
          back, left, right, top, bottom, iso (``--view``).
up        for a model: which of its axes points up, +Y (default), -Y, +Z, -Z, +X, -X
          (``--up``; many STL files are +Z).
set       {JSON pointer: value}: changes scene values before the scene is read, in order, as
          ``--set POINTER=VALUE`` does, e.g. {"/materials/model/shininess": 64,
          "/camera/fov_y_deg": 20}; a model's made scene can be changed too.
camera    a dict that replaces the scene's camera, as computer-vision tools write one:
          intrinsics "K" (3x3) or "fx", "fy", "cx", "cy" (pixels; the top-left pixel's centre
          is (0, 0)), a pose "world_from_camera" (4x4) with its "convention": "opencv" (x
          right, y down, z forward) or "opengl" (x right, y up, z backward), "near", "far",
          "projection": "perspective" or "orthographic" (then "ortho_height", the world units
          the image spans vertically, or K's fx = fy in pixels per world unit).
          What is not given is the scene's. phong's projection is centred with square
          pixels: fx = fy, cx = (width - 1) / 2, cy = (height - 1) / 2; others are an
          InputError.
with_camera  True: also return the camera used, as such a dict (K, fx, fy, cx, cy,
          world_from_camera in the given convention, OpenCV's by default, near, far, width,
          height, projection, ortho_height for an orthographic one): (image, camera), or
          (image, aovs, camera) with AOVs.
confine   for a model from an untrusted source, a folder: the model and every file it names
          (MTL libraries, texture images) must resolve inside it, through symlinks too, or
          InputError names the path (``--confine``); a scene that is not a model is refused.

The image is (H, W, 3) float32, linear; a scene whose image.background is "transparent"
gives (H, W, 4): the colour straight (not multiplied by alpha) and its alpha, the pixel's
coverage by the surfaces (blended ones by their alpha).

The frame renders with the GIL released; Ctrl-C stops it between tiles (KeyboardInterrupt). Raises phong.InputError for a bad scene or option,
with the command line's message.)doc");

  m.def(
      "explain", &explain_pixel_at, py::arg("scene"), py::arg("x"), py::arg("y"),
      py::arg("width") = py::none(), py::arg("height") = py::none(),
      py::arg("shading") = py::none(), py::arg("samples") = py::none(), py::kw_only(),
      py::arg("view") = py::none(), py::arg("up") = py::none(), py::arg("set") = py::none(),
      py::arg("confine") = py::none(),
      R"doc(explain(scene, x, y, width=None, height=None, shading=None, samples=None, *, view=None, up=None, set=None, confine=None)

The pixel probe: what the renderer draws at the centre of pixel (x, y), row 0 at the top,
and every term of the lighting there. Returns the dict ``phong explain --json`` prints
(covered, object, triangle, material, barycentric, position, normal, facing, depth,
pixel_color, the Gouraud vertex colours under Gouraud shading, and lighting: the breakdown).
As the command line, the frame is that of a PNG (colours clamped unless the scene says).
scene, view, up, set and confine are as render's.

Raises phong.InputError for a bad scene or a pixel outside the image.)doc");
}

}  // namespace phong::python
