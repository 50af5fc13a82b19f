// How a Phong frame's cost grows: with the image size (a 100k-triangle sphere, 640x360 to
// 3840x2160), with the triangle count (a sphere of 10k to 10M triangles at 1920x1080) and with
// the size of a trilinear diffuse map on the 100k sphere at 1920x1080 (256^2 to 8192^2 texels,
// wrapped 8 x 4 times around it, so the larger pictures are minified and their smaller levels
// read), and with the samples per pixel (1 to 64, the 100k sphere at 2048x2048).
// 8 lights as in the side-by-side, back faces culled, one Renderer reused (first frame untimed).
// Run: build/bench/phong_scaling_bench [--threads N is the benchmark's first argument]
#include "bench_lights.hpp"
#include "phong/mesh/mesh.hpp"
#include "phong/raster/render.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace phong {
namespace {

// make_sphere(1, n) has about n^2 triangles (318: 100,488).
const TriangleMesh& sphere_of_about(int triangles) {
  static std::map<int, std::unique_ptr<TriangleMesh>> cache;
  auto& slot = cache[triangles];
  if (!slot) {
    int n = int(std::lround(std::sqrt(double(triangles))));
    slot = std::make_unique<TriangleMesh>(make_sphere(1, n));
    slot->triangle_materials.assign(slot->triangles.size(), 0);
  }
  return *slot;
}

// A side x side picture of noise under a checker: every texel differs from its neighbours, so a
// filter reads what it would from a photograph.
std::shared_ptr<const Texture> picture_of_side(int side) {
  static std::map<int, std::shared_ptr<const Texture>> cache;
  auto& slot = cache[side];
  if (!slot) {
    std::vector<std::uint8_t> rgba(std::size_t(side) * std::size_t(side) * 4);
    std::uint32_t state = 12345;
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
      state = state * 1664525u + 1013904223u;
      const std::size_t x = (i / 4) % std::size_t(side), y = (i / 4) / std::size_t(side);
      const bool dark = (x / 64 + y / 64) % 2 == 1;
      rgba[i] = std::uint8_t(state >> 24);
      rgba[i + 1] = std::uint8_t(state >> 16);
      rgba[i + 2] = dark ? 40 : 220;
      rgba[i + 3] = 255;
    }
    slot = std::make_shared<const Texture>(make_texture(side, side, std::move(rgba)));
  }
  return slot;
}

void frame(benchmark::State& state, int width, int height, int triangles, int texture_side = 0,
           int samples = 1) {
  const TriangleMesh& mesh = sphere_of_about(triangles);
  Material m;
  m.diffuse = {0.8f, 0.3f, 0.2f};
  m.specular = {0.6f, 0.6f, 0.6f};
  m.shininess = 32;
  std::vector<SurfaceMaterial> materials{{m}};
  if (texture_side > 0)
    materials[0].maps.diffuse = {picture_of_side(texture_side), {}, {8, 4}, {0, 0}, "noise"};
  const std::vector<Light> lights = bench::eight_lights();
  RenderSettings settings;
  settings.width = width, settings.height = height;
  settings.samples = samples;
  settings.shading = ShadingMode::phong;
  settings.cull = CullMode::back;
  settings.threads = int(state.range(0));
  CameraView camera{{0, 0, 3.2f}, {0, 0, 0}, {0, 1, 0}, 40, 0.1f, 100};
  DrawInput input{mesh, materials, lights, profile_options(Profile::opengl), camera, settings};
  Renderer renderer;
  renderer.render(input);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(input).color.pixels.data());
  state.counters["triangles"] = double(mesh.triangles.size());
  state.counters["pixels"] = double(width) * height;
  if (texture_side > 0) state.counters["texels"] = double(texture_side) * texture_side;
}

void register_all() {
  const std::pair<int, int> sizes[] = {
      {640, 360}, {1280, 720}, {1920, 1080}, {2560, 1440}, {3840, 2160}};
  for (auto [w, h] : sizes)
    benchmark::RegisterBenchmark(("pixels/" + std::to_string(w) + "x" + std::to_string(h)).c_str(),
                                 [w = w, h = h](benchmark::State& s) { frame(s, w, h, 100000); })
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (int side : {256, 1024, 2048, 4096, 8192})
    benchmark::RegisterBenchmark(
        ("texture/" + std::to_string(side)).c_str(),
        [side](benchmark::State& s) { frame(s, 1920, 1080, 100000, side); })
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (int samples : {1, 2, 4, 8, 16, 17, 24, 32, 48, 64})
    benchmark::RegisterBenchmark(
        ("samples/" + std::to_string(samples)).c_str(),
        [samples](benchmark::State& s) { frame(s, 2048, 2048, 100000, 0, samples); })
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (int t : {10000, 100000, 1000000, 3000000, 10000000})
    benchmark::RegisterBenchmark(("triangles/" + std::to_string(t)).c_str(),
                                 [t](benchmark::State& s) { frame(s, 1920, 1080, t); })
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

}  // namespace
}  // namespace phong

int main(int argc, char** argv) {
  phong::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
