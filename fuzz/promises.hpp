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
#include <vector>

namespace phong::fuzz {

// The limits the mesh targets load with: small enough that the limit checks are reachable from
// inputs of a few kilobytes.
inline const MeshLimits kFuzzMeshLimits{.max_file_bytes = 1 << 20, .max_triangles = 1 << 16};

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

// Unit within float rounding.
inline bool unit(const Vec3& n) { return all_finite(n) && std::abs(length(n) - 1) < 1e-4f; }

// A message quoting the file keeps it printable: no newline, escape or other control character.
inline bool printable(std::string_view message) {
  for (char c : message)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

inline void check_mesh(const TriangleMesh& mesh, const MeshLimits& limits) {
  require(!mesh.triangles.empty(), "a loaded mesh has triangles (no silent empty mesh)");
  require(mesh.triangles.size() <= limits.max_triangles, "the triangle limit holds");
  const std::size_t n = mesh.positions.size();
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t) require(i < n, "every triangle index is in range");
  for (const Vec3& p : mesh.positions) require(all_finite(p), "every position is finite");
  require(mesh.normals.empty() || mesh.normals.size() == n, "normals: none or one per position");
  // A file's normals are normalised whatever their finite length, or all generated later.
  for (const Vec3& v : mesh.normals) require(unit(v), "every normal is unit");
  require(mesh.colors.empty() || mesh.colors.size() == n, "colours: none or one per position");
  for (const Color& c : mesh.colors) require(finite_non_negative(c), "colours are finite and >= 0");
  require(
      mesh.triangle_materials.empty() || mesh.triangle_materials.size() == mesh.triangles.size(),
      "triangle materials: none or one per triangle");
  for (std::uint32_t m : mesh.triangle_materials)
    require(m < mesh.materials.size(), "every triangle material index is in range");
  for (const MeshMaterial& m : mesh.materials) check_material(m.material);
}

// An error names the input: every message starts with the name the loader was given.
inline void check_error(const Error& error, std::string_view name) {
  require(std::string_view(error.message).starts_with(name), "an error message names the input");
  require(printable(error.message), "an error message is one line without control characters");
}

inline void check_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    require(printable(w), "a warning is one line without control characters");
}

}  // namespace phong::fuzz
