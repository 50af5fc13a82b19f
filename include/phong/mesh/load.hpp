// Loading model files: Wavefront OBJ (+ MTL), PLY (ascii and binary), STL (ascii and binary) and
// glTF 2.0 (.gltf with its buffers and images, .glb), chosen by extension. Every index, count and
// number is checked; a bad file gives an Error "file:line:column: reason" (binary formats:
// "file: byte N: reason"; glTF: "file /accessors/3/count: reason", a JSON pointer), never a
// partial mesh. Loaded meshes may lack normals (TriangleMesh::normals empty): the caller
// generates them.
#pragma once

#include "phong/mesh/mesh.hpp"
#include "phong/result.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// Where the files a model names (an OBJ's mtllib, texture maps, glTF buffers and images) may
// be. Without confine, a relative path is read wherever it leads when the file exists, as
// Blender and three.js read a sibling folder's "../textures/wood.jpg"; an absolute one too.
// With confine (a service rendering untrusted uploads), the model file and every file it names
// must resolve, through symlinks, inside that folder, or the load fails naming the path.
struct ModelPathPolicy {
  std::optional<std::filesystem::path> confine;
  bool operator==(const ModelPathPolicy&) const = default;
};

struct MeshLimits {
  std::uint64_t max_file_bytes = std::uint64_t(2) << 30;  // 2 GiB
  // About 250 bytes a triangle through the renderer: 20 million stay within 5 GB.
  std::size_t max_triangles = 20'000'000;
  ModelPathPolicy paths = {};
  bool operator==(const MeshLimits&) const = default;
};

// A camera a model file places (glTF's cameras, through its nodes): world space, looking down
// the camera's own -z with its +y up, as OpenGL's eye space.
struct ModelCamera {
  std::string name;     // the file's, or "camera N"
  std::string pointer;  // "/cameras/0", for messages
  Mat4 world_from_camera;
  Projection projection = Projection::perspective;
  float fov_y_deg = 45;                   // perspective
  std::optional<float> aspect;            // perspective: width / height, when the file gives one
  float half_width = 1, half_height = 1;  // orthographic: xmag, ymag
  float near = 0.1f;
  std::optional<float> far;  // none: infinite (a perspective camera may leave it out)
};

// A light a model file places (KHR_lights_punctual), already in the equation's terms.
struct ModelLight {
  std::string name;     // the file's, or "light N"
  std::string pointer;  // "/extensions/KHR_lights_punctual/lights/0"
  Light light;
};

struct LoadedMesh {
  TriangleMesh mesh;
  std::vector<std::string> warnings;  // things ignored, with their places
  std::vector<ModelCamera> cameras;   // in the order of the file's nodes that place them
  std::vector<ModelLight> lights;
  // A file whose nodes place meshes (glTF): placement i, the i-th node naming a mesh in the
  // walk of the scene's tree (depth first, children in order), owns triangles
  // [first[i], first[i + 1]) (empty for one not drawn). Empty: the mesh is drawn once.
  std::vector<std::uint32_t> instance_first_triangle;
  std::vector<std::string> instance_nodes;  // each placement's node, as a JSON pointer
};

Result<LoadedMesh> load_mesh(const std::filesystem::path& path, const MeshLimits& limits = {});

Result<LoadedMesh> load_obj(const std::filesystem::path& path, const MeshLimits& limits = {});
Result<LoadedMesh> load_ply(const std::filesystem::path& path, const MeshLimits& limits = {});
Result<LoadedMesh> load_stl(const std::filesystem::path& path, const MeshLimits& limits = {});
Result<LoadedMesh> load_gltf(const std::filesystem::path& path, const MeshLimits& limits = {});

// The same loaders over bytes already in memory; the load_* functions read the file and call
// these. `name` is what messages call the data. An OBJ's mtllib files are read from
// material_folder; without one they are reported as not found.
Result<LoadedMesh> parse_obj(std::string_view text, const std::string& name,
                             const std::optional<std::filesystem::path>& material_folder,
                             const MeshLimits& limits = {});
Result<LoadedMesh> parse_ply(std::string_view data, const std::string& name,
                             const MeshLimits& limits = {});
Result<LoadedMesh> parse_stl(std::string_view data, const std::string& name,
                             const MeshLimits& limits = {});
// .gltf text or .glb bytes (told apart by the GLB magic); its buffer and image files are read
// from folder; without one, only data: URIs and the GLB's own chunk can be read.
Result<LoadedMesh> parse_gltf(std::string_view data, const std::string& name,
                              const std::optional<std::filesystem::path>& folder,
                              const MeshLimits& limits = {});

struct LoadedMaterials {
  std::vector<MeshMaterial> materials;  // in file order
  std::vector<std::string> warnings;
};
// A Wavefront material library (what an OBJ's mtllib names).
Result<LoadedMaterials> parse_mtl(std::string_view text, const std::string& name);

// The Utah teapot, height units high, base at y = 0, from the 32 Bezier patches of a POV-Ray
// include file (Debian's povray-examples installs teapot.inc); segments per patch edge is
// segments / 4. Normals are left to generate_normals.
Result<TriangleMesh> make_teapot(const std::filesystem::path& patches_file, float height,
                                 int segments);

// Splits polygon (indices into positions) into triangles, concave ones included, by ear clipping
// in the polygon's best-fit plane. Appends to out; a polygon with no area yields a fan. Work is
// bounded by 4096 corner tests a corner: a huge concave polygon past that ends in a fan.
void triangulate_polygon(const std::vector<Vec3>& positions,
                         const std::vector<std::uint32_t>& polygon,
                         std::vector<std::array<std::uint32_t, 3>>& out);

}  // namespace phong
