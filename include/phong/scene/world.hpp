// The scene's objects made into one world-space mesh for the renderer: model files loaded,
// primitives built, normals generated where missing, transforms applied, materials resolved.
#pragma once

#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace phong {

struct World {
  TriangleMesh mesh;  // world space, unit normals, one material per triangle
  // Indexed by mesh.triangle_materials, which is empty when there is one material (not 4
  // bytes a triangle of zeros: 20 MB for a 5.1M-triangle model).
  std::vector<SurfaceMaterial> materials;
  std::vector<std::string> material_names;           // for messages and the pixel probe
  std::vector<std::uint32_t> object_first_triangle;  // object i owns [first[i], first[i + 1])
  // The same for the instances, each one placement of a mesh: an object is one, except a model
  // file whose nodes place meshes (glTF), which is one per such node (LoadedMesh), in the
  // objects' order. The id images number them (docs/cli.md, "Ids").
  std::vector<std::uint32_t> instance_first_triangle;
  std::vector<std::uint32_t> instance_objects;  // each instance's object (index into objects)
  std::vector<std::string> instance_nodes;      // its glTF node ("/nodes/3"); "" for an object
  std::vector<std::string> warnings;

  // The object (index into Scene::objects) that a triangle came from.
  std::size_t object_of_triangle(std::uint32_t triangle) const;
};

Mat4 world_from_object(const Transform& t);

// Model files read once and kept, by path: `phong render bunny.obj` frames the model and then
// draws it, a sweep draws many frames of one scene, and the Python module renders a model again
// and again, each from one reading of the file. A kept copy is used while the file's size and
// modification time are what they were when it was read, and to requests with the limits it
// was read under; otherwise (the file was edited, replaced or removed, or the limits differ:
// a copy read under looser limits may break the new ones) the file is read again, and that
// copy kept instead. A failed read is not kept. Not thread-safe.
class MeshFiles {
 public:
  // most_files: how many files are kept at most, the least recently used going first (0: no
  // limit; a command keeps all of its scene's files, a long-lived process a few).
  explicit MeshFiles(std::size_t most_files = 0) : most_files_(most_files) {}

  // The mesh of the file at path, valid until the next call.
  Result<const LoadedMesh*> read(const std::filesystem::path& path, const MeshLimits& limits);

  std::size_t kept() const { return read_.size(); }

  // From now on build_world takes each file's mesh from here at its last use in the scene, no
  // longer kept, rather than copying it: for a caller that builds one world (a one-frame
  // render), which then holds a big model once, not twice.
  void hand_over() { hands_over_ = true; }
  bool hands_over() const { return hands_over_; }
  // read, with the mesh moved out to the caller and no longer kept.
  Result<LoadedMesh> take(const std::filesystem::path& path, const MeshLimits& limits);

 private:
  struct Kept {
    LoadedMesh mesh;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type modified{};
    MeshLimits limits;
    std::uint64_t last_use = 0;
  };
  std::size_t most_files_;
  bool hands_over_ = false;
  std::uint64_t uses_ = 0;
  std::map<std::filesystem::path, Kept> read_;  // by weakly canonical absolute path
  LoadedMesh unchecked_;  // a file whose size or time could not be read, for one call
};

// files: where the scene's model files are looked up first and kept; null: each is read here.
// textures: the same for the images of texture maps. A map whose image cannot be read is a
// warning naming where the map is named and the image; the material keeps its own colour (as
// Blender's importer does).
Result<World> build_world(const Scene& scene, const MeshLimits& limits = {},
                          MeshFiles* files = nullptr, TextureCache* textures = nullptr);

}  // namespace phong
