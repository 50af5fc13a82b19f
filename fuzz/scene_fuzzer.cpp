// libFuzzer target: scene files (JSON, docs/scene-format.md). parse_scene reads no files: mesh
// paths are only resolved, so the input alone decides what happens.
#include "phong/math/mat.hpp"
#include "phong/raster/render.hpp"  // kMaxImageSide
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

namespace phong::fuzz {
namespace {

bool finite(const Vec3& v) { return all_finite(v); }

void check_scene(const Scene& s, const SceneLimits& limits) {
  const ImageSettings& image = s.image;
  require(image.width >= 1 && image.width <= kMaxImageSide && image.height >= 1 &&
              image.height <= kMaxImageSide,
          "image size is 1 to kMaxImageSide each way");
  require(std::int64_t(image.width) * image.height <= limits.max_pixels, "the pixel limit holds");
  require(image.samples >= 1 && image.samples <= limits.max_samples, "samples within limits");
  require(finite_non_negative(image.background), "background is finite and >= 0");

  const Camera& c = s.camera;
  require(finite(c.eye) && finite(c.target) && finite(c.up), "camera vectors are finite");
  require(c.fov_y_deg > 0 && c.fov_y_deg < 180, "fov_y_deg is in (0, 180)");
  require(std::isfinite(c.far) && c.near > 0 && c.far > c.near, "0 < near < far, finite");
  require(!(c.eye == c.target), "eye and target differ");
  // What the renderer builds from them: a view rotation of three finite unit rows, and a
  // finite translation.
  const Mat4 view = look_at(c.eye, c.target, c.up);
  for (int row = 0; row < 3; ++row) {
    require(unit(Vec3{view(row, 0), view(row, 1), view(row, 2)}),
            "the camera's view rotation is orthonormal");
    require(std::isfinite(view(row, 3)), "the camera's view translation is finite");
  }

  if (s.lighting.global_ambient)
    require(finite_non_negative(*s.lighting.global_ambient), "global ambient is finite and >= 0");
  for (const NamedMaterial& m : s.materials) {
    check_material(m.material);
    require(m.material.shininess <= 1e4f, "shininess is at most 1e4");
  }

  require(s.lights.size() <= std::size_t(limits.max_lights), "the light limit holds");
  for (const Light& light : s.lights) {
    require(!find_light_problem(light), "every light passes find_light_problem");
    require(finite(light.position) && finite(light.direction), "light vectors are finite");
    require(finite_non_negative(light.ambient) && finite_non_negative(light.diffuse) &&
                finite_non_negative(light.specular),
            "light colours are finite and >= 0");
    const Attenuation& a = light.attenuation;
    require(std::isfinite(a.constant) && std::isfinite(a.linear) && std::isfinite(a.quadratic) &&
                a.constant >= 0 && a.linear >= 0 && a.quadratic >= 0,
            "attenuation is finite and >= 0");
    require(light.cos_cutoff >= -1 && light.cos_cutoff <= 1, "cos_cutoff is in [-1, 1]");
    require(light.spot_exponent >= 0 && light.spot_exponent <= 128, "spot exponent in [0, 128]");
  }

  for (const ObjectSpec& o : s.objects) {
    if (o.material) require(s.find_material(*o.material) != nullptr, "object materials exist");
    require(o.crease_angle_deg >= 0 && o.crease_angle_deg <= 180, "crease angle in [0, 180]");
    const Transform& t = o.transform;
    require(finite(t.translate) && finite(t.rotate_deg) && finite(t.scale),
            "transforms are finite");
    require(t.scale.x != 0 && t.scale.y != 0 && t.scale.z != 0, "no scale factor is 0");
    if (const auto* p = std::get_if<PrimitiveSpec>(&o.source)) {
      require(std::isfinite(p->size) && p->size > 0 && std::isfinite(p->radius) && p->radius > 0 &&
                  std::isfinite(p->minor_radius) && p->minor_radius > 0,
              "primitive sizes are finite and > 0");
      require(p->segments >= 3 && p->segments <= limits.max_segments, "segments within limits");
    } else {
      require(!std::get<MeshFileSpec>(o.source).path.empty(), "mesh paths are not empty");
    }
  }
}

}  // namespace
}  // namespace phong::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string name = "fuzz.json";
  const SceneLimits limits;
  auto r = parse_scene({reinterpret_cast<const char*>(data), size}, name, "models", limits);
  if (!r) {
    fuzz::check_error(r.error(), name);
    return 0;
  }
  fuzz::check_scene(r.value(), limits);
  fuzz::check_warnings(r.value().warnings);
  return 0;
}
