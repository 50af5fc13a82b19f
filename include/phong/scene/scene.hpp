// A scene as described by a scene file (docs/scene-format.md): image, camera, shading mode,
// lighting rules, named materials, lights and objects. World space, right-handed, y up by
// convention of the default camera; angles in degrees here at the boundary.
#pragma once

#include "phong/lighting/light.hpp"
#include "phong/math/mat.hpp"
#include "phong/math/vec.hpp"
#include "phong/mesh/mesh.hpp"
#include "phong/result.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace phong {

struct TriangleMesh;

struct ImageSettings {
  int width = 1280, height = 720;
  Color background{0.05f, 0.05f, 0.08f};
  // "background": "transparent": no background; the image has an alpha channel (RGBA PNG, EXR
  // with A) and `background` is not used.
  bool transparent_background = false;
  int samples = 1;  // supersamples per pixel
  // How 8- and 16-bit files hold the colour (docs/cli.md, --encoding): linear for scene files, as
  // OpenGL's framebuffer; srgb in the scene made for a glTF model, as glTF viewers show it.
  ColorEncoding encoding = ColorEncoding::linear;
};

// glTF's cameras map onto it: perspective yfov (radians) is fov_y_deg, orthographic 2 ymag is
// ortho_height (the width follows the image's aspect ratio, as a perspective one's does), znear
// and zfar are near and far.
struct Camera {
  Vec3 eye{0, 1.5f, 4};
  Vec3 target{0, 0.5f, 0};
  Vec3 up{0, 1, 0};
  float fov_y_deg = 40;          // perspective: the vertical field of view
  float near = 0.1f, far = 100;  // distances along the view axis; perspective needs near > 0
  Projection projection = Projection::perspective;
  float ortho_height = 2;  // orthographic: the world units the image spans vertically
};

enum class CullFaces { none, back, front };

// The lighting section: a profile, and any rule the file sets explicitly on top of it.
struct LightingRules {
  Profile profile = Profile::notes;
  std::optional<SpecularModel> specular;
  std::optional<Fresnel> fresnel;
  std::optional<SpotOnAmbient> spot_on_ambient;
  std::optional<ConeEdge> cone_edge;
  std::optional<ViewerModel> viewer;
  std::optional<Sides> sides;
  std::optional<ColorClamp> clamp;
  std::optional<FlatSource> flat;
  std::optional<Color> global_ambient;
  std::optional<TextureRule> texturing;
  std::optional<SpecularColor> specular_color;
};

// The profile's options with every explicit rule applied over them.
LightingOptions resolve(const LightingRules& rules);
// rules over base: what `over` sets explicitly wins; its profile wins if `profile_set`.
LightingRules overlay(LightingRules base, const LightingRules& over, bool profile_set);

struct Transform {
  Vec3 translate{};
  Vec3 rotate_deg{};  // applied x, then y, then z
  Vec3 scale{1, 1, 1};
};

enum class PrimitiveKind { plane, cube, sphere, torus, teapot };

struct PrimitiveSpec {
  PrimitiveKind kind = PrimitiveKind::sphere;
  float size = 1;              // plane: side length; cube: edge length; teapot: height
  float radius = 1;            // sphere, torus (major radius)
  float minor_radius = 0.25f;  // torus
  int segments = 32;           // tessellation around; rings follow from it
};

struct MeshFileSpec {
  std::filesystem::path path;  // resolved against the scene file's folder
};

// A mesh handed over in memory, in object space (the Python module's numpy arrays). Scene files
// cannot name one; build_world checks it as a loader checks a file.
struct MeshDataSpec {
  std::shared_ptr<const TriangleMesh> mesh;
  std::string label;  // what messages and the pixel probe call it, e.g. "arrays"
};

struct ObjectSpec {
  std::variant<MeshFileSpec, PrimitiveSpec, MeshDataSpec> source;
  std::optional<std::string> material;  // overrides the file's own materials
  Transform transform;
  float crease_angle_deg = 60;  // for generated normals: sharper edges stay sharp
  std::string pointer;          // e.g. "/objects/2", for messages
};

struct NamedMaterial {
  std::string name;
  Material material;
  // "diffuse_map", "ambient_map", "specular_map", "emissive_map": image and sampling
  PerMapSlot<std::optional<TextureMapRef>> maps{};
  std::optional<TextureMapRef> normal_map = std::nullopt;  // "normal_map", with "strength"
  SurfaceAlpha alpha{};                                    // "alpha", "alpha_mode", "alpha_cutoff"
  std::optional<TextureMapRef> alpha_map = std::nullopt;   // "alpha_map"
  // "shininess_map", "occlusion_map" (with "strength"); a scene has no metallic-roughness map
  PerPixelMap<std::optional<TextureMapRef>> pixel_maps{};
};

struct Scene {
  std::filesystem::path file;  // empty for a built-in scene
  ImageSettings image;
  Camera camera;
  ShadingMode shading = ShadingMode::phong;
  CullFaces cull = CullFaces::none;
  LightingRules lighting;
  std::vector<NamedMaterial> materials;  // in file order
  std::vector<Light> lights;
  std::vector<std::string> light_names;  // each light's "name", "" for one without
  std::vector<ObjectSpec> objects;
  std::vector<std::string> warnings;  // unknown keys and ignored fields, with their places

  const NamedMaterial* find_material(std::string_view name) const;
};

// Limits that keep a hostile file from eating the machine; the command line can raise them.
struct SceneLimits {
  // 12 bytes a pixel an image; with all six term images 8192^2 pixels take 5.6 GB.
  std::int64_t max_pixels = 8192LL * 8192LL;
  int max_samples = 64;
  int max_lights = 64;
  int max_segments = 4096;
  // What raises max_pixels, named in its message; empty where nothing does (the browser page,
  // the OpenGL reference).
  std::string_view max_pixels_option = "--max-pixels";
};

// The one message of an image over limits.max_pixels, the scene file's and the overrides':
// "100000x100000 is more than the limit of 67108864 pixels (raise it with --max-pixels)".
std::optional<std::string> find_pixel_limit_problem(int width, int height,
                                                    const SceneLimits& limits);

// The format's defaults (docs/scene-format.md) as one JSON object, from the values the reader
// falls back on: "image", "camera", "shading", "cull", "lighting" (its profile: the rules are
// the profile's), "material", "lights" (per type, a light of that type with exactly the keys that
// apply to it) and "object" (a primitive's size, radius, minor_radius, segments and the
// crease_angle_deg). For the browser page, which asks for a default rather than restating it.
std::string scene_defaults_json();

Result<Scene> load_scene(const std::filesystem::path& file, const SceneLimits& limits = {});
// `name` is what messages call the text (a file name, or "<built-in>").
Result<Scene> parse_scene(std::string_view text, const std::string& name,
                          const std::filesystem::path& base_dir, const SceneLimits& limits = {});

// Names as they are written in scene files and on the command line.
std::optional<Profile> parse_profile(std::string_view);
std::optional<ShadingMode> parse_shading(std::string_view);
std::optional<Projection> parse_projection(std::string_view);  // "perspective", "orthographic"
std::optional<SpecularModel> parse_specular(std::string_view);
std::optional<Fresnel> parse_fresnel(std::string_view);
std::optional<ViewerModel> parse_viewer(std::string_view);
std::optional<LightType> parse_light_type(std::string_view);
std::optional<PrimitiveKind> parse_primitive(std::string_view);
std::optional<CullFaces> parse_cull(std::string_view);
std::optional<FlatSource> parse_flat_source(std::string_view);
std::optional<TextureRule> parse_texture_rule(std::string_view);
std::optional<TextureWrap> parse_texture_wrap(std::string_view);
std::optional<TextureFilter> parse_texture_filter(std::string_view);
std::optional<ColorEncoding> parse_color_encoding(std::string_view);  // "linear", "srgb"
std::optional<AlphaMode> parse_alpha_mode(std::string_view);          // "opaque", "mask", "blend"
const char* name_of(Profile);
const char* name_of(ShadingMode);
const char* name_of(SpecularModel);
const char* name_of(Fresnel);
const char* name_of(ViewerModel);
const char* name_of(Projection);
const char* name_of(LightType);
const char* name_of(PrimitiveKind);
const char* name_of(CullFaces);
const char* name_of(TextureRule);
const char* name_of(TextureWrap);
const char* name_of(TextureFilter);
const char* name_of(ColorEncoding);
const char* name_of(AlphaMode);
// Every shading's name, in order: "flat, gouraud, phong" (for messages and help texts).
std::string shading_names();

}  // namespace phong
