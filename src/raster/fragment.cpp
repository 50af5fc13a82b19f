// From a point on a set-up triangle to its surface and its colour: the perspective-correct
// interpolation of the notes' "Phong interpolation", and the call into the lighting function.
#include "phong/math/interpolation.hpp"
#include "pipeline.hpp"

namespace phong::raster {

Color lighting_with_terms(const SurfacePoint& p, const Eye& eye, const Material& m,
                          std::span<const Light> lights, const LightingOptions& o,
                          ShadedTerms* terms) {
  ShadingFrame f = shading_frame(p, eye, o);
  if (!terms)
    return sum_lighting<Detail::terms>(f, p.position, m, lights, o, [](const LightContribution&) {});
  *terms = {m.emissive, m.ambient * o.global_ambient, {}, {}};
  return sum_lighting<Detail::terms>(f, p.position, m, lights, o, [&](const LightContribution& c) {
    terms->ambient += c.ambient;
    terms->diffuse += c.diffuse;
    terms->specular += c.specular;
  });
}

namespace {

const SurfaceMaterial* material_of_triangle(const DrawInput& in, std::uint32_t triangle) {
  std::uint32_t index = in.mesh.triangle_materials.empty() ? 0 : in.mesh.triangle_materials[triangle];
  return &in.materials[index];
}

}  // namespace

Fragment interpolate_fragment(const FrameContext& frame, const TriangleSetup& t, double x,
                              double y, FragmentParts parts) {
  const TriangleMesh& mesh = frame.input.mesh;
  double X = x * kSubpixel, Y = y * kSubpixel;
  // Screen-space barycentrics of the set-up triangle, then perspective correction: weights
  // proportional to lambda_i / w_i, which is linear in screen space.
  std::array<double, 3> corrected;
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    double lambda = (double(t.a[i]) * X + double(t.b[i]) * Y + double(t.c[i])) * t.inv_area2;
    corrected[i] = lambda * t.inv_w[i];
    sum += corrected[i];
  }
  Fragment f;
  f.view_depth = float(1 / sum);
  std::array<float, 3> corner{};
  for (int i = 0; i < 3; ++i) corner[i] = float(corrected[i] / sum);
  // The set-up triangle may be a clipped piece: its corners carry weights of the original.
  for (int k = 0; k < 3; ++k)
    f.weights[k] = interpolate(corner, t.weights[0][k], t.weights[1][k], t.weights[2][k]);

  f.material = material_of_triangle(frame.input, t.triangle);
  if (parts == FragmentParts::weights) return f;
  const auto& tri = mesh.triangles[t.triangle];
  f.position = interpolate(f.weights, mesh.positions[tri[0]], mesh.positions[tri[1]],
                           mesh.positions[tri[2]]);
  f.normal = normalize_or_zero(interpolate(f.weights, mesh.normals[tri[0]],
                                           mesh.normals[tri[1]], mesh.normals[tri[2]]));
  if (f.material->vertex_colors == VertexColors::ambient_and_diffuse && !mesh.colors.empty())
    f.vertex_color = interpolate(f.weights, mesh.colors[tri[0]], mesh.colors[tri[1]], mesh.colors[tri[2]]);
  else if (f.material->vertex_colors == VertexColors::ambient_and_diffuse)
    f.vertex_color = f.material->material.diffuse;  // no colours in the mesh: the material's own
  return f;
}

Color shade_fragment(const FrameContext& frame, const VertexStage& vertices,
                     const TriangleSetup& t, const Fragment& f, ShadedTerms* terms) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const auto& tri = mesh.triangles[t.triangle];
  switch (in.settings.shading) {
    case ShadingMode::phong: {
      SurfacePoint p{f.position, f.normal, t.facing};
      return finish_color(lighting_with_terms(p, frame.eye(), f.lit_material(), in.lights,
                                              in.lighting, terms),
                          in.lighting);
    }
    case ShadingMode::gouraud: {
      bool back = t.facing == Facing::back && !vertices.back.empty();
      const std::vector<Color>& colors = back ? vertices.back : vertices.front;
      if (terms) {
        const auto& source = back ? vertices.back_terms : vertices.front_terms;
        auto lerp_term = [&](Color ShadedTerms::*member) {
          return interpolate(f.weights, source[tri[0]].*member, source[tri[1]].*member,
                             source[tri[2]].*member);
        };
        *terms = {lerp_term(&ShadedTerms::emissive), lerp_term(&ShadedTerms::ambient),
                  lerp_term(&ShadedTerms::diffuse), lerp_term(&ShadedTerms::specular)};
      }
      return interpolate(f.weights, colors[tri[0]], colors[tri[1]], colors[tri[2]]);
    }
    case ShadingMode::flat: {
      if (in.lighting.flat == FlatSource::last_vertex) {
        bool back = t.facing == Facing::back && !vertices.back.empty();
        if (terms) *terms = (back ? vertices.back_terms : vertices.front_terms)[tri[2]];
        return (back ? vertices.back : vertices.front)[tri[2]];
      }
      // Once per triangle: at its centroid, with its geometric normal and centroid material.
      Vec3 p0 = mesh.positions[tri[0]], p1 = mesh.positions[tri[1]], p2 = mesh.positions[tri[2]];
      Vec3 centroid = (p0 + p1 + p2) / 3.0f;
      Vec3 face_normal = cross(p1 - p0, p2 - p0);
      Material m = f.material->material;
      if (f.material->vertex_colors == VertexColors::ambient_and_diffuse && !mesh.colors.empty())
        m.ambient = m.diffuse = (mesh.colors[tri[0]] + mesh.colors[tri[1]] + mesh.colors[tri[2]]) / 3.0f;
      SurfacePoint p{centroid, face_normal, t.facing};
      return finish_color(lighting_with_terms(p, frame.eye(), m, in.lights, in.lighting, terms),
                          in.lighting);
    }
  }
  return {};
}

}  // namespace phong::raster
