#include "json_summary.hpp"

#include "phong/math/numbers.hpp"

namespace phong::cli {

namespace {

Json vector_json(const Vec3& v) {
  return Json::array({tidy_number(v.x), tidy_number(v.y), tidy_number(v.z)});
}

Json bounds_json(const Bounds& b) {
  return {{"min", vector_json(b.min)}, {"max", vector_json(b.max)}};
}

}  // namespace

Bounds object_bounds(const World& w, std::size_t object) {
  Bounds b;
  for (std::uint32_t t = w.object_first_triangle[object]; t < w.object_first_triangle[object + 1];
       ++t)
    for (std::uint32_t v : w.mesh.triangles[t]) b.add(w.mesh.positions[v]);
  return b;
}

Json scene_summary_json(const std::string& described, const PreparedScene& prepared) {
  const Scene& s = prepared.scene;
  const World& w = prepared.world;
  Json lights = {{"directional", 0}, {"point", 0}, {"spot", 0}};
  for (const Light& l : s.lights) {
    const char* type = l.type == LightType::directional ? "directional"
                       : l.type == LightType::point     ? "point"
                                                        : "spot";
    lights[type] = lights[type].get<int>() + 1;
  }
  Json objects = Json::array();
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    objects.push_back({{"triangles", w.object_first_triangle[i + 1] - w.object_first_triangle[i]},
                       {"bounds", bounds_json(object_bounds(w, i))}});
  }
  Json warnings = Json::array();
  for (const std::string& warning : s.warnings) warnings.push_back(warning);
  for (const std::string& warning : w.warnings) warnings.push_back(warning);
  const Camera& c = s.camera;
  Json camera = {{"projection", name_of(c.projection)},
                 {"eye", vector_json(c.eye)},
                 {"target", vector_json(c.target)},
                 {"up", vector_json(c.up)}};
  if (c.projection == Projection::orthographic)
    camera["ortho_height"] = tidy_number(c.ortho_height);
  else
    camera["fov_y_deg"] = tidy_number(c.fov_y_deg);
  camera["near"] = tidy_number(c.near);
  camera["far"] = tidy_number(c.far);
  return {{"scene", described},
          {"image",
           {{"width", s.image.width}, {"height", s.image.height}, {"samples", s.image.samples}}},
          {"shading", name_of(s.shading)},
          {"profile", name_of(s.lighting.profile)},
          {"materials", s.materials.size()},
          {"lights", lights},
          {"objects", objects},
          {"triangles", w.mesh.triangle_count()},
          {"vertices", w.mesh.vertex_count()},
          {"bounds", bounds_json(bounds_of(w.mesh))},
          {"camera", camera},
          {"warnings", warnings}};
}

}  // namespace phong::cli
