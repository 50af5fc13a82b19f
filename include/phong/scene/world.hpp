// The scene's objects made into one world-space mesh for the renderer: model files loaded,
// primitives built, normals generated where missing, transforms applied, materials resolved.
#pragma once

#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace phong {

struct World {
  TriangleMesh mesh;                          // world space, unit normals, one material per triangle
  std::vector<SurfaceMaterial> materials;     // indexed by mesh.triangle_materials
  std::vector<std::string> material_names;    // for messages and the pixel probe
  std::vector<std::uint32_t> object_first_triangle;  // object i owns [first[i], first[i + 1])
  std::vector<std::string> warnings;

  // The object (index into Scene::objects) that a triangle came from.
  std::size_t object_of_triangle(std::uint32_t triangle) const;
};

Mat4 world_from_object(const Transform& t);

// Model files read once and kept, by path, for one command: `phong render bunny.obj` frames the
// model and then draws it, and a sweep draws many frames of one scene, each from one reading of
// the file. A file is read under the limits of the first request for it; a failed read is not
// kept. Not thread-safe.
class MeshFiles {
 public:
  // The mesh of the file at path, read on the first request.
  Result<const LoadedMesh*> read(const std::filesystem::path& path, const MeshLimits& limits);

 private:
  std::map<std::filesystem::path, LoadedMesh> read_;  // by weakly canonical absolute path
};

// files: where the scene's model files are looked up first and kept; null: each is read here.
Result<World> build_world(const Scene& scene, const MeshLimits& limits = {},
                          MeshFiles* files = nullptr);

}  // namespace phong
