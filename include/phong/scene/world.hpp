// The scene's objects made into one world-space mesh for the renderer: model files loaded,
// primitives built, normals generated where missing, transforms applied, materials resolved.
#pragma once

#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"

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

Result<World> build_world(const Scene& scene, const MeshLimits& limits = {});

}  // namespace phong
