// phong render: the main job. Scene in, PNG, EXR or JPEG out, optionally one image per term.
#include "argument_checks.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "frame_batch.hpp"
#include "json_summary.hpp"
#include "phong/image/atomic_file.hpp"
#include "phong/image/image.hpp"
#include "phong/overlay/overlay.hpp"
#include "progress.hpp"
#include "render_setup.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include <unistd.h>

namespace phong::cli {

namespace {

struct RenderArgs {
  RenderFlags flags;
  std::string output;
  std::string aovs;
  std::string overlays;  // --overlay: wireframe, axes
  bool sixteen_bit = false, quiet = false, json = false;
  ProgressMode progress = ProgressMode::bar;
  std::optional<int> quality;  // JPEG's
  int turntable = 0, max_frames = kDefaultMaxFrames;
  std::string frames_dir, shard = "0/1";
};

// The eye turned by angle_deg about the camera's up axis through its target (right-handed:
// seen from above, the eye moves counter-clockwise). Rodrigues' rotation formula.
Vec3 orbit_eye(const CameraView& camera, double angle_deg) {
  Vec3 k = normalize_or_zero(camera.up), v = camera.eye - camera.target;
  float a = float(angle_deg * 3.14159265358979323846 / 180);
  Vec3 turned = std::cos(a) * v + std::sin(a) * cross(k, v) + (1 - std::cos(a)) * dot(k, v) * k;
  return camera.target + turned;
}

// What -o - is encoded as (its extension chooses PNG) and what a message about its encoding
// calls it.
constexpr const char* kStdoutImageName = "<standard output>.png";

// An 8-bit PNG is rendered straight to 8 bits, encoded as the scene says: the same bytes as
// converting the float image, a quarter of its memory traffic.
ColorFormat color_format_for(bool float_output, bool sixteen_bit, ColorEncoding encoding) {
  if (float_output || sixteen_bit) return ColorFormat::linear_float;
  return encoding == ColorEncoding::srgb ? ColorFormat::srgb8 : ColorFormat::unorm8;
}

Result<std::vector<std::uint8_t>> encode_color(const std::filesystem::path& path,
                                               const RenderOutput& out,
                                               const WriteOptions& options) {
  if (out.color8.width > 0) return encode_image(path, out.color8, options);
  return encode_image(path, out.color, options);
}

Result<bool> write_color(const std::filesystem::path& path, const RenderOutput& out,
                         const WriteOptions& options) {
  auto bytes = encode_color(path, out, options);
  if (!bytes) return bytes.error();
  return write_atomically(path, bytes.value());
}

int run_turntable(const RenderArgs& args) {
  auto start = std::chrono::steady_clock::now();
  auto shard = parse_shard(args.shard);
  if (!shard) return report_error(shard.error().message, kExitBadInput);
  if (args.frames_dir.empty())
    return report_error("--turntable N needs --frames DIR", kExitBadInput);
  if (!args.output.empty())
    return report_error("--turntable writes --frames DIR, not -o", kExitBadInput);
  if (args.turntable > args.max_frames)
    return report_error("--turntable " + std::to_string(args.turntable) +
                            ": more than the limit of " + std::to_string(args.max_frames) +
                            " frames (raise it with --max-frames)",
                        kExitBadInput);
  auto prepared = prepare_render(args.flags, false);
  if (!prepared) return kExitBadInput;
  const ColorEncoding encoding = prepared->scene.image.encoding;
  prepared->settings.color_format = color_format_for(false, args.sixteen_bit, encoding);
  auto made = make_frames_dir(args.frames_dir);
  if (!made) return report_error(made.error().message, kExitFailure);
  const CameraView first = prepared->camera;
  Progress progress(args.progress, args.quiet, "frames");
  int to_render = shard.value().frames_of(args.turntable), done = 0;
  progress.start(to_render);
  // One Renderer for every frame: its buffers, threads and per-mesh tables are made once, not
  // per frame (a new one per frame took each frame's first-touch page faults again).
  Renderer renderer;
  for (int k = 0; k < args.turntable; ++k) {
    if (!shard.value().owns(k)) continue;
    prepared->camera.eye = orbit_eye(first, 360.0 * k / args.turntable);
    const RenderOutput& out = renderer.render(prepared->input());
    auto written = write_color(
        std::filesystem::path(args.frames_dir) / frame_file_name(k, args.turntable), out,
        {.depth = args.sixteen_bit ? PngDepth::sixteen : PngDepth::eight,
         .threads = prepared->settings.threads,
         .encoding = encoding,
         .alpha = out.alpha ? &*out.alpha : nullptr});
    if (!written) return report_error(written.error().message, kExitFailure);
    progress.update(++done, to_render, k);
  }
  progress.finish();
  if (!args.quiet)
    std::fprintf(stderr, "phong: wrote %d of %d turntable frames to %s, %.3f s\n", done,
                 args.turntable, args.frames_dir.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return kExitOk;
}

std::optional<AovSelection> parse_aovs(const std::string& list) {
  AovSelection a;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (!select_aov(a, name)) {
      report_error("--aov: \"" + name + "\" is not one of " + kAovNames, kExitBadInput);
      return std::nullopt;
    }
  }
  return a;
}

// out.png -> out.diffuse.png
std::filesystem::path aov_path(const std::filesystem::path& main, const std::string& name) {
  std::filesystem::path p = main;
  p.replace_extension();
  p += "." + name;
  p += main.extension();
  return p;
}

// For an 8- or 16-bit image the normals are remapped from [-1,1] to [0,1] and the depth scaled
// from the nearest to the farthest drawn pixel; EXR keeps the raw values.
Image displayable(const Image& image, const std::string& name, bool float_output) {
  if (float_output) return image;
  Image out = image;
  if (name == "normal" || name == "camera_normal") {
    for (Color& c : out.pixels) c = 0.5f * c + splat<Color>(0.5f);
  } else if (name == "depth") {
    float lo = INFINITY, hi = 0;
    for (const Color& c : image.pixels)
      if (c.r > 0) lo = std::min(lo, c.r), hi = std::max(hi, c.r);
    for (Color& c : out.pixels)
      c = c.r > 0 && hi > lo ? splat<Color>(1 - (c.r - lo) / (hi - lo)) : Color{};
  }
  return out;
}

// An id image as a PNG or JPEG shows where something was drawn (white) and where not (black);
// the ids themselves need EXR's 32-bit whole numbers.
Image id_mask(const IdImage& ids) {
  Image out(ids.width, ids.height);
  for (std::size_t i = 0; i < ids.ids.size(); ++i)
    if (ids.ids[i] != 0) out.pixels[i] = splat<Color>(1);
  return out;
}

// --overlay's list: what to draw over the finished 8-bit image.
struct Overlays {
  bool wireframe = false, axes = false;
};
inline constexpr const char* kOverlayNames = "wireframe, axes";

std::optional<Overlays> parse_overlays(const std::string& list) {
  Overlays o;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "wireframe")
      o.wireframe = true;
    else if (name == "axes")
      o.axes = true;
    else {
      report_error("--overlay: \"" + name + "\" is not one of " + kOverlayNames, kExitBadInput);
      return std::nullopt;
    }
  }
  return o;
}

int run_render(const RenderArgs& args) {
  if (!args.overlays.empty() && args.turntable > 0)
    return report_error("--overlay draws on one image; --turntable writes --frames DIR",
                        kExitBadInput);
  if (args.json && args.turntable > 0)
    return report_error("--json describes one image; --turntable writes --frames DIR",
                        kExitBadInput);
  if (args.turntable > 0) return run_turntable(args);
  if (!args.frames_dir.empty() || args.shard != "0/1")
    return report_error("--frames and --shard belong to --turntable N (or to phong sweep)",
                        kExitBadInput);
  if (args.output.empty()) {
    if (!args.flags.scene.save_scene.empty()) {
      // Only the scene was asked for.
      return open_scene(args.flags) ? kExitOk : kExitBadInput;
    }
    return report_error("render needs -o OUT (.png, .exr or .jpg)", kExitBadInput);
  }
  // -o - is a PNG on standard output, for a pipe; the summary and warnings stay on stderr.
  const bool to_stdout = args.output == "-";
  if (to_stdout && ::isatty(STDOUT_FILENO))
    return report_error(
        "-o -: standard output is a terminal; pipe it (phong render -o - | display)",
        kExitBadInput);
  if (to_stdout && args.json)
    return report_error("--json prints on standard output, where -o - writes the image",
                        kExitBadInput);
  if (to_stdout && !args.aovs.empty())
    return report_error("--aov writes files beside -o OUT; -o - names no file to put them beside",
                        kExitBadInput);
  const std::filesystem::path output(to_stdout ? std::string(kStdoutImageName) : args.output);
  if (auto problem = to_stdout ? std::nullopt : output_image_problem(args.output))
    return report_error(*problem, kExitBadInput);
  AovSelection aovs;
  if (!args.aovs.empty()) {
    auto parsed = parse_aovs(args.aovs);
    if (!parsed) return kExitBadInput;
    aovs = *parsed;
  }
  Overlays overlays;
  if (!args.overlays.empty()) {
    auto parsed = parse_overlays(args.overlays);
    if (!parsed) return kExitBadInput;
    overlays = *parsed;
  }
  bool float_output = is_float_format(output);
  if (!args.overlays.empty() && (float_output || args.sixteen_bit))
    return report_error("--overlay draws on 8-bit images (.png, .jpg); \"" + args.output +
                            "\" is " + (float_output ? "EXR, which is float" : "16-bit"),
                        kExitBadInput);
  if (args.sixteen_bit && float_output)
    return report_error("--16bit is for PNG: \"" + args.output + "\" is EXR, which is float",
                        kExitBadInput);
  if (args.sixteen_bit && is_jpeg_format(output))
    return report_error("--16bit is for PNG: \"" + args.output + "\" is JPEG, which is 8-bit",
                        kExitBadInput);
  if (args.quality && !is_jpeg_format(output))
    return report_error("--quality is for JPEG: \"" + args.output + "\" is not .jpg or .jpeg",
                        kExitBadInput);
  auto start = std::chrono::steady_clock::now();
  auto source = open_scene(args.flags);
  if (!source) return kExitBadInput;
  // One frame, one world: it takes each model's mesh as the file gave it (read once already to
  // frame the view) rather than a copy, so a 5.1M-triangle PLY's 92 MB are not held twice.
  if (source->models) source->models->hand_over();
  auto prepared = prepare_render(args.flags, *source, float_output);
  if (!prepared) return kExitBadInput;
  source->models.reset();
  prepared->settings.aovs = aovs;
  if (prepared->settings.transparent_background && is_jpeg_format(output))
    return report_error("a transparent background needs .png or .exr: \"" + args.output +
                            "\" is JPEG, which has no alpha channel",
                        kExitBadInput);
  // The wireframe is hidden where the frame's depth shows a surface in front: the depth image
  // is made for it, and written only when --aov asks for it.
  if (overlays.wireframe) prepared->settings.aovs.depth = true;
  const ColorEncoding encoding = prepared->scene.image.encoding;
  prepared->settings.color_format = color_format_for(float_output, args.sixteen_bit, encoding);
  double load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Progress progress(args.progress, args.quiet, "tiles");
  RenderOutput out =
      render(prepared->input(), [&](int done, int total) { progress.update(done, total); });
  progress.finish();
  if (overlays.wireframe || overlays.axes) {
    const PixelBytes pixels{out.color8.bytes.data(), out.color8.width, out.color8.height, 3};
    if (overlays.wireframe)
      draw_wireframe(prepared->world.mesh, prepared->camera, *out.depth, pixels);
    if (overlays.axes) draw_axes(prepared->camera, pixels);
  }
  if (!aovs.depth) out.depth.reset();  // made for the wireframe alone: not a file to write

  // The encoders use as many workers as the renderer did; the bytes do not depend on it.
  WriteOptions write_options{.depth = args.sixteen_bit ? PngDepth::sixteen : PngDepth::eight,
                             .threads = prepared->settings.threads,
                             .quality = args.quality.value_or(WriteOptions{}.quality),
                             .encoding = encoding,
                             .alpha = out.alpha ? &*out.alpha : nullptr};
  const auto write_start = std::chrono::steady_clock::now();
  // The image and its AOVs appear together or not at all: a full disk leaves the old set.
  AtomicFileSet files;
  auto encoded = encode_color(output, out, write_options);
  if (!encoded) return report_error(encoded.error().message, kExitFailure);
  if (to_stdout) {
    if (auto written = write_to_descriptor(STDOUT_FILENO, encoded.value(), "-o -"); !written)
      return report_error(written.error().message, kExitFailure);
  } else if (auto added = files.add(output, encoded.value()); !added)
    return report_error(added.error().message, kExitFailure);
  for (const AovSlot& slot : kAovSlots) {
    if (!slot.present_in(out)) continue;
    const std::filesystem::path path = aov_path(output, slot.name);
    // The AOVs are data (terms, normals, depths): written linear whatever the colour's encoding.
    WriteOptions data_options = write_options;
    data_options.encoding = ColorEncoding::linear;
    data_options.alpha = nullptr;
    auto bytes = slot.values != AovValues::id
                     ? encode_image(path, displayable(*(out.*slot.image), slot.name, float_output),
                                    data_options)
                 : float_output ? encode_image(path, *(out.*slot.ids), data_options)
                                : encode_image(path, id_mask(*(out.*slot.ids)), data_options);
    if (!bytes) return report_error(bytes.error().message, kExitFailure);
    if (auto added = files.add(path, bytes.value()); !added)
      return report_error(added.error().message, kExitFailure);
  }
  if (auto committed = files.commit(); !committed)
    return report_error(committed.error().message, kExitFailure);
  const auto now = std::chrono::steady_clock::now();
  const double total = std::chrono::duration<double>(now - start).count();
  const double write_seconds = std::chrono::duration<double>(now - write_start).count();
  if (args.json) {
    Json j = scene_summary_json(describe(*source, args.flags.scene.view), *prepared);
    Json written = Json::array({args.output});
    for (const AovSlot& slot : kAovSlots)
      if (slot.present_in(out)) written.push_back(aov_path(output, slot.name).string());
    j["written"] = written;
    j["triangles_drawn"] = out.stats.triangles_drawn;
    j["bands"] = out.stats.bands;
    j["seconds"] = {{"total", total},
                    {"load", load_seconds},
                    {"vertices", out.stats.seconds_vertices},
                    {"setup", out.stats.seconds_setup},
                    {"raster", out.stats.seconds_raster},
                    {"write", write_seconds}};
    std::printf("%s\n", j.dump(2).c_str());
  }
  if (!args.quiet) {
    const RenderSettings& s = prepared->settings;
    std::fprintf(stderr,
                 "phong: wrote %s: %dx%d, %d sample%s, %s shading, %zu triangles (%zu drawn), "
                 "%.3f s (load %.3f, vertices %.3f, setup %.3f, raster %.3f, write %.3f)\n",
                 to_stdout ? "standard output" : args.output.c_str(), s.width, s.height, s.samples,
                 s.samples == 1 ? "" : "s", name_of(s.shading), out.stats.triangles_in,
                 out.stats.triangles_drawn, total, load_seconds, out.stats.seconds_vertices,
                 out.stats.seconds_setup, out.stats.seconds_raster, write_seconds);
  }
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, std::vector<Command>& commands) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub =
      app.add_subcommand("render", "Render a scene (or the built-in one) to PNG, EXR or JPEG.");
  args->flags.add(*sub);
  sub->add_option("-o,--output", args->output,
                  "output image, .png (8-bit), .exr (float) or .jpg (8-bit, lossy)");
  sub->add_option(
      "--aov", args->aovs,
      "also write these beside the image: emissive,ambient,diffuse,specular,normal,depth");
  sub->add_option("--overlay", args->overlays,
                  "draw over the 8-bit image: wireframe (the triangles' edges where they are in "
                  "view), axes (the world's x, y, z in the lower-left corner, red, green, blue)");
  sub->add_flag("--16bit", args->sixteen_bit, "write 16-bit PNG");
  sub->add_option("--quality", args->quality,
                  "JPEG quality, " + std::to_string(kMinJpegQuality) + " to " +
                      std::to_string(kMaxJpegQuality) + " (default " +
                      std::to_string(WriteOptions{}.quality) + ")")
      ->check(CLI::Range(kMinJpegQuality, kMaxJpegQuality));
  sub->add_flag("-q,--quiet", args->quiet, "no progress bar and no summary line");
  add_progress_option(*sub, args->progress);
  sub->add_flag("--json", args->json,
                "also print one JSON object on stdout: validate's, the files written, the "
                "triangles drawn and the seconds of each stage");
  sub->add_option("--turntable", args->turntable,
                  "render N frames with the camera orbiting its target")
      ->check(positive_whole_number());
  sub->add_option("--frames", args->frames_dir, "with --turntable: the folder for frame_NNNN.png");
  sub->add_option("--shard", args->shard,
                  "with --turntable: I/N, render only frames k with k % N == I");
  sub->add_option("--max-frames", args->max_frames, "refuse turntables with more frames")
      ->check(positive_whole_number())
      ->capture_default_str();
  commands.push_back({sub, [args] { return run_render(*args); }});
}

}  // namespace phong::cli
