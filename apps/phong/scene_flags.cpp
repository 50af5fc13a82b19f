#include "scene_flags.hpp"

#include "argument_checks.hpp"
#include "cli_support.hpp"
#include "phong/frontend/model_scene.hpp"
#include "phong/frontend/prepared_scene.hpp"

#include <charconv>

namespace phong::cli {

namespace {

// A flag's value, when given, through its parser into out; false, with the message that names the
// flag and its choices, when the parser refuses it.
template <class T, class Parse>
bool read_choice(const char* flag, const std::string& text, Parse&& parse, const char* choices,
                 T& out) {
  if (text.empty()) return true;
  const std::optional<T> value = parse(text);
  if (!value) {
    report_error(std::string(flag) + ": \"" + text + "\" is not one of " + choices, kExitBadInput);
    return false;
  }
  out = *value;
  return true;
}

std::optional<std::vector<SceneEdit>> parse_edits(const std::vector<std::string>& sets) {
  std::vector<SceneEdit> edits;
  for (const std::string& s : sets) {
    auto e = parse_scene_edit(s, "--set");
    if (!e) {
      report_error(e.error().message, kExitBadInput);
      return std::nullopt;
    }
    edits.push_back(std::move(e).value());
  }
  return edits;
}

// The objects --fit names: all, an index into the scene's objects, or the file name (or path as
// the scene gives it) of exactly one object's model. nullopt after the error has been reported.
std::optional<std::pair<std::size_t, std::size_t>> objects_to_fit(const std::string& fit,
                                                                  const Scene& scene) {
  const std::size_t count = scene.objects.size();
  if (fit == "all") return std::pair{std::size_t(0), count};
  std::size_t index = 0;
  auto [end, ec] = std::from_chars(fit.data(), fit.data() + fit.size(), index);
  if (ec == std::errc() && end == fit.data() + fit.size()) {
    if (index < count) return std::pair{index, index + 1};
    report_error("--fit " + fit + ": the scene has " + std::to_string(count) +
                     (count == 1 ? " object (index 0)"
                                 : " objects (indices 0 to " + std::to_string(count - 1) + ")"),
                 kExitBadInput);
    return std::nullopt;
  }
  std::vector<std::size_t> named;
  std::string models;
  for (std::size_t i = 0; i < count; ++i)
    if (const auto* file = std::get_if<MeshFileSpec>(&scene.objects[i].source)) {
      models += (models.empty() ? "" : ", ") + file->path.filename().string();
      if (file->path.filename() == fit || file->path == fit) named.push_back(i);
    }
  if (named.size() == 1) return std::pair{named[0], named[0] + 1};
  report_error("--fit " + fit + ": " +
                   (named.empty() ? "no object is all, an index or a model named so (" +
                                        (models.empty() ? std::string("the scene has no models")
                                                        : "its models: " + models) +
                                        ")"
                                  : std::to_string(named.size()) +
                                        " objects draw a model of that name: give the index"),
               kExitBadInput);
  return std::nullopt;
}

}  // namespace

void SceneFlags::add_scene_argument(CLI::App& sub) {
  sub.add_option("SCENE", scene_path,
                 std::string("scene file (.json) or model (") + kModelExtensions +
                     "); the built-in scene if omitted");
  sub.add_option("MODELS", more_models,
                 "more models, drawn with the first at their own coordinates and framed "
                 "together");
  add_limit_flags(sub);
}

void SceneFlags::add_limit_flags(CLI::App& sub) {
  sub.add_option("--max-pixels", max_pixels, "refuse images larger than this many pixels")
      ->check(positive_whole_number());
  sub.add_option("--set", sets,
                 "POINTER=VALUE: change a scene value by JSON pointer, VALUE in JSON "
                 "(--set /materials/red/shininess=64); repeatable")
      ->take_all()
      ->allow_extra_args(false);
}

void SceneFlags::add_model_flags(CLI::App& sub) {
  sub.add_option("--view", view,
                 std::string("for a model: the view, one of ") + kViewPresetNames +
                     " (default three-quarter)");
  sub.add_option("--camera", camera,
                 "for a model that places cameras (glTF): the one to look through, by name or "
                 "index (default: the first; --view frames the model instead)");
  sub.add_option("--up", up,
                 std::string("for a model: which of its axes points up, one of ") + kUpAxisNames +
                     " (default +Y; many STL files are +Z)");
  sub.add_flag("--ortho", ortho,
               "for a model: an orthographic camera, framed from the view as the perspective "
               "one is (its height what that view spans at the model's centre)");
  sub.add_option("--azimuth", azimuth,
                 "for a model: turn the view DEG about its up axis (right-handed: positive moves "
                 "the eye to the right)");
  sub.add_option("--elevation", elevation,
                 "for a model: then turn the view DEG towards its up axis (positive: from above)");
  sub.add_option("--zoom", zoom,
                 "for a model: FACTOR closer than the framed distance (2: the model twice as "
                 "large), " +
                     format_number(kMinZoom) + " to " + format_number(kMaxZoom));
  sub.add_option("--layout", layout,
                 "for several models: as-is (each at its own coordinates, the default) or grid "
                 "(side by side, each standing on y = 0)");
  sub.add_option("--fit", fit,
                 "OBJECT: move the camera along its view axis to frame one object (its index "
                 "in the scene, as validate lists them, or its model's file name) or all; its "
                 "direction and lens are kept");
  sub.add_option("--save-scene", save_scene,
                 "for a model or the built-in scene: also write that scene (JSON), --set "
                 "applied, as a starting point to edit");
}

void SceneFlags::add_lighting_flags(CLI::App& sub) {
  sub.add_option("--profile", profile, "lighting profile: notes, opengl or mesa")
      ->check(CLI::IsMember({"notes", "opengl", "mesa"}));
  sub.add_option("--specular", specular, "specular term: blinn (h.n) or phong (r.v)")
      ->check(CLI::IsMember({"blinn", "phong"}));
  sub.add_option("--fresnel", fresnel, "Fresnel: none, schlick (l.n) or schlick-view (v.n)")
      ->check(CLI::IsMember({"none", "schlick", "schlick-view"}));
  sub.add_option("--viewer", viewer, "viewer: local or infinite")
      ->check(CLI::IsMember({"local", "infinite"}));
  sub.add_flag("--two-sided", two_sided, "light back faces with the flipped normal");
}

std::optional<Camera> SceneFlags::fitted_camera(const Scene& scene, const World& world) const {
  auto objects = objects_to_fit(fit, scene);
  if (!objects) return std::nullopt;
  const std::uint32_t first = world.object_first_triangle[objects->first],
                      last = world.object_first_triangle[objects->second];
  if (first == last) {
    report_error("--fit " + fit + ": " + scene.objects[objects->first].pointer +
                     " has no triangles to frame",
                 kExitBadInput);
    return std::nullopt;
  }
  return fit_camera(scene.camera, world.mesh, first, last,
                    float(scene.image.width) / float(scene.image.height), zoom.value_or(1));
}

SceneLimits SceneFlags::scene_limits() const {
  SceneLimits limits;
  limits.max_pixels = max_pixels;
  return limits;
}

std::optional<SceneSource> SceneFlags::open(std::pair<int, int> model_size,
                                            const MeshLimits& limits) const {
  std::filesystem::path path(scene_path);
  bool model = !scene_path.empty() && is_model_path(path);
  if (!model && !up.empty()) {
    report_error(std::string("--up turns a model (") + kModelExtensions +
                     "); a scene file turns its objects with their transform "
                     "(/objects/N/transform/rotate_deg)",
                 kExitBadInput);
    return std::nullopt;
  }
  if (!model && !view.empty()) {
    report_error(
        std::string("--view frames a model (") + kModelExtensions +
            "); a scene file keeps its own camera (change it with --set /camera/eye=[x,y,z])",
        kExitBadInput);
    return std::nullopt;
  }
  for (const auto& [flag, given] :
       {std::pair{"--azimuth", azimuth.has_value()},
        std::pair{"--elevation", elevation.has_value()}, std::pair{"--zoom", zoom.has_value()},
        std::pair{"--ortho", ortho}})
    if (!model && given) {
      report_error(std::string(flag) + " changes a model's camera (" + kModelExtensions +
                       "); a scene file keeps its own camera (change it with --set "
                       "/camera/eye=[x,y,z] or /camera/projection)",
                   kExitBadInput);
      return std::nullopt;
    }
  // A scene file is the user's already (and its relative paths would not follow a copy).
  if (!model && !scene_path.empty() && !save_scene.empty()) {
    report_error(
        "--save-scene writes the scene made for a model or the built-in scene; SCENE is a scene "
        "file (copy it instead)",
        kExitBadInput);
    return std::nullopt;
  }
  if (!more_models.empty() && !model) {
    report_error("\"" + more_models.front() +
                     "\" is drawn with SCENE, which must then be a model (" + kModelExtensions +
                     "): " +
                     (scene_path.empty() ? std::string("none was given")
                                         : "\"" + scene_path + "\" is not one"),
                 kExitBadInput);
    return std::nullopt;
  }
  if (!layout.empty() && !model) {
    report_error(std::string("--layout places several models (") + kModelExtensions +
                     "); a scene file places its objects with their transforms",
                 kExitBadInput);
    return std::nullopt;
  }
  if (!more_models.empty() && !camera.empty()) {
    report_error("--camera looks through one model's camera; several models are framed together",
                 kExitBadInput);
    return std::nullopt;
  }
  ModelSceneOptions options;
  if (model) {
    if (!read_choice("--view", view, parse_view_preset, kViewPresetNames, options.view) ||
        !read_choice("--up", up, parse_up_axis, kUpAxisNames, options.up) ||
        !read_choice("--layout", layout, parse_model_layout, "as-is, grid", options.layout))
      return std::nullopt;
    std::tie(options.width, options.height) = model_size;
    options.orbit = {azimuth.value_or(0), elevation.value_or(0), zoom.value_or(1)};
    if (auto problem = find_view_orbit_problem(options.orbit)) {
      report_error("--" + *problem, kExitBadInput);
      return std::nullopt;
    }
    if (!view.empty() && !camera.empty()) {
      report_error(
          "--view frames the model and --camera looks through one of its cameras: "
          "give one of them",
          kExitBadInput);
      return std::nullopt;
    }
    // An orbit moves the framed camera, --ortho projects it: it frames the model, as --view
    // does.
    const bool orbited = azimuth || elevation || zoom || ortho;
    if (orbited && !camera.empty()) {
      report_error(
          "--azimuth, --elevation, --zoom and --ortho change the framed camera and --camera "
          "looks through one of the model's cameras: give one of them",
          kExitBadInput);
      return std::nullopt;
    }
    options.camera_source =
        view.empty() && !orbited ? ModelCameraSource::file_if_any : ModelCameraSource::framed;
    options.camera = camera;
    options.projection = ortho ? Projection::orthographic : Projection::perspective;
    if (!save_scene.empty()) {
      options.scene_dir = std::filesystem::path(save_scene).parent_path();
      if (options.scene_dir.empty()) options.scene_dir = ".";
    }
  }
  std::vector<std::filesystem::path> models{path};
  models.insert(models.end(), more_models.begin(), more_models.end());
  auto opened = more_models.empty() ? open_scene_source(path, options, limits, scene_limits())
                                    : open_models_source(models, options, limits);
  if (!opened) {
    report_error(opened.error().message, kExitBadInput);
    return std::nullopt;
  }
  SceneSource source = std::move(opened).value();

  if (!save_scene.empty()) {
    auto edits = parse_edits(sets);
    if (!edits) return std::nullopt;
    if (!fit.empty()) {
      // The fitted camera is saved as edits of /camera, so the file draws what --fit draws.
      auto scene =
          parse_scene_with_edits(source.text, source.name, source.base_dir, *edits, scene_limits());
      if (!scene) {
        report_error(scene.error().message, kExitBadInput);
        return std::nullopt;
      }
      auto prepared =
          prepare_scene(scene.value(), OutputKind::fixed_point, limits, source.models.get());
      if (!prepared) {
        report_error(prepared.error().message, kExitBadInput);
        return std::nullopt;
      }
      auto fitted = fitted_camera(prepared.value().scene, prepared.value().world);
      if (!fitted) return std::nullopt;
      auto vec = [](const Vec3& v) {
        return Json::array({tidy_number(v.x), tidy_number(v.y), tidy_number(v.z)}).dump();
      };
      const std::string why = "--fit " + fit;
      edits->push_back({"/camera/eye", vec(fitted->eye), why});
      edits->push_back({"/camera/target", vec(fitted->target), why});
      edits->push_back({"/camera/near", Json(tidy_number(fitted->near)).dump(), why});
      edits->push_back({"/camera/far", Json(tidy_number(fitted->far)).dump(), why});
      if (fitted->projection == Projection::orthographic)
        edits->push_back(
            {"/camera/ortho_height", Json(tidy_number(fitted->ortho_height)).dump(), why});
    }
    auto edited = apply_scene_edits(source.text, source.name, *edits);
    if (!edited) {
      report_error(edited.error().message, kExitBadInput);
      return std::nullopt;
    }
    // The saved scene must read back: check it before writing it.
    auto scene =
        parse_scene_with_edits(source.text, source.name, source.base_dir, *edits, scene_limits());
    if (!scene) {
      report_error(scene.error().message, kExitBadInput);
      return std::nullopt;
    }
    auto written = write_text_file(save_scene, edited.value() + "\n");
    if (!written) {
      report_error(written.error().message, kExitFailure);
      return std::nullopt;
    }
  }
  return source;
}

std::optional<Scene> SceneFlags::parse(const SceneSource& source,
                                       const std::vector<SceneEdit>& extra,
                                       Warnings warnings) const {
  auto edits = parse_edits(sets);
  if (!edits) return std::nullopt;
  edits->insert(edits->end(), extra.begin(), extra.end());
  auto parsed = parse_scene_source(source, *edits, scene_limits());
  if (!parsed) {
    report_error(parsed.error().message, kExitBadInput);
    return std::nullopt;
  }
  Scene scene = std::move(parsed).value();
  if (warnings == Warnings::print)
    for (const std::string& w : scene.warnings) report_warning(w);

  // The choices were checked by CLI11, so the parses below cannot fail.
  LightingRules over;
  if (!profile.empty()) over.profile = *parse_profile(profile);
  if (!specular.empty()) over.specular = parse_specular(specular);
  if (!fresnel.empty()) over.fresnel = parse_fresnel(fresnel);
  if (!viewer.empty()) over.viewer = parse_viewer(viewer);
  if (two_sided) over.sides = Sides::two;
  scene.lighting = overlay(scene.lighting, over, !profile.empty());
  return scene;
}

std::optional<Scene> SceneFlags::load() const {
  ModelSceneOptions defaults;
  auto source = open({defaults.width, defaults.height}, MeshLimits{});
  if (!source) return std::nullopt;
  return parse(*source);
}

std::string describe(const SceneSource& source, const std::string& view) {
  switch (source.kind) {
    case SceneSource::Kind::builtin: return "<built-in>";
    case SceneSource::Kind::file: return source.file.string();
    case SceneSource::Kind::model: {
      std::string files = source.file.string();
      for (const std::filesystem::path& more : source.more_models) files += ", " + more.string();
      return files +
             (source.more_models.empty() ? " (a model; the scene made for it, "
                                         : " (models; the scene made for them, ") +
             (view.empty() ? "three-quarter" : view) + " view)";
    }
  }
  return source.name;
}

}  // namespace phong::cli
