// phong against Mesa's llvmpipe (through OSMesa) on the same scenes, in one run, alternating
// A B A B, with the same thread count for both (LP_NUM_THREADS). Prints the median ms per frame
// of each and their ratio. Scenes at 1920x1080 with 8 lights (2 directional, 3 point with
// attenuation 1, 0.05, 0.01, 3 spot with cutoff 30 and exponent 16), shininess 32, depth test
// and back-face culling on; each in Gouraud and Phong shading. The bunny has a second row with
// fractional exponents (shininess 37.3, spot exponents 5.7: fast_pow, not repeated squaring),
// which llvmpipe's pow takes at the same cost. phong keeps its colour image in
// 8 bits as llvmpipe's RGBA8 framebuffer does (--color float: in linear float instead).
// The textured rows put a 1024 x 1024 picture, trilinear (GL_LINEAR_MIPMAP_LINEAR), on the
// bunny (uvs from a projection around its vertical axis) and the 1M sphere, modulating.
// --save DIR also writes phong's last frame of each row there as PNG (8-bit colour) or EXR
// (float), named after the row, to check that a change to the renderer leaves its images alone.
// --rows TEXT runs only the rows whose scene name contains TEXT, --shading gouraud|phong only
// the rows of that shading. --phong-only times phong's frames alone (to profile them, or to
// compare two builds of phong frame by frame).
//   build/bench/phong_llvmpipe_side_by_side [--threads N] [--frames N] [--color unorm8|float]
//                                           [--save DIR] [--rows TEXT] [--shading MODE]
//                                           [--phong-only]
#include "bench_lights.hpp"
#include "gl_renderer.hpp"
#include "phong/frontend/prepared_scene.hpp"
#include "phong/image/image.hpp"
#include "phong/mesh/load.hpp"
#include "phong/scene/builtin.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace phong {
namespace {

struct BenchScene {
  std::string name;
  TriangleMesh mesh;
  CameraView camera;
  float shininess = 32, spot_exponent = 16;
  bool textured = false;
};

// A 1024 x 1024 picture: colour waves under a checker of 32-texel squares.
std::shared_ptr<const Texture> bench_picture() {
  constexpr int kSide = 1024;
  std::vector<std::uint8_t> rgba(std::size_t(kSide) * kSide * 4);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      const bool dark = ((x / 32) + (y / 32)) % 2 == 1;
      std::uint8_t* p = &rgba[(std::size_t(y) * kSide + std::size_t(x)) * 4];
      p[0] = std::uint8_t(128 + 100 * std::sin(float(x) * 0.02f));
      p[1] = std::uint8_t(128 + 100 * std::cos(float(y) * 0.03f));
      p[2] = dark ? 60 : 220;
      p[3] = 255;
    }
  return std::make_shared<const Texture>(make_texture(kSide, kSide, rgba));
}

// uvs around the vertical axis: s the angle, t the height (the bunny has none of its own).
void project_uvs(TriangleMesh& m) {
  const Bounds b = bounds_of(m);
  m.uvs.clear();
  for (const Vec3& p : m.positions)
    m.uvs.push_back({0.5f + std::atan2(p.x, p.z) / (2 * std::numbers::pi_v<float>),
                     (p.y - b.min.y) / (b.max.y - b.min.y)});
}

TriangleMesh height_field(int cells) {
  TriangleMesh m = make_plane(4, cells);
  for (Vec3& p : m.positions) p.y = 0.15f * std::sin(3 * p.x) * std::cos(2.5f * p.z);
  m.normals.clear();
  generate_normals(m, 180);
  return m;
}

std::vector<BenchScene> scenes() {
  std::vector<BenchScene> out;
  CameraView front{{0, 0, 3.2f}, {0, 0, 0}, {0, 1, 0}, 40, 0.1f, 100};
  out.push_back({"sphere 100k", make_sphere(1, 318), front});
  out.push_back({"sphere 1M", make_sphere(1, 1002), front});
  // Seen from straight above, the 4 x 4 field fills the 16:9 frame.
  out.push_back({"height field 100k",
                 height_field(224),
                 {{0, 2.2f, 0.001f}, {0, 0, 0}, {0, 0, -1}, 50, 0.1f, 100}});
  auto bunny = load_mesh(PHONG_BUNNY_OBJ);
  if (bunny) {
    TriangleMesh m = bunny.value().mesh;
    generate_normals(m, 60);
    const CameraView camera{{0, 0.5f, 3.6f}, {0, 0, 0}, {0, 1, 0}, 35, 0.1f, 100};
    out.push_back({"bunny 70k", m, camera});
    out.push_back({"bunny f 37.3, 5.7", m, camera, 37.3f, 5.7f});
    project_uvs(m);
    out.push_back({"textured bunny 70k", m, camera, 32, 16, true});
  }
  out.push_back({"textured sphere 1M", make_sphere(1, 1002), front, 32, 16, true});
  for (BenchScene& s : out) s.mesh.triangle_materials.assign(s.mesh.triangles.size(), 0);
  return out;
}

// The rows' shadings as the table and --shading name them.
const char* shading_name(ShadingMode mode) {
  return mode == ShadingMode::phong ? "phong" : "gouraud";
}

// "sphere 100k" and phong shading -> "sphere_100k_phong"; "bunny f 37.3, 5.7" ->
// "bunny_f_37.3_5.7".
std::string file_stem(const std::string& scene, ShadingMode mode) {
  std::string stem;
  for (char c : scene)
    if (c != ',') stem += c == ' ' ? '_' : c;
  return stem + "_" + shading_name(mode);
}

// phong's frame of `input`, into dir (nothing when dir is empty); false on a write error.
bool save_frame(Renderer& ours, const DrawInput& input, const std::string& dir,
                const std::string& stem) {
  if (dir.empty()) return true;
  const RenderOutput& out = ours.render(input);
  const bool bytes = input.settings.color_format == ColorFormat::unorm8;
  const std::filesystem::path path =
      std::filesystem::path(dir) / (stem + (bytes ? ".png" : ".exr"));
  auto written = bytes ? write_image(path, out.color8, WriteOptions{})
                       : write_image(path, out.color, WriteOptions{});
  if (!written) std::fprintf(stderr, "%s\n", written.error().message.c_str());
  return bool(written);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timing {
  double phong_ms, llvmpipe_ms;
};

// Median ms per frame of each, alternating, after a warm-up frame of each (first touches);
// without gl (--phong-only), phong's alone and llvmpipe's 0.
Timing time_both(Renderer& ours, gl::GlRenderer* gl, const DrawInput& input, int frames) {
  ours.render(input);
  if (gl) gl->draw(input);
  std::vector<double> a, b;
  for (int f = 0; f < frames; ++f) {
    auto t0 = std::chrono::steady_clock::now();
    ours.render(input);
    auto t1 = std::chrono::steady_clock::now();
    if (gl) gl->draw(input);
    auto t2 = std::chrono::steady_clock::now();
    a.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    b.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  return {median(a), gl ? median(b) : 0.0};
}

// A row of the table: phong's ms, llvmpipe's and their ratio ("-" for both with --phong-only).
void print_row(const char* scene, ShadingMode mode, const Timing& t, const char* note) {
  if (t.llvmpipe_ms > 0)
    std::printf("%-20s %-8s %10.1f %12.1f %7.2fx%s\n", scene, shading_name(mode), t.phong_ms,
                t.llvmpipe_ms, t.llvmpipe_ms / t.phong_ms, note);
  else
    std::printf("%-20s %-8s %10.1f %12s %8s%s\n", scene, shading_name(mode), t.phong_ms, "-", "-",
                note);
  std::fflush(stdout);
}

}  // namespace
}  // namespace phong

int main(int argc, char** argv) {
  using namespace phong;
  int threads = 2, frames = 9;
  ColorFormat color = ColorFormat::unorm8;
  std::string save_dir, rows, shading;
  bool phong_only = false;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--phong-only")) phong_only = true;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--color"))
      color = std::strcmp(argv[i + 1], "float") ? ColorFormat::unorm8 : ColorFormat::linear_float;
    if (!std::strcmp(argv[i], "--save")) save_dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--rows")) rows = argv[i + 1];
    if (!std::strcmp(argv[i], "--shading")) shading = argv[i + 1];
  }
  auto skipped = [&](ShadingMode mode) {
    return !shading.empty() && shading != shading_name(mode);
  };
  // llvmpipe reads its thread count when the context is made.
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  const int width = 1920, height = 1080;
  gl::GlRenderer gl(width, height);
  if (!gl.ok()) {
    std::fprintf(stderr, "OpenGL reference: %s\n", gl.error().c_str());
    return 1;
  }
  Material material;
  material.diffuse = {0.8f, 0.3f, 0.2f};
  material.specular = {0.6f, 0.6f, 0.6f};
  const TextureMap picture{bench_picture(), {}, {2, 1}, {0, 0}, "picture"};
  LightingOptions lighting = profile_options(Profile::opengl);
  std::printf(
      "%dx%d, 8 lights, %d threads each (LP_NUM_THREADS=%d), median of %d frames, phong's colour "
      "in %s\n",
      width, height, threads, threads, frames, color == ColorFormat::unorm8 ? "8 bits" : "float");
  std::printf("%-20s %-8s %10s %12s %8s\n", "scene", "shading", "phong ms", "llvmpipe ms", "ratio");
  Renderer ours;
  for (const BenchScene& scene : scenes()) {
    if (scene.name.find(rows) == std::string::npos) continue;
    material.shininess = scene.shininess;
    std::vector<SurfaceMaterial> materials{{material}};
    if (scene.textured) materials[0].maps.diffuse = picture;
    std::vector<Light> lights = bench::eight_lights();
    for (Light& l : lights)
      if (l.type == LightType::spot) l.spot_exponent = scene.spot_exponent;
    for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong}) {
      if (skipped(mode)) continue;
      RenderSettings settings;
      settings.width = width, settings.height = height;
      settings.shading = mode;
      settings.cull = CullMode::back;
      settings.threads = threads;
      settings.color_format = color;
      DrawInput input{scene.mesh, materials, lights, lighting, scene.camera, settings};
      const Timing t = time_both(ours, phong_only ? nullptr : &gl, input, frames);
      print_row(scene.name.c_str(), mode, t, "");
      if (!save_frame(ours, input, save_dir, file_stem(scene.name, mode))) return 1;
    }
  }
  // The built-in scene (its own materials and 4 lights) at 4 samples per pixel on both sides:
  // llvmpipe draws into a 4x multisampled framebuffer object, resolved at the end of the frame.
  if (std::string("built-in 4x").find(rows) == std::string::npos) return 0;
  gl::GlRenderer gl4(width, height, 4);
  if (!gl4.ok()) {
    std::fprintf(stderr, "OpenGL reference, 4 samples: %s\n", gl4.error().c_str());
    return 1;
  }
  auto builtin = prepare_scene(builtin_scene(), OutputKind::fixed_point);
  if (!builtin) {
    std::fprintf(stderr, "built-in scene: %s\n", builtin.error().message.c_str());
    return 1;
  }
  for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong}) {
    if (skipped(mode)) continue;
    DrawInput input = builtin.value().input();
    input.settings.width = width, input.settings.height = height;
    input.settings.shading = mode;
    input.settings.threads = threads;
    input.settings.samples = 4;
    input.settings.color_format = color;
    const Timing t = time_both(ours, phong_only ? nullptr : &gl4, input, frames);
    print_row("built-in 4x", mode, t, "  (4 samples each)");
    if (!save_frame(ours, input, save_dir, file_stem("builtin_4x", mode))) return 1;
  }
  return 0;
}
