// From a point on a set-up triangle to its surface and its colour: the perspective-correct
// interpolation of the notes' "Phong interpolation", and the call into the lighting function.
#include "coverage.hpp"
#include "phong/math/interpolation.hpp"
#include "pipeline.hpp"
#include "planes.hpp"

namespace phong::raster {

using PHONG_SIMD_TARGET::offset_from_origin;
using PHONG_SIMD_TARGET::plane_at;
using PHONG_SIMD_TARGET::plane_through;

Color lighting_with_terms(const SurfacePoint& p, const Eye& eye, const Material& m,
                          std::span<const Light> lights, const LightingOptions& o,
                          ShadedTerms* terms) {
  ShadingVectors f = shading_vectors(p, eye, o);
  if (!terms)
    return sum_lighting<Detail::terms>(f, p.position, m, lights, o,
                                       [](const LightContribution&) {});
  *terms = {m.emissive, m.ambient * o.global_ambient, {}, {}};
  return sum_lighting<Detail::terms>(f, p.position, m, lights, o, [&](const LightContribution& c) {
    terms->ambient += c.ambient;
    terms->diffuse += c.diffuse;
    terms->specular += c.specular;
  });
}

void setup_planes(const DrawContext& frame, const VertexStage& vertices, const TriangleSetup& t,
                  const SetupCorners& corners, float* out) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const PlaneLayout& layout = frame.planes;
  const auto& tri = mesh.triangles[t.triangle];
  // The plane through the corners' values q_i: sum_i lambda_i q_i with lambda_i = E_i / area,
  // in double, then stored in float about the origin (the bounds' corner), so the float
  // coefficients stay small and exact enough.
  const std::int64_t origin_x = std::int64_t(t.min_x) * kSubpixel;
  const std::int64_t origin_y = std::int64_t(t.min_y) * kSubpixel;
  double a[3], b[3], edge_at_origin[3];
  for (int i = 0; i < 3; ++i) {
    a[i] = double(t.a[i]);
    b[i] = double(t.b[i]);
    edge_at_origin[i] = double(t.a[i] * origin_x + t.b[i] * origin_y + t.c[i]);
  }
  auto plane = [&](const std::array<double, 3>& values, float* p) {
    const double q[3] = {values[0], values[1], values[2]};
    float coefficients[3];
    plane_through(a, b, edge_at_origin, q, corners.inv_area2, double(kSubpixel), coefficients);
    for (int k = 0; k < 3; ++k) p[k] = coefficients[k];
  };
  out[0] = float(t.min_x);
  out[1] = float(t.min_y);
  plane({corners.inv_w[0], corners.inv_w[1], corners.inv_w[2]}, out + 2);
  // An attribute of the original vertices, at each corner (a corner of a clipped piece carries
  // weights of the original triangle), over w. A whole triangle's corner is one vertex: its
  // value is read, not weighed (the sum of one weight 1 and two 0 was the same value).
  // vertex_value(v, corner)[k] for k < components.
  auto attribute_planes = [&](int first_plane, int components, auto&& vertex_value) {
    std::array<std::array<float, 3>, 3> at_corner;
    for (std::size_t i = 0; i < 3; ++i) {
      if (corners.unclipped) {
        const int v = corners.corner[i];
        const auto value = vertex_value(tri[std::size_t(v)], v);
        for (std::size_t k = 0; k < std::size_t(components); ++k) at_corner[i][k] = value[k];
        continue;
      }
      for (std::size_t k = 0; k < std::size_t(components); ++k) {
        float value = 0;
        for (int v = 0; v < 3; ++v)
          value += corners.weights[i][std::size_t(v)] * vertex_value(tri[std::size_t(v)], v)[k];
        at_corner[i][k] = value;
      }
    }
    for (std::size_t k = 0; k < std::size_t(components); ++k)
      plane({double(at_corner[0][k]) * corners.inv_w[0], double(at_corner[1][k]) * corners.inv_w[1],
             double(at_corner[2][k]) * corners.inv_w[2]},
            out + 2 + 3 * (first_plane + int(k)));
  };
  const PlaneSources sources = plane_sources(frame, vertices);
  for (int s = 0; s < sources.slots; ++s) {
    const PlaneSources::Slot& slot = sources.slot[std::size_t(s)];
    const float* values = t.facing == Facing::back ? slot.back : slot.front;
    const std::size_t n = std::size_t(slot.components);
    attribute_planes(slot.first_plane, slot.components,
                     [&](std::uint32_t v, int) { return values + n * v; });
  }
  if (layout.weights >= 0)
    attribute_planes(1 + layout.weights, 3, [&](std::uint32_t, int corner) {
      Vec3 unit;
      unit[std::size_t(corner)] = 1;
      return unit;
    });
}

PlaneSources plane_sources(const DrawContext& frame, const VertexStage& vertices) {
  static_assert(sizeof(Vec3) == 3 * sizeof(float) && sizeof(Color) == 3 * sizeof(float));
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const PlaneLayout& layout = frame.planes;
  PlaneSources out;
  auto add = [&](int slot, const float* front, const float* back, int components = 3) {
    if (slot >= 0) out.slot[std::size_t(out.slots++)] = {1 + slot, front, back, components};
  };
  auto floats = [](const auto& values) { return reinterpret_cast<const float*>(values.data()); };
  add(layout.position, floats(mesh.positions), floats(mesh.positions));
  add(layout.normal, floats(mesh.normals), floats(mesh.normals));
  if (in.settings.shading == ShadingMode::gouraud) {
    const float* front = floats(vertices.front);
    add(layout.color, front, vertices.back.empty() ? front : floats(vertices.back));
  } else if (!mesh.colors.empty()) {
    add(layout.color, floats(mesh.colors), floats(mesh.colors));
  }
  if (!mesh.vertex_alphas.empty())
    add(layout.vertex_alpha, mesh.vertex_alphas.data(), mesh.vertex_alphas.data(), 1);
  static_assert(sizeof(Vec2) == 2 * sizeof(float));
  if (!mesh.uvs.empty()) add(layout.uv, floats(mesh.uvs), floats(mesh.uvs), 2);
  if (!mesh.second_uvs.empty())
    add(layout.second_uv, floats(mesh.second_uvs), floats(mesh.second_uvs), 2);
  add(layout.tangent, floats(vertices.tangents), floats(vertices.tangents));
  add(layout.bitangent, floats(vertices.bitangents), floats(vertices.bitangents));
  return out;
}

Fragment fragment_at(const DrawContext& frame, const TriangleSetup& t, const float* planes, float x,
                     float y) {
  const PlaneLayout& layout = frame.planes;
  const float dx = offset_from_origin(x, planes[0]), dy = offset_from_origin(y, planes[1]);
  auto at = [&](int plane) { return plane_at(planes, plane, dx, dy); };
  auto vector_at = [&](int slot) { return Vec3{at(1 + slot), at(2 + slot), at(3 + slot)}; };
  Fragment f;
  const float w = 1 / at(0);
  const DrawInput& in = frame.input;
  // Clip w is the distance under a perspective projection; an orthographic one keeps w at 1, and
  // its window depth (the depth test's plane, here at (x, y)) is linear in the distance:
  // glOrtho's depth row, inverted.
  const CameraView& camera = in.camera;
  if (camera.projection == Projection::orthographic) {
    double depth_y;
    PHONG_SIMD_TARGET::depth_row_term(t, double(y) * kSubpixel, depth_y);
    const float z = PHONG_SIMD_TARGET::window_depth_at<float>(t, double(x) * kSubpixel, depth_y);
    f.view_depth = float(camera.near + double(z) * (double(camera.far) - camera.near));
  } else {
    f.view_depth = w;
  }
  f.material = &in.materials[t.material];
  if (layout.position >= 0) f.position = vector_at(layout.position) * w;
  if (layout.normal >= 0) f.normal = normalize_or_zero(vector_at(layout.normal));  // w cancels
  if (layout.color >= 0) {
    Vec3 c = vector_at(layout.color) * w;
    Color value{c.x, c.y, c.z};
    if (in.settings.shading == ShadingMode::gouraud)
      f.lit = value;
    else
      f.vertex_color = value;
  }
  if (layout.weights >= 0) {
    Vec3 k = vector_at(layout.weights) * w;
    f.weights = {k.x, k.y, k.z};
  }
  if (layout.uv >= 0) f.uv = {at(1 + layout.uv) * w, at(2 + layout.uv) * w};
  if (layout.tangent >= 0) f.tangent = vector_at(layout.tangent) * w;
  if (layout.bitangent >= 0) f.bitangent = vector_at(layout.bitangent) * w;
  return f;
}

FlatPoint flat_point(const TriangleMesh& mesh, std::uint32_t triangle) {
  const auto& tri = mesh.triangles[triangle];
  const Vec3 p0 = mesh.positions[tri[0]], p1 = mesh.positions[tri[1]], p2 = mesh.positions[tri[2]];
  FlatPoint out{(p0 + p1 + p2) / 3.0f, cross(p1 - p0, p2 - p0), {}};
  if (!mesh.colors.empty())
    out.color = (mesh.colors[tri[0]] + mesh.colors[tri[1]] + mesh.colors[tri[2]]) / 3.0f;
  return out;
}

Color shade_fragment(const DrawContext& frame, const VertexStage& vertices, const TriangleSetup& t,
                     const Fragment& f, ShadedTerms* terms) {
  const DrawInput& in = frame.input;
  const TriangleMesh& mesh = in.mesh;
  const auto& tri = mesh.triangles[t.triangle];
  switch (in.settings.shading) {
    case ShadingMode::phong: {
      SurfacePoint p{f.position, f.normal, t.facing, NormalForm::unit};  // fragment_at's
      return finish_color(
          lighting_with_terms(p, frame.eye(), material_at(*f.material, mesh, f.vertex_color),
                              in.lights, in.lighting, terms),
          in.lighting);
    }
    case ShadingMode::gouraud: {
      bool back = t.facing == Facing::back && !vertices.back.empty();
      if (terms) {
        const auto& source = back ? vertices.back_terms : vertices.front_terms;
        auto lerp_term = [&](Color ShadedTerms::*member) {
          return interpolate(f.weights, source[tri[0]].*member, source[tri[1]].*member,
                             source[tri[2]].*member);
        };
        *terms = {lerp_term(&ShadedTerms::emissive), lerp_term(&ShadedTerms::ambient),
                  lerp_term(&ShadedTerms::diffuse), lerp_term(&ShadedTerms::specular)};
      }
      return f.lit;
    }
    case ShadingMode::flat: {
      if (in.lighting.flat == FlatSource::last_vertex) {
        bool back = t.facing == Facing::back && !vertices.back.empty();
        if (terms) *terms = (back ? vertices.back_terms : vertices.front_terms)[tri[2]];
        return (back ? vertices.back : vertices.front)[tri[2]];
      }
      // Once per triangle: at its centroid, with its geometric normal and centroid material.
      const FlatPoint point = flat_point(mesh, t.triangle);
      const Material m = material_at(*f.material, mesh, point.color);
      SurfacePoint p{point.position, point.normal, t.facing};
      return finish_color(lighting_with_terms(p, frame.eye(), m, in.lights, in.lighting, terms),
                          in.lighting);
    }
  }
  return {};
}

}  // namespace phong::raster
