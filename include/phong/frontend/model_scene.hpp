// A scene made for one model file, as `phong render MODEL.obj` and the browser page use it: the
// camera framed on the model's bounds from a named view, a fixed three-light rig placed relative
// to that view, and the model's own (MTL) materials or the default "model" material.
// World space, y up; the views look at the model from outside its bounds (docs/cli.md).
#pragma once

#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace phong {

// front looks along -z (the eye on +z), right along -x, top down -y; three_quarter is 35 degrees
// to the right of front and 25 degrees above; iso looks along -(1, 1, 1).
enum class ViewPreset { three_quarter, front, back, left, right, top, bottom, iso };

std::optional<ViewPreset> parse_view_preset(std::string_view name);  // "front", "3/4" is not one
const char* name_of(ViewPreset view);
inline constexpr const char* kViewPresetNames =
    "three-quarter, front, back, left, right, top, bottom, iso";

// Which of the model's axes points up (f3d's --up): many CAD and 3D-printing files (STL above
// all) are Z-up, where phong, OpenGL and glTF are Y-up. The made scene rotates the model so that
// axis is +Y: rotate_deg of the object's transform, which --save-scene writes.
enum class UpAxis { plus_y, minus_y, plus_z, minus_z, plus_x, minus_x };
std::optional<UpAxis> parse_up_axis(std::string_view name);  // "+Y", "-z", "Z" (= +Z), ...
inline constexpr const char* kUpAxisNames = "+X, -X, +Y, -Y, +Z, -Z";
// The rotation (degrees about x, y, z, as Transform::rotate_deg) that takes `up` to +Y.
Vec3 rotation_to_y_up(UpAxis up);

// .obj, .ply, .stl, .gltf or .glb, in any letter case: what load_mesh reads.
bool is_model_path(const std::filesystem::path& path);
// .gltf or .glb, in any letter case.
bool is_gltf_path(const std::filesystem::path& path);
inline constexpr const char* kModelExtensions = ".obj, .ply, .stl, .gltf, .glb";

// Where the made scene's camera comes from when the model file places cameras (glTF): the
// file's (the first, or the one `camera` names), or framed from `view` as for any model.
enum class ModelCameraSource { file_if_any, framed };

// The view turned and moved in (f3d's camera azimuth, elevation and zoom): azimuth_deg turns
// the eye about the view's up axis through the model's centre, right-handed (from the front, 35
// is the three-quarter view's turn to the right), then elevation_deg turns it towards that up
// axis (and the up axis with it, so every angle is a view); the model is framed from there, and
// the distance then divided by zoom (2: twice as close).
struct ViewOrbit {
  float azimuth_deg = 0, elevation_deg = 0;
  float zoom = 1;
};
inline constexpr float kMinZoom = 0.01f, kMaxZoom = 100;
// Why the orbit cannot frame a view ("zoom: 0 is not in [0.01, 100]"), naming the field; nothing
// when it can.
std::optional<std::string> find_view_orbit_problem(const ViewOrbit& orbit);

// Where several models go (--layout): each at its own coordinates, or side by side on a grid
// (rows along +x, one behind the other along -z, each model centred in its cell and standing on
// y = 0), sizes kept.
enum class ModelLayout { as_is, grid };
std::optional<ModelLayout> parse_model_layout(std::string_view name);  // "as-is", "grid"

struct ModelSceneOptions {
  ViewPreset view = ViewPreset::three_quarter;
  ModelCameraSource camera_source = ModelCameraSource::file_if_any;
  std::string camera;  // a file camera's name or index (--camera); empty: the first
  UpAxis up = UpAxis::plus_y;
  ViewOrbit orbit = {};
  ModelLayout layout = ModelLayout::as_is;  // for several models
  // The framed camera's projection (--ortho): an orthographic one spans, vertically, what the
  // perspective one framed from the same view spans at the model's centre.
  Projection projection = Projection::perspective;
  int width = 1024, height = 768;  // the framing depends on the aspect ratio
  // The mesh path is written relative to this folder (where the scene file will be saved);
  // empty: written absolute.
  std::filesystem::path scene_dir;
};

// The camera that shows every vertex of mesh from view (turned by orbit): aimed at the centre of
// its bounds, far enough back that the model fills at most 85% of the image's half-width and
// half-height, then orbit.zoom times closer. The orbit must have no problem.
Camera frame_camera(const TriangleMesh& mesh, ViewPreset view, float aspect, float fov_y_deg = 30,
                    const ViewOrbit& orbit = {});

// camera fitted to triangles [first, last) of world (one object's, or all): its view direction,
// up and lens kept, aimed at the centre of their bounds and moved along its view axis until they
// fill at most 85% of the image's half-width and half-height (frame_camera's rule), then zoom
// times closer; an orthographic camera's ortho_height spans them likewise. Near and far keep
// every triangle of world ahead of the eye in view. The range must hold a triangle.
Camera fit_camera(const Camera& camera, const TriangleMesh& world, std::uint32_t first,
                  std::uint32_t last, float aspect, float zoom = 1);

// What a model file places besides its mesh (glTF's cameras and lights, and its materials'
// sides): with lights, the made scene has them instead of the rig; a double-sided material
// makes the lighting two-sided.
struct ModelPlacements {
  std::span<const ModelCamera> cameras;
  std::span<const ModelLight> lights;
};

// The scene as scene-file text (docs/scene-format.md): what --save-scene writes and what the
// other functions parse. An empty mesh, or one with no extent, is an Error naming the file.
Result<std::string> scene_text_for_mesh(const TriangleMesh& mesh,
                                        const std::filesystem::path& model,
                                        const ModelSceneOptions& options = {},
                                        const ModelPlacements& placed = {});
// Several models in one scene, each an object placed by options.layout (turned by options.up),
// framed together from options.view; their materials listed by name (a name two of them give
// is left out, each keeping its own), the default "model" material for those without any, and
// the lights the models place (glTF), else the rig. The files' cameras are not looked through.
// One model gives scene_text_for_mesh's text.
struct ModelInScene {
  const TriangleMesh* mesh = nullptr;
  std::filesystem::path path;
  ModelPlacements placed = {};
};
Result<std::string> scene_text_for_meshes(std::span<const ModelInScene> models,
                                          const ModelSceneOptions& options = {});
Result<std::string> scene_text_for_model(const std::filesystem::path& model,
                                         const ModelSceneOptions& options = {},
                                         const MeshLimits& limits = {});

Result<Scene> scene_for_model(const std::filesystem::path& model,
                              ViewPreset view = ViewPreset::three_quarter,
                              const MeshLimits& limits = {});
Result<Scene> scene_for_model(const std::filesystem::path& model, const ModelSceneOptions& options,
                              const MeshLimits& limits = {});
// Frames an already-loaded mesh (the browser has it in memory); model names it in the scene.
Result<Scene> scene_for_mesh(const TriangleMesh& mesh, const std::filesystem::path& model,
                             const ModelSceneOptions& options = {});

}  // namespace phong
