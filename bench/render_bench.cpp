// Render times at 1920x1080 with 8 lights (2 directional, 3 point, 3 spot) in each shading
// mode: the built-in scene, the Stanford bunny (glmark2-data), spheres of 100k and 1M triangles
// and a plane of 100k filling the frame.
// Run: build/bench/phong_render_bench  (docs/performance.md has the figures and the machine).
#include "phong/frontend/prepared_scene.hpp"
#include "phong/scene/builtin.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

namespace phong {
namespace {

// 2 directional, 3 point (attenuation 1, 0.05, 0.01), 3 spot (cutoff 30, exponent 16).
constexpr const char* kEightLights = R"([
  {"type": "directional", "direction": [-1, -1, -0.5], "diffuse": [0.3, 0.3, 0.3], "specular": [0.3, 0.3, 0.3]},
  {"type": "directional", "direction": [1, -0.5, -1], "diffuse": [0.2, 0.2, 0.25], "specular": [0.2, 0.2, 0.2]},
  {"type": "point", "position": [2, 3, 2], "attenuation": {"constant": 1, "linear": 0.05, "quadratic": 0.01}},
  {"type": "point", "position": [-2, 2, 3], "diffuse": [1, 0.5, 0.4], "attenuation": {"constant": 1, "linear": 0.05, "quadratic": 0.01}},
  {"type": "point", "position": [0, 3, -3], "diffuse": [0.4, 0.5, 1], "attenuation": {"constant": 1, "linear": 0.05, "quadratic": 0.01}},
  {"type": "spot", "position": [0, 4, 1], "direction": [0, -1, -0.2], "cutoff_deg": 30, "exponent": 16},
  {"type": "spot", "position": [3, 3, 3], "direction": [-1, -1, -1], "cutoff_deg": 30, "exponent": 16},
  {"type": "spot", "position": [-3, 3, 3], "direction": [1, -1, -1], "cutoff_deg": 30, "exponent": 16}
])";

std::string scene_text(const std::string& objects, const std::string& camera) {
  return std::string(R"({"image": {"width": 1920, "height": 1080, "samples": 1},)") +
         "\"camera\": " + camera + ", " +
         R"("materials": {"m": {"diffuse": [0.8, 0.3, 0.2], "specular": [0.6, 0.6, 0.6], "shininess": 32}},)" +
         "\"lights\": " + kEightLights + ", \"objects\": " + objects + "}";
}

const PreparedScene& prepared(const std::string& name) {
  static std::map<std::string, std::unique_ptr<PreparedScene>> cache;
  auto& slot = cache[name];
  if (slot) return *slot;
  Scene scene;
  if (name == "builtin") {
    scene = builtin_scene();
    scene.image.width = 1920, scene.image.height = 1080;
  } else {
    // The spheres as the side by side has them: 318 segments make 101k triangles, 1002 make 1M.
    // plane100k is the side by side's height field without its waves: 224 x 224 cells of a
    // 4 x 4 plane seen from above, filling the frame with triangles of about 20 pixels.
    const std::string segments = name == "sphere1m" ? "1002" : "318";
    std::string objects =
        name == "bunny"
            ? std::string(R"([{"mesh": ")") + PHONG_BUNNY_OBJ + R"(", "material": "m"}])"
        : name == "plane100k"
            ? std::string(
                  R"([{"primitive": "plane", "size": 4, "segments": 224, "material": "m"}])")
            : R"([{"primitive": "sphere", "radius": 1, "segments": )" + segments +
                  R"(, "material": "m"}])";
    std::string camera =
        name == "bunny" ? R"({"eye": [0, 0.5, 3.6], "target": [0, 0, 0], "fov_y_deg": 35})"
        : name == "plane100k"
            ? R"({"eye": [0, 2.2, 0.001], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y_deg": 50})"
            : R"({"eye": [0, 0, 3.2], "target": [0, 0, 0], "fov_y_deg": 40})";
    auto parsed = parse_scene(scene_text(objects, camera), name, ".");
    if (!parsed) {
      std::fprintf(stderr, "%s\n", parsed.error().message.c_str());
      std::exit(1);
    }
    scene = std::move(parsed).value();
  }
  auto frame = prepare_scene(std::move(scene), OutputKind::fixed_point);
  if (!frame) {
    std::fprintf(stderr, "%s\n", frame.error().message.c_str());
    std::exit(1);
  }
  slot = std::make_unique<PreparedScene>(std::move(frame).value());
  return *slot;
}

// Pixels that show a triangle, from one frame's depth image (0 where nothing was drawn). At one
// sample a Phong frame lights each of them once; with more, pixels on an edge once per triangle.
double covered_pixels(Renderer& renderer, DrawInput input) {
  input.settings.color_format = ColorFormat::linear_float;
  input.settings.aovs.depth = true;
  const RenderOutput& out = renderer.render(input);
  double covered = 0;
  for (const Color& c : out.depth->pixels) covered += c.r > 0 ? 1 : 0;
  return covered;
}

void render_scene(benchmark::State& state, const std::string& name, ShadingMode mode) {
  const PreparedScene& p = prepared(name);
  DrawInput input = p.input();
  input.settings.samples = int(state.range(1));
  input.settings.shading = mode;
  input.settings.cull = CullMode::back;
  input.settings.threads = int(state.range(0));
  input.settings.color_format =
      ColorFormat::unorm8;  // as an 8-bit framebuffer (and the side by side)
  // One Renderer for all frames, as an application drawing repeatedly would keep (and as an
  // OpenGL context keeps its framebuffer).
  // The first two frames (allocation, first touch of the buffers, thread start; setup uses two
  // sets of buffers in turn, so the second frame makes the other set) are not timed here:
  // phong_cold_frame_bench and the command line's end-to-end figures measure them. (Timing the
  // second put the page faults of that second set into each repetition's first timed frame.)
  Renderer renderer;
  const double covered = covered_pixels(renderer, input);
  renderer.render(input);
  renderer.render(input);
  RenderStats stages;  // summed over the timed frames
  for (auto _ : state) {
    const RenderOutput& out = renderer.render(input);
    benchmark::DoNotOptimize(out.color.pixels.data());
    stages.triangles_drawn = out.stats.triangles_drawn;
    stages.seconds_vertices += out.stats.seconds_vertices;
    stages.seconds_setup += out.stats.seconds_setup;
    stages.seconds_raster += out.stats.seconds_raster;
  }
  // Milliseconds a frame in each stage (wall time, all workers).
  auto per_frame_ms = [](double seconds) {
    return benchmark::Counter(1e3 * seconds, benchmark::Counter::kAvgIterations);
  };
  state.counters["vertex_ms"] = per_frame_ms(stages.seconds_vertices);
  state.counters["setup_ms"] = per_frame_ms(stages.seconds_setup);
  state.counters["raster_ms"] = per_frame_ms(stages.seconds_raster);
  state.counters["triangles"] = double(p.world.mesh.triangle_count());
  // What setup kept: not culled, not empty, a sample in its box and, for a small box, covered
  // (clipped pieces counted each).
  state.counters["drawn"] = double(stages.triangles_drawn);
  state.counters["lights"] = double(p.scene.lights.size());
  // With the kernel's ns per pixel-light (phong_kernel_bench), the lighting a Phong frame needs
  // at the kernel's in-cache rate: the arithmetic part of the frame (docs/performance.md).
  state.counters["covered_pixels"] = covered;
}

void register_all() {
  for (const char* name : {"builtin", "bunny", "sphere100k", "sphere1m", "plane100k"})
    for (auto [mode, mode_name] : {std::pair{ShadingMode::flat, "flat"},
                                   {ShadingMode::gouraud, "gouraud"},
                                   {ShadingMode::phong, "phong"}}) {
      auto* b =
          benchmark::RegisterBenchmark((std::string(name) + "/" + mode_name).c_str(),
                                       [name = std::string(name), mode = mode](
                                           benchmark::State& s) { render_scene(s, name, mode); })
              ->ArgNames({"threads", "samples"})
              ->Args({1, 1})
              ->Args({2, 1});
      // The built-in scene also at its own 4 samples, the side by side's fifth scene.
      if (std::string(name) == "builtin") b->Args({1, 4})->Args({2, 4});
      b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
    }
}

}  // namespace
}  // namespace phong

int main(int argc, char** argv) {
  phong::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
