// The one rule for a mesh's vertex colours, asked by every shading, the pixel probe and the
// vertex stage: as OpenGL's GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE, a point of a material
// that takes vertex colours, on a mesh that has them, is lit with its colour as rho_a and rho_d.
// Any other point is lit with its material's own reflectances, as OpenGL draws a mesh without a
// colour array (the colour material is then off).
#pragma once

#include "phong/lighting/light.hpp"
#include "phong/mesh/mesh.hpp"

namespace phong::raster {

inline bool takes_vertex_colors(const SurfaceMaterial& m, const TriangleMesh& mesh) {
  return m.vertex_colors == VertexColors::ambient_and_diffuse && !mesh.colors.empty();
}

// The reflectances lit at a point of material m whose interpolated vertex colour is `color`
// (read only when the rule above takes it).
inline Material material_at(const SurfaceMaterial& m, const TriangleMesh& mesh,
                            const Color& color) {
  Material out = m.material;
  if (takes_vertex_colors(m, mesh)) out.ambient = out.diffuse = color;
  return out;
}

}  // namespace phong::raster
