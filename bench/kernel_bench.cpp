// Micro-benchmarks of the two inner loops, per SIMD target:
//   lighting/<target>: the lighting kernel, nanoseconds per pixel-light (8 lights of every kind,
//     Blinn, shininess 32, points spread over a lit sphere: the Phong pixel's work);
//   lighting_fractional/<target>: the same with shininess 37.3 and spot exponents 5.7, the
//     exponents the squaring path does not take (fast_pow);
//   raster/<target>: a Gouraud frame with no lights (coverage, depth, setup, plane
//     interpolation and the resolve), nanoseconds per covered pixel, one thread.
// Run: build/bench/phong_kernel_bench  (docs/performance.md has the figures and the machine).
#include "bench_lights.hpp"
#include "phong/lighting/kernel.hpp"
#include "phong/mesh/mesh.hpp"
#include "phong/raster/render.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

namespace phong {
namespace {

struct Exponents {
  float shininess, spot;
};

void lighting_kernel_bench(benchmark::State& state, SimdTarget target, Exponents exponents) {
  constexpr std::size_t kPoints = 4096;  // a tile's pixels
  std::vector<float> p[3], n[3], out[3];
  for (int k = 0; k < 3; ++k) p[k].resize(kPoints), n[k].resize(kPoints), out[k].resize(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) {
    float theta = 3.1f * float(i) / kPoints, phi = 0.37f * float(i);
    Vec3 v{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
    for (std::size_t k = 0; k < 3; ++k) p[k][i] = v[k], n[k][i] = v[k];
  }
  PointArrays points;
  ShadedArrays shaded;
  for (int k = 0; k < 3; ++k)
    points.position[k] = p[k].data(), points.normal[k] = n[k].data(),
    shaded.color[k] = out[k].data();
  Material m;
  m.specular = {0.6f, 0.6f, 0.6f};
  m.shininess = exponents.shininess;
  std::vector<Light> lights = bench::eight_lights();
  for (Light& l : lights)
    if (l.type == LightType::spot) l.spot_exponent = exponents.spot;
  const LightingOptions o = profile_options(Profile::opengl);
  const LightingKernel& kernel = lighting_kernel(target);
  const Eye eye{{0, 0, 3.2f}, {0, 0, 1}};
  for (auto _ : state) {
    kernel.shade_points(points, kPoints, eye, m, lights, o, shaded);
    benchmark::DoNotOptimize(out[0].data());
  }
  state.counters["ns_per_pixel_light"] =
      benchmark::Counter(double(state.iterations()) * kPoints * double(lights.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["lanes"] = kernel.lanes;
}

void raster_bench(benchmark::State& state, SimdTarget target) {
  static const TriangleMesh sphere = make_sphere(1, 318);  // 100k triangles
  std::vector<SurfaceMaterial> materials{SurfaceMaterial{}};
  RenderSettings settings;
  settings.width = 1920, settings.height = 1080;
  settings.shading = ShadingMode::gouraud;
  settings.cull = CullMode::back;
  settings.threads = 1;
  settings.background = {-1, -1, -1};  // no lit pixel has it: counts the covered ones
  settings.simd = target;
  CameraView camera{{0, 0, 3.2f}, {0, 0, 0}, {0, 1, 0}, 40, 0.1f, 100};
  DrawInput input{sphere, materials, {}, profile_options(Profile::opengl), camera, settings};
  Renderer renderer;
  const RenderOutput& first = renderer.render(input);
  double covered = 0;
  for (const Color& c : first.color.pixels) covered += c.r != -1 ? 1 : 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(input).color.pixels.data());
  state.counters["ns_per_covered_pixel"] =
      benchmark::Counter(double(state.iterations()) * covered,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["covered_pixels"] = covered;
}

void register_all() {
  for (SimdTarget target : supported_simd_targets()) {
    std::string name = simd_target_name(target);
    benchmark::RegisterBenchmark(("lighting/" + name).c_str(), lighting_kernel_bench, target,
                                 Exponents{32, 16})
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("lighting_fractional/" + name).c_str(), lighting_kernel_bench,
                                 target, Exponents{37.3f, 5.7f})
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("raster/" + name).c_str(), raster_bench, target)
        ->Unit(benchmark::kMillisecond);  // one thread, on the caller: CPU time is its time
  }
}

}  // namespace
}  // namespace phong

int main(int argc, char** argv) {
  phong::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
