// What the fuzz targets check after a successful load, beyond "no crash": the promises the
// loaders make (include/phong/mesh/load.hpp, mesh.hpp, scene.hpp). A broken promise aborts, so
// libFuzzer reports it like a crash and keeps the input.
#pragma once

#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace phong::fuzz {

// The limits the mesh targets load with: small enough that the limit checks are reachable from
// inputs of a few kilobytes.
inline constexpr MeshLimits kFuzzMeshLimits{.max_file_bytes = 1 << 20, .max_triangles = 1 << 16};

inline void require(bool holds, const char* promise) {
  if (holds) return;
  std::fprintf(stderr, "broken promise: %s\n", promise);
  std::abort();
}

inline bool finite_non_negative(const Color& c) {
  return all_finite(c) && c.r >= 0 && c.g >= 0 && c.b >= 0;
}

inline void check_material(const Material& m) {
  require(finite_non_negative(m.ambient) && finite_non_negative(m.diffuse) &&
              finite_non_negative(m.specular) && finite_non_negative(m.emissive),
          "material colours are finite and >= 0");
  require(std::isfinite(m.shininess) && m.shininess >= 0, "shininess is finite and >= 0");
}

// Unit within float rounding, or exactly zero ("no orientation").
inline bool unit_or_zero(const Vec3& n) {
  if (n.x == 0 && n.y == 0 && n.z == 0) return true;
  return all_finite(n) && std::abs(length(n) - 1) < 1e-4f;
}

inline void check_mesh(const TriangleMesh& mesh, const MeshLimits& limits) {
  require(!mesh.triangles.empty(), "a loaded mesh has triangles (no silent empty mesh)");
  require(mesh.triangles.size() <= limits.max_triangles, "the triangle limit holds");
  const std::size_t n = mesh.positions.size();
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t) require(i < n, "every triangle index is in range");
  for (const Vec3& p : mesh.positions) require(all_finite(p), "every position is finite");
  require(mesh.normals.empty() || mesh.normals.size() == n, "normals: none or one per position");
  for (const Vec3& v : mesh.normals) require(unit_or_zero(v), "every normal is unit or zero");
  require(mesh.colors.empty() || mesh.colors.size() == n, "colours: none or one per position");
  for (const Color& c : mesh.colors) require(finite_non_negative(c), "colours are finite and >= 0");
  require(mesh.triangle_materials.empty() || mesh.triangle_materials.size() == mesh.triangles.size(),
          "triangle materials: none or one per triangle");
  for (std::uint32_t m : mesh.triangle_materials)
    require(m < mesh.materials.size(), "every triangle material index is in range");
  for (const MeshMaterial& m : mesh.materials) check_material(m.material);
}

// An error names the input: every message starts with the name the loader was given.
inline void check_error(const Error& error, std::string_view name) {
  require(std::string_view(error.message).starts_with(name), "an error message names the input");
  require(error.message.find('\n') == std::string::npos, "an error message is one line");
}

}  // namespace phong::fuzz
