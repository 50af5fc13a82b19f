// How a Phong frame's cost grows: with the image size (a 100k-triangle sphere, 640x360 to
// 3840x2160) and with the triangle count (a sphere of 10k to 10M triangles at 1920x1080).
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

void frame(benchmark::State& state, int width, int height, int triangles) {
  const TriangleMesh& mesh = sphere_of_about(triangles);
  Material m;
  m.diffuse = {0.8f, 0.3f, 0.2f};
  m.specular = {0.6f, 0.6f, 0.6f};
  m.shininess = 32;
  std::vector<SurfaceMaterial> materials{{m}};
  const std::vector<Light> lights = bench::eight_lights();
  RenderSettings settings;
  settings.width = width, settings.height = height;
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
