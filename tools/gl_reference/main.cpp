// phong_gl_reference: render a phong scene file with OpenGL (OSMesa), for comparison with
// `phong render` under the opengl profile: `phong compare` judges the two images.
#include "gl_renderer.hpp"
#include "phong/frontend/prepared_scene.hpp"
#include "phong/frontend/render_overrides.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  using namespace phong;
  CLI::App app{"Render a phong scene with OpenGL (OSMesa) as the reference image."};
  std::string scene_path, output, size, shading;
  app.add_option("SCENE", scene_path, "scene file")->required();
  app.add_option("-o,--output", output, "output PNG")->required();
  // --shading, --size and --samples are checked by the library, as phong's own.
  app.add_option("--shading", shading, shading_names());
  app.add_option("--size", size, "WxH");
  std::optional<std::int64_t> samples;
  app.add_option("--samples", samples,
                 "samples per pixel (default 1): above 1, a multisampled framebuffer object (the "
                 "scene's own samples are not used, so that comparisons default to one)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "phong_gl_reference: %s\n", e.what());
    return 2;
  }
  auto scene = load_scene(scene_path);
  if (!scene) {
    std::fprintf(stderr, "phong_gl_reference: %s\n", scene.error().message.c_str());
    return 2;
  }
  Scene& s = scene.value();
  RenderOverrides overrides;
  if (!shading.empty()) overrides.shading = shading;
  if (!size.empty()) {
    auto parsed = parse_size_text(size);
    if (!parsed) {
      std::fprintf(stderr, "phong_gl_reference: --size: \"%s\" is not WxH, e.g. 1920x1080\n",
                   size.c_str());
      return 2;
    }
    std::tie(overrides.width, overrides.height) = *parsed;
  }
  // The scene's samples stay (unused here): --samples is the framebuffer's, checked alike.
  RenderOverrides framebuffer;
  framebuffer.samples = samples;
  SceneLimits limits;
  limits.max_pixels_option = {};  // this tool has no --max-pixels
  auto problem = check_render_overrides(framebuffer, limits);
  if (!problem) problem = apply_render_overrides(overrides, s, limits);
  if (problem) {
    std::fprintf(stderr, "phong_gl_reference: %s\n", problem->message.c_str());
    return 2;
  }
  // phong draws the scene's own samples; this tool one unless asked, since OpenGL's multisample
  // pattern and resolve are not phong's, and only one-sample images agree pixel for pixel.
  if (!samples && s.image.samples > 1)
    std::fprintf(stderr,
                 "phong_gl_reference: note: the scene asks for %d samples; this draws 1, which "
                 "matches phong only at one sample: compare with phong render --samples 1\n",
                 s.image.samples);
  if (s.lights.size() > 8) {
    std::fprintf(stderr, "phong_gl_reference: OpenGL has 8 lights; the scene has %zu\n",
                 s.lights.size());
    return 2;
  }
  auto frame = prepare_scene(std::move(s), OutputKind::fixed_point);
  if (!frame) {
    std::fprintf(stderr, "phong_gl_reference: %s\n", frame.error().message.c_str());
    return 2;
  }
  const RenderSettings& settings = frame.value().settings;
  DrawInput input = frame.value().input();
  // OpenGL's fixed function has one texture for the diffuse colour (GL_MODULATE) and none for
  // the other reflectances or the normal: drawn without them, the image is not phong's.
  for (const SurfaceMaterial& m : input.materials)
    if (m.maps.scales_terms() || m.maps.normal) {
      std::fprintf(stderr,
                   "phong_gl_reference: note: a material has an ambient, specular, emissive or "
                   "normal map, which OpenGL's fixed function has no place for: drawn without "
                   "them\n");
      break;
    }
  gl::GlRenderer gl(settings.width, settings.height, int(samples.value_or(1)));
  if (!gl.ok()) {
    std::fprintf(stderr, "phong_gl_reference: %s\n", gl.error().c_str());
    return 1;
  }
  auto written = write_png(output, gl.render(input));
  if (!written) {
    std::fprintf(stderr, "phong_gl_reference: %s\n", written.error().message.c_str());
    return 1;
  }
  return 0;
}
