// The scene for one model. It is built as scene-file text and read by the scene reader, like the
// built-in scene, so what --save-scene writes is exactly what is rendered.
#include "phong/frontend/model_scene.hpp"
#include "phong/math/numbers.hpp"
#include "phong/scene/world.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <numbers>

namespace phong {

namespace {

using Json = nlohmann::ordered_json;

// Each number as the shortest text that reads back as the float (0.1, not 0.10000000149011612).
Json to_json(const Vec3& v) {
  return Json::array({tidy_number(v.x), tidy_number(v.y), tidy_number(v.z)});
}
Json to_json(const Color& c) {
  return Json::array({tidy_number(c.r), tidy_number(c.g), tidy_number(c.b)});
}

Vec3 from_degrees(float azimuth_deg, float elevation_deg) {
  float a = azimuth_deg * std::numbers::pi_v<float> / 180,
        e = elevation_deg * std::numbers::pi_v<float> / 180;
  return {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
}

struct ViewDirection {
  Vec3 toward_eye;  // unit, from the target to the eye
  Vec3 up;
};

ViewDirection direction_of(ViewPreset view) {
  switch (view) {
    case ViewPreset::three_quarter: return {from_degrees(35, 25), {0, 1, 0}};
    case ViewPreset::front: return {{0, 0, 1}, {0, 1, 0}};
    case ViewPreset::back: return {{0, 0, -1}, {0, 1, 0}};
    case ViewPreset::left: return {{-1, 0, 0}, {0, 1, 0}};
    case ViewPreset::right: return {{1, 0, 0}, {0, 1, 0}};
    case ViewPreset::top: return {{0, 1, 0}, {0, 0, -1}};
    case ViewPreset::bottom: return {{0, -1, 0}, {0, 0, 1}};
    case ViewPreset::iso: return {normalize_or_zero(Vec3{1, 1, 1}), {0, 1, 0}};
  }
  return {{0, 0, 1}, {0, 1, 0}};
}

// A flat model (a sign, a single triangle) seen from a generic view can be nearly edge-on. If
// every vertex lies within 1% of the diagonal of the plane of the largest triangle, the view is
// turned towards that plane's normal until it is at most 60 degrees from it (half the area
// face-on would show); a view already that close, and every other model, keep the view.
Vec3 facing_flat_model(const TriangleMesh& mesh, Vec3 toward_eye) {
  Vec3 normal{};
  float largest = 0;
  for (const auto& t : mesh.triangles) {
    Vec3 c = cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                   mesh.positions[t[2]] - mesh.positions[t[0]]);
    if (length(c) > largest) largest = length(c), normal = c / length(c);
  }
  if (!(largest > 0)) return toward_eye;
  Bounds bounds = bounds_of(mesh);
  float tolerance = 0.01f * length(bounds.max - bounds.min);
  const Vec3& origin = mesh.positions[mesh.triangles.front()[0]];
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t)
      if (std::abs(dot(mesh.positions[v] - origin, normal)) > tolerance) return toward_eye;
  if (dot(normal, toward_eye) < 0) normal = -normal;
  constexpr float kCos60 = 0.5f, kSin60 = 0.8660254f;
  if (dot(normal, toward_eye) >= kCos60) return toward_eye;
  Vec3 in_plane = normalize_or_zero(toward_eye - dot(toward_eye, normal) * normal);
  return normalize_or_zero(kCos60 * normal + kSin60 * in_plane);
}

// Share of the half-width and half-height the model may fill: a margin all round.
constexpr float kFill = 0.85f;

struct RigLight {
  const char* name;  // what --set calls it: /lights/key/diffuse
  Vec3 from_camera;  // where the light comes from: x right, y up, z towards the viewer
  Color diffuse, specular;
};

// Key light from the upper left in front, a cool fill from the right, a rim light from behind
// above; all directional, so the rig does not depend on the model's size.
constexpr RigLight kRig[] = {
    {"key", {-0.6f, 0.8f, 0.7f}, {0.85f, 0.82f, 0.78f}, {0.8f, 0.8f, 0.8f}},
    {"fill", {0.9f, 0.15f, 0.5f}, {0.22f, 0.25f, 0.3f}, {0.05f, 0.05f, 0.05f}},
    {"rim", {0.2f, 0.7f, -1.0f}, {0.35f, 0.35f, 0.38f}, {0.4f, 0.4f, 0.4f}},
};

std::string mesh_path_text(const std::filesystem::path& model,
                           const std::filesystem::path& scene_dir) {
  std::error_code ec;
  std::filesystem::path absolute =
      std::filesystem::weakly_canonical(std::filesystem::absolute(model, ec), ec);
  if (ec) absolute = model;
  if (scene_dir.empty()) return absolute.string();
  std::filesystem::path dir =
      std::filesystem::weakly_canonical(std::filesystem::absolute(scene_dir, ec), ec);
  if (ec) return absolute.string();
  std::filesystem::path relative = absolute.lexically_relative(dir);
  return relative.empty() ? absolute.string() : relative.generic_string();
}

}  // namespace

std::optional<ViewPreset> parse_view_preset(std::string_view name) {
  if (name == "three-quarter") return ViewPreset::three_quarter;
  if (name == "front") return ViewPreset::front;
  if (name == "back") return ViewPreset::back;
  if (name == "left") return ViewPreset::left;
  if (name == "right") return ViewPreset::right;
  if (name == "top") return ViewPreset::top;
  if (name == "bottom") return ViewPreset::bottom;
  if (name == "iso") return ViewPreset::iso;
  return std::nullopt;
}

const char* name_of(ViewPreset view) {
  switch (view) {
    case ViewPreset::three_quarter: return "three-quarter";
    case ViewPreset::front: return "front";
    case ViewPreset::back: return "back";
    case ViewPreset::left: return "left";
    case ViewPreset::right: return "right";
    case ViewPreset::top: return "top";
    case ViewPreset::bottom: return "bottom";
    case ViewPreset::iso: return "iso";
  }
  return "?";
}

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

bool is_model_path(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".gltf" || ext == ".glb";
}

bool is_gltf_path(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

std::optional<ModelLayout> parse_model_layout(std::string_view name) {
  if (name == "as-is") return ModelLayout::as_is;
  if (name == "grid") return ModelLayout::grid;
  return std::nullopt;
}

std::optional<UpAxis> parse_up_axis(std::string_view name) {
  if (name.empty() || name.size() > 2) return std::nullopt;
  const bool minus = name.size() == 2 && name[0] == '-';
  if (name.size() == 2 && name[0] != '-' && name[0] != '+') return std::nullopt;
  switch (name.back()) {
    case 'x':
    case 'X': return minus ? UpAxis::minus_x : UpAxis::plus_x;
    case 'y':
    case 'Y': return minus ? UpAxis::minus_y : UpAxis::plus_y;
    case 'z':
    case 'Z': return minus ? UpAxis::minus_z : UpAxis::plus_z;
    default: return std::nullopt;
  }
}

Vec3 rotation_to_y_up(UpAxis up) {
  // About x by -90 degrees takes +Z to +Y, by 90 -Z; about z by 90 takes +X to +Y.
  switch (up) {
    case UpAxis::plus_y: return {0, 0, 0};
    case UpAxis::minus_y: return {180, 0, 0};
    case UpAxis::plus_z: return {-90, 0, 0};
    case UpAxis::minus_z: return {90, 0, 0};
    case UpAxis::plus_x: return {0, 0, 90};
    case UpAxis::minus_x: return {0, 0, -90};
  }
  return {};
}

std::optional<std::string> find_view_orbit_problem(const ViewOrbit& orbit) {
  if (!std::isfinite(orbit.azimuth_deg))
    return "azimuth: " + format_number(orbit.azimuth_deg) + " is not a finite angle";
  if (!std::isfinite(orbit.elevation_deg))
    return "elevation: " + format_number(orbit.elevation_deg) + " is not a finite angle";
  if (!(orbit.zoom >= kMinZoom && orbit.zoom <= kMaxZoom))
    return "zoom: " + format_number(orbit.zoom) + " is not in [" + format_number(kMinZoom) + ", " +
           format_number(kMaxZoom) + "]";
  return std::nullopt;
}

namespace {

Bounds bounds_of_triangles(const TriangleMesh& mesh, std::uint32_t first, std::uint32_t last) {
  Bounds b;
  for (std::uint32_t t = first; t < last; ++t)
    for (std::uint32_t v : mesh.triangles[t]) b.add(mesh.positions[v]);
  return b;
}

// Moves the eye along back (right and up: the image's axes) from camera.target until every vertex
// of triangles [first, last) lies within kFill of the image's half-width and half-height (for
// camera.fov_y_deg), then zoom times closer (radius: half the diagonal of their bounds); near and
// far from those vertices.
void place_on_view_axis(Camera& camera, const TriangleMesh& mesh, std::uint32_t first,
                        std::uint32_t last, float radius, Vec3 back, Vec3 right, Vec3 up,
                        float aspect, float zoom) {
  float tan_y = std::tan(camera.fov_y_deg * std::numbers::pi_v<float> / 360) * kFill;
  float tan_x = tan_y * aspect;

  // A vertex at q = p - target is in view when |q.right| <= (distance - q.back) tan_x, and
  // likewise up: each vertex sets a least distance; the farthest of them frames them all.
  float distance = 0, nearest_ahead = -INFINITY, farthest_behind = INFINITY;
  for (std::uint32_t t = first; t < last; ++t)
    for (std::uint32_t v : mesh.triangles[t]) {
      Vec3 q = mesh.positions[v] - camera.target;
      float z = dot(q, back);
      distance = std::max(
          {distance, z + std::abs(dot(q, right)) / tan_x, z + std::abs(dot(q, up)) / tan_y});
      nearest_ahead = std::max(nearest_ahead, z);
      farthest_behind = std::min(farthest_behind, z);
    }
  distance = std::max(distance, nearest_ahead + 0.01f * radius) / zoom;

  camera.eye = camera.target + distance * back;
  float closest = distance - nearest_ahead, farthest = distance - farthest_behind;
  camera.near = std::max(0.5f * closest, 1e-4f * farthest);
  camera.far = 1.5f * farthest;
}

}  // namespace

Camera frame_camera(const TriangleMesh& mesh, ViewPreset view, float aspect, float fov_y_deg,
                    const ViewOrbit& orbit) {
  assert(!find_view_orbit_problem(orbit));
  Bounds bounds = bounds_of(mesh);
  Vec3 centre = 0.5f * (bounds.min + bounds.max);
  float radius = 0.5f * length(bounds.max - bounds.min);
  ViewDirection d = direction_of(view);
  if (view == ViewPreset::three_quarter || view == ViewPreset::iso)
    d.toward_eye = facing_flat_model(mesh, d.toward_eye);
  Vec3 back = d.toward_eye;
  Vec3 right = normalize_or_zero(cross(-back, d.up));
  Vec3 up = cross(right, -back);
  if (orbit.azimuth_deg != 0 || orbit.elevation_deg != 0) {
    // Turned in double, each angle's frame rotated as a whole (back, right and up stay one
    // orthonormal frame); the elevation turn is about the azimuth-turned right axis.
    const double a = double(orbit.azimuth_deg) * std::numbers::pi / 180,
                 e = double(orbit.elevation_deg) * std::numbers::pi / 180;
    auto turn = [](Vec3 v, Vec3 toward, double angle) {
      return Vec3{float(std::cos(angle) * v.x + std::sin(angle) * toward.x),
                  float(std::cos(angle) * v.y + std::sin(angle) * toward.y),
                  float(std::cos(angle) * v.z + std::sin(angle) * toward.z)};
    };
    const Vec3 turned_back = turn(back, right, a);
    back = normalize_or_zero(turn(turned_back, up, e));
    up = normalize_or_zero(turn(up, -turned_back, e));
    right = normalize_or_zero(cross(-back, up));
    d.up = up;
  }
  Camera camera;
  camera.target = centre;
  camera.up = d.up;
  camera.fov_y_deg = fov_y_deg;
  place_on_view_axis(camera, mesh, 0, std::uint32_t(mesh.triangle_count()), radius, back, right, up,
                     aspect, orbit.zoom);
  return camera;
}

Camera fit_camera(const Camera& camera, const TriangleMesh& world, std::uint32_t first,
                  std::uint32_t last, float aspect, float zoom) {
  Bounds bounds = bounds_of_triangles(world, first, last);
  Vec3 back = normalize_or_zero(camera.eye - camera.target);
  Vec3 right = normalize_or_zero(cross(-back, camera.up));
  Vec3 up = cross(right, -back);
  Camera fitted = camera;
  fitted.target = 0.5f * (bounds.min + bounds.max);
  place_on_view_axis(fitted, world, first, last, 0.5f * length(bounds.max - bounds.min), back,
                     right, up, aspect, zoom);
  if (camera.projection == Projection::orthographic) {
    // What the object spans across the view, 85% of the image's height (or width).
    float half_height = 0;
    for (std::uint32_t t = first; t < last; ++t)
      for (std::uint32_t v : world.triangles[t]) {
        Vec3 q = world.positions[v] - fitted.target;
        half_height =
            std::max({half_height, std::abs(dot(q, up)), std::abs(dot(q, right)) / aspect});
      }
    fitted.ortho_height = std::max(2 * half_height / kFill / zoom, 1e-6f);
  }
  // Near and far keep every object ahead of the eye in view, not only the fitted one.
  float closest = INFINITY, farthest = 0;
  for (const auto& triangle : world.triangles)
    for (std::uint32_t v : triangle) {
      float depth = dot(fitted.eye - world.positions[v], back);
      if (depth > 0) closest = std::min(closest, depth), farthest = std::max(farthest, depth);
    }
  if (farthest > 0) {
    fitted.near = std::max(0.5f * closest, 1e-4f * farthest);
    fitted.far = 1.5f * farthest;
  }
  return fitted;
}

namespace {

Json light_json(const Light& l) {
  Json j = {{"type", name_of(l.type)},
            {"diffuse", to_json(l.diffuse)},
            {"specular", to_json(l.specular)}};
  if (!(l.ambient == Color{0, 0, 0})) j["ambient"] = to_json(l.ambient);
  if (l.type != LightType::directional) {
    j["position"] = to_json(l.position);
    j["attenuation"] = {{"constant", tidy_number(l.attenuation.constant)},
                        {"linear", tidy_number(l.attenuation.linear)},
                        {"quadratic", tidy_number(l.attenuation.quadratic)}};
    if (l.attenuation.range > 0) j["attenuation"]["range"] = tidy_number(l.attenuation.range);
  }
  if (l.type != LightType::point) j["direction"] = to_json(l.direction);
  if (l.type == LightType::spot) {
    auto degrees = [](float cosine) { return tidy_number(float(degrees_of_cos(cosine))); };
    j["cutoff_deg"] = degrees(l.cos_cutoff);
    if (l.spot_falloff == SpotFalloff::blend)
      j["inner_cutoff_deg"] = degrees(l.cos_inner);
    else
      j["exponent"] = tidy_number(l.spot_exponent);
  }
  return j;
}

// The file camera options choose, if any: by name, else by index, else the first.
Result<const ModelCamera*> chosen_camera(std::span<const ModelCamera> cameras,
                                         const std::filesystem::path& model,
                                         const ModelSceneOptions& options) {
  if (options.camera_source == ModelCameraSource::framed) return nullptr;
  if (options.camera.empty()) return cameras.empty() ? nullptr : &cameras[0];
  for (const ModelCamera& c : cameras)
    if (c.name == options.camera) return &c;
  std::size_t index = 0;
  auto [end, ec] =
      std::from_chars(options.camera.data(), options.camera.data() + options.camera.size(), index);
  if (ec == std::errc() && end == options.camera.data() + options.camera.size() &&
      index < cameras.size())
    return &cameras[index];
  std::string names;
  for (const ModelCamera& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
  return Error{model.string() + ": has no camera \"" + options.camera + "\" (" +
               (cameras.empty() ? std::string("it has none") : "it has " + names) + ")"};
}

// The file's camera as a scene camera: its eye, its -z as the view direction, its +y up; an
// infinite far plane ends past the model's bounds.
Camera camera_from_file(const ModelCamera& c, const TriangleMesh& mesh) {
  const Mat4& m = c.world_from_camera;
  Vec4 eye = transform_point(m, {0, 0, 0});
  Vec4 forward = m * Vec4{0, 0, -1, 0}, up = m * Vec4{0, 1, 0, 0};
  Camera camera;
  camera.eye = {eye.x, eye.y, eye.z};
  const Vec3 ahead = normalize_or_zero(Vec3{forward.x, forward.y, forward.z});
  camera.up = normalize_or_zero(Vec3{up.x, up.y, up.z});
  Bounds bounds = bounds_of(mesh);
  const Vec3 centre = 0.5f * (bounds.min + bounds.max);
  const float radius = 0.5f * length(bounds.max - bounds.min);
  camera.target = camera.eye + std::max(dot(centre - camera.eye, ahead), radius) * ahead;
  camera.fov_y_deg = c.fov_y_deg;
  camera.projection = c.projection;
  // The image's aspect ratio decides the width, as it does for a perspective camera's
  // aspectRatio: ymag is kept, xmag follows.
  camera.ortho_height = 2 * c.half_height;
  camera.near = c.near;
  camera.far = c.far.value_or(std::max(2 * (length(centre - camera.eye) + radius), 2 * c.near));
  return camera;
}

}  // namespace

namespace {

// Where --layout grid moves each model (already turned up, its positions in order in turned):
// cells in rows along +x, rows one behind the other along -z, as near square as they come; each
// cell as wide and deep as the largest model's footprint and a quarter more, the model centred
// in it and standing on y = 0, the grid centred on the origin.
std::vector<Vec3> grid_moves(std::span<const ModelInScene> models, const TriangleMesh& turned) {
  std::vector<Bounds> bounds(models.size());
  std::size_t first = 0;
  float cell = 0;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const std::size_t count = models[i].mesh->positions.size();
    for (std::size_t v = first; v < first + count; ++v) bounds[i].add(turned.positions[v]);
    first += count;
    const Vec3 size = bounds[i].max - bounds[i].min;
    cell = std::max({cell, size.x, size.z});
  }
  cell *= 1.25f;
  const int columns = int(std::ceil(std::sqrt(double(models.size()))));
  const int rows = int((models.size() + std::size_t(columns) - 1) / std::size_t(columns));
  std::vector<Vec3> moves;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const int column = int(i) % columns, row = int(i) / columns;
    const Vec3 place{(float(column) - 0.5f * float(columns - 1)) * cell, 0,
                     (0.5f * float(rows - 1) - float(row)) * cell};
    const Bounds& b = bounds[i];
    moves.push_back(place - Vec3{0.5f * (b.min.x + b.max.x), b.min.y, 0.5f * (b.min.z + b.max.z)});
  }
  return moves;
}

}  // namespace

Result<std::string> scene_text_for_mesh(const TriangleMesh& mesh,
                                        const std::filesystem::path& model,
                                        const ModelSceneOptions& options,
                                        const ModelPlacements& placed) {
  const ModelInScene one[] = {{&mesh, model, placed}};
  return scene_text_for_meshes(one, options);
}

Result<std::string> scene_text_for_meshes(std::span<const ModelInScene> models,
                                          const ModelSceneOptions& options) {
  for (const ModelInScene& m : models) {
    if (m.mesh->triangle_count() == 0)
      return Error{m.path.string() + ": has no triangles, so there is nothing to render"};
    Bounds bounds = bounds_of(*m.mesh);
    float extent = length(bounds.max - bounds.min);
    if (!(extent > 0) || !std::isfinite(extent))
      return Error{m.path.string() + ": its triangles span no space (all vertices at one point)"};
  }
  if (models.empty()) return Error{"no model to make a scene for"};
  const bool several = models.size() > 1;

  float aspect = float(options.width) / float(options.height);
  // Framed as they will be drawn: turned by the objects' transform, as the world turns them;
  // several models together, each at its own coordinates.
  Transform turn;
  turn.rotate_deg = rotation_to_y_up(options.up);
  const bool turned = options.up != UpAxis::plus_y;
  TriangleMesh together;
  if (turned || several) {
    for (const ModelInScene& m : models) {
      const std::uint32_t base = std::uint32_t(together.positions.size());
      together.positions.insert(together.positions.end(), m.mesh->positions.begin(),
                                m.mesh->positions.end());
      for (const auto& t : m.mesh->triangles)
        together.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    if (turned) transform_mesh(together, world_from_object(turn));
  }
  // --layout grid: each model moved (after its turn) to a cell of its own.
  const std::vector<Vec3> moves = several && options.layout == ModelLayout::grid
                                      ? grid_moves(models, together)
                                      : std::vector<Vec3>(models.size());
  if (several && options.layout == ModelLayout::grid) {
    std::size_t first = 0;
    for (std::size_t i = 0; i < models.size(); ++i) {
      const std::size_t count = models[i].mesh->positions.size();
      for (std::size_t v = first; v < first + count; ++v) together.positions[v] += moves[i];
      first += count;
    }
  }
  const TriangleMesh& framed = turned || several ? together : *models[0].mesh;
  // The file's cameras look at one model: several are framed.
  Result<const ModelCamera*> file_camera = nullptr;
  if (!several) file_camera = chosen_camera(models[0].placed.cameras, models[0].path, options);
  if (!file_camera) return file_camera.error();
  Camera camera = file_camera.value()
                      ? camera_from_file(*file_camera.value(), *models[0].mesh)
                      : frame_camera(framed, options.view, aspect, 30, options.orbit);
  if (!file_camera.value() && options.projection == Projection::orthographic) {
    camera.projection = Projection::orthographic;
    camera.ortho_height = 2 * length(camera.target - camera.eye) *
                          std::tan(camera.fov_y_deg * std::numbers::pi_v<float> / 360);
  }
  Vec3 back = normalize_or_zero(camera.eye - camera.target);
  Vec3 right = normalize_or_zero(cross(-back, camera.up));
  Vec3 up = cross(right, -back);

  // glTF's factors and decoded textures are linear light, shown sRGB-encoded by the glTF
  // viewers (Khronos' sample viewer, three.js, f3d); other models, and glTF ones drawn with
  // others, keep the linear default. The background is the light that shows as the same grey
  // either way.
  const bool srgb = std::all_of(models.begin(), models.end(),
                                [](const ModelInScene& m) { return is_gltf_path(m.path); });
  const Color background{0.09f, 0.095f, 0.11f};
  const Color shown =
      srgb ? Color{srgb_decode(background.r), srgb_decode(background.g), srgb_decode(background.b)}
           : background;
  Json scene;
  scene["image"] = {{"width", options.width},
                    {"height", options.height},
                    {"background", to_json(shown)},
                    {"samples", 4}};
  if (srgb) scene["image"]["encoding"] = "srgb";
  scene["camera"] = {
      {"eye", to_json(camera.eye)},       {"target", to_json(camera.target)},
      {"up", to_json(camera.up)},         {"fov_y_deg", tidy_number(camera.fov_y_deg)},
      {"near", tidy_number(camera.near)}, {"far", tidy_number(camera.far)}};
  if (camera.projection == Projection::orthographic) {
    scene["camera"]["projection"] = "orthographic";
    scene["camera"]["ortho_height"] = tidy_number(camera.ortho_height);
    scene["camera"].erase("fov_y_deg");
  }
  scene["shading"] = "phong";
  scene["lighting"] = {{"profile", "notes"}, {"global_ambient", to_json(Color{0.1f, 0.1f, 0.1f})}};
  std::vector<const MeshMaterial*> all_materials;
  for (const ModelInScene& m : models)
    for (const MeshMaterial& material : m.mesh->materials) all_materials.push_back(&material);
  if (std::any_of(all_materials.begin(), all_materials.end(),
                  [](const MeshMaterial* m) { return m->sides == Sides::two; }))
    scene["lighting"]["two_sided"] = true;
  const bool any_own = !all_materials.empty();
  const bool all_own = std::all_of(models.begin(), models.end(), [](const ModelInScene& m) {
    return !m.mesh->materials.empty();
  });
  Json named = Json::object();
  if (any_own) {
    // The models' materials by name, as read: the world takes a scene material named as one
    // of a model's in its place, so --set /materials/NAME/... and --vary edit them. A name
    // given twice (in one file or by two models) is left out (an edit could not say which it
    // means).
    for (const MeshMaterial* m : all_materials) {
      const auto same = [&](const MeshMaterial* other) { return other->name == m->name; };
      if (std::count_if(all_materials.begin(), all_materials.end(), same) != 1) continue;
      if (m->material.shininess > 1e4f) continue;  // past the scene format's range: kept as read
      named[m->name] = {{"ambient", to_json(m->material.ambient)},
                        {"diffuse", to_json(m->material.diffuse)},
                        {"specular", to_json(m->material.specular)},
                        {"emissive", to_json(m->material.emissive)},
                        {"shininess", tidy_number(m->material.shininess)}};
      // Written whenever it is not the default: the scene's material takes the file's place,
      // its alpha included.
      if (m->alpha != SurfaceAlpha{}) {
        named[m->name]["alpha"] = tidy_number(m->alpha.alpha);
        named[m->name]["alpha_mode"] = name_of(m->alpha.mode);
        named[m->name]["alpha_cutoff"] = tidy_number(m->alpha.cutoff);
      }
    }
  }
  if (!all_own && !named.contains("model"))
    named["model"] = {{"ambient", to_json(Color{0.55f, 0.55f, 0.57f})},
                      {"diffuse", to_json(Color{0.7f, 0.7f, 0.72f})},
                      {"specular", to_json(Color{0.35f, 0.35f, 0.35f})},
                      {"shininess", 32}};
  if (!named.empty()) scene["materials"] = named;
  Json lights = Json::array();
  bool placed_lights = false;
  for (const ModelInScene& m : models)
    for (const ModelLight& l : m.placed.lights) {
      Json light = light_json(l.light);
      light["name"] = l.name;  // the file's, or "light N": --set /lights/NAME/... reaches it
      lights.push_back(std::move(light));
      placed_lights = true;
    }
  for (const RigLight& l :
       placed_lights ? std::span<const RigLight>() : std::span<const RigLight>(kRig)) {
    Vec3 from =
        normalize_or_zero(l.from_camera.x * right + l.from_camera.y * up + l.from_camera.z * back);
    lights.push_back({{"name", l.name},
                      {"type", "directional"},
                      {"direction", to_json(-from)},
                      {"diffuse", to_json(l.diffuse)},
                      {"specular", to_json(l.specular)}});
  }
  scene["lights"] = lights;
  Json objects = Json::array();
  for (const ModelInScene& m : models) {
    Json object = {{"mesh", mesh_path_text(m.path, options.scene_dir)}};
    if (m.mesh->materials.empty()) object["material"] = "model";
    if (turned) object["transform"] = {{"rotate_deg", to_json(turn.rotate_deg)}};
    const Vec3 move = moves[std::size_t(&m - models.data())];
    if (!(move == Vec3{})) object["transform"]["translate"] = to_json(move);
    objects.push_back(object);
  }
  scene["objects"] = objects;
  return scene.dump(2) + "\n";
}

Result<std::string> scene_text_for_model(const std::filesystem::path& model,
                                         const ModelSceneOptions& options,
                                         const MeshLimits& limits) {
  if (!is_model_path(model))
    return Error{model.string() + ": not a model phong reads (it reads " + kModelExtensions + ")"};
  auto loaded = load_mesh(model, limits);
  if (!loaded) return loaded.error();
  const LoadedMesh& m = loaded.value();
  return scene_text_for_mesh(m.mesh, model, options, {m.cameras, m.lights});
}

namespace {

Result<Scene> parse_model_scene(Result<std::string> text, const std::filesystem::path& model,
                                const ModelSceneOptions& options) {
  if (!text) return text.error();
  return parse_scene(text.value(), "<scene for " + model.filename().string() + ">",
                     options.scene_dir);
}

}  // namespace

Result<Scene> scene_for_model(const std::filesystem::path& model, ViewPreset view,
                              const MeshLimits& limits) {
  ModelSceneOptions options;
  options.view = view;
  return scene_for_model(model, options, limits);
}

Result<Scene> scene_for_model(const std::filesystem::path& model, const ModelSceneOptions& options,
                              const MeshLimits& limits) {
  return parse_model_scene(scene_text_for_model(model, options, limits), model, options);
}

Result<Scene> scene_for_mesh(const TriangleMesh& mesh, const std::filesystem::path& model,
                             const ModelSceneOptions& options) {
  return parse_model_scene(scene_text_for_mesh(mesh, model, options), model, options);
}

}  // namespace phong
