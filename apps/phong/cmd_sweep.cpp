// phong sweep: one scene, values varied by JSON pointer, every combination rendered; a labelled
// contact sheet, the frames as files, or one shard of them for a batch system.
#include "argument_checks.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "frame_batch.hpp"
#include "phong/math/interpolation.hpp"
#include "phong/sheet/contact_sheet.hpp"
#include "progress.hpp"
#include "render_setup.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>

namespace phong::cli {

namespace {

struct SweepArgs {
  RenderFlags flags;
  std::vector<std::string> varies;
  std::string output, frames_dir, shard = "0/1", font;
  int max_frames = kDefaultMaxFrames, columns = 0, cell_width = SheetOptions{}.cell_width;
  bool assemble = false, quiet = false;
  ProgressMode progress = ProgressMode::bar;
};

// POINTER=FROM:TO:COUNT; FROM and TO numbers or arrays of numbers of one length.
struct Vary {
  std::string pointer, argument;
  std::vector<double> from, to;
  bool array = false;
  int count = 1;

  std::vector<double> value(int k) const {
    double a = count == 1 ? 0 : double(k) / (count - 1);
    std::vector<double> v(from.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = lerp(float(from[i]), float(to[i]), float(a));  // exact at both ends
    }
    return v;
  }
  std::string text(int k, const char* separator) const {
    std::vector<double> v = value(k);
    std::string out = array ? "[" : "";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out += separator;
      // Whole values are written whole, so integer fields (samples, segments) accept them.
      out += v[i] == std::round(v[i]) && std::abs(v[i]) < 1e9 ? std::to_string(std::llround(v[i]))
                                                              : format(v[i]);
    }
    return out + (array ? "]" : "");
  }
};

std::optional<std::vector<double>> numbers_of(const std::string& text, bool& array) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception&) {
    return std::nullopt;
  }
  array = j.is_array();
  if (!array) j = Json::array({j});
  if (j.empty()) return std::nullopt;
  std::vector<double> out;
  for (const Json& x : j) {
    if (!x.is_number()) return std::nullopt;
    out.push_back(x.get<double>());
  }
  return out;
}

Result<Vary> parse_vary(const std::string& text) {
  Vary v;
  v.argument = "--vary " + text;
  auto equals = text.find('=');
  auto last_colon = text.rfind(':');
  auto first_colon = last_colon == std::string::npos || last_colon == 0
                         ? std::string::npos
                         : text.rfind(':', last_colon - 1);
  if (equals == std::string::npos || equals == 0 || first_colon == std::string::npos ||
      first_colon < equals)
    return Error{v.argument +
                 ": expected POINTER=FROM:TO:COUNT, e.g. /materials/red/shininess=1:128:8"};
  v.pointer = text.substr(0, equals);
  if (v.pointer.front() != '/')
    return Error{v.argument + ": \"" + v.pointer +
                 "\" is not a JSON pointer (like /lights/0/diffuse)"};
  std::string from = text.substr(equals + 1, first_colon - equals - 1);
  std::string to = text.substr(first_colon + 1, last_colon - first_colon - 1);
  std::string count = text.substr(last_colon + 1);
  bool from_array = false, to_array = false;
  auto f = numbers_of(from, from_array);
  auto t = numbers_of(to, to_array);
  if (!f)
    return Error{v.argument + ": FROM \"" + from + "\" is not a number or an array of numbers"};
  if (!t) return Error{v.argument + ": TO \"" + to + "\" is not a number or an array of numbers"};
  if (from_array != to_array || f->size() != t->size())
    return Error{v.argument + ": FROM and TO must both be numbers or arrays of one length"};
  for (double x : *f)
    if (!std::isfinite(x)) return Error{v.argument + ": FROM is not finite"};
  for (double x : *t)
    if (!std::isfinite(x)) return Error{v.argument + ": TO is not finite"};
  auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), v.count);
  if (count.empty() || ec != std::errc() || end != count.data() + count.size() || v.count < 1)
    return Error{v.argument + ": COUNT \"" + count + "\" is not a whole number of at least 1"};
  v.from = *f;
  v.to = *t;
  v.array = from_array;
  return v;
}

// The values of frame k: the last --vary changes fastest.
std::vector<int> digits_of(int k, const std::vector<Vary>& varies) {
  std::vector<int> d(varies.size());
  for (std::size_t i = varies.size(); i-- > 0;) {
    d[i] = k % varies[i].count;
    k /= varies[i].count;
  }
  return d;
}

// The light an 8-bit level of a frame file stands for.
float light_of_level(int level, ColorEncoding encoding) {
  return encoding == ColorEncoding::srgb ? srgb8_decoded()[std::size_t(level)]
                                         : float(level) / 255.0f;
}

// What a PNG frame holds, as light, so that a sheet assembled from frame files equals one made
// directly: each channel's 8-bit level, encoded as the frames are (writing it again gives that
// level: srgb8_of_linear of a level's light is the level).
Image as_stored(const Image& image, ColorEncoding encoding) {
  Image out = image;
  auto stored = [&](float v) {
    return light_of_level(encoding == ColorEncoding::srgb ? srgb8_of_linear(v) : to_unorm8(v),
                          encoding);
  };
  for (Color& c : out.pixels) c = {stored(c.r), stored(c.g), stored(c.b)};
  return out;
}

// A frame file read back (read_png's level / 255) as light.
Image light_of_frame(Image frame, ColorEncoding encoding) {
  if (encoding == ColorEncoding::linear) return frame;
  auto light = [&](float v) { return light_of_level(int(std::lround(v * 255.0f)), encoding); };
  for (Color& c : frame.pixels) c = {light(c.r), light(c.g), light(c.b)};
  return frame;
}

int default_columns(const std::vector<Vary>& varies, int total) {
  if (varies.size() >= 2) return varies.back().count;
  if (total <= 6) return total;
  return int(std::ceil(std::sqrt(double(total))));
}

Json manifest(const std::vector<Vary>& varies, int total, const std::string& scene_name,
              ColorEncoding encoding) {
  Json m;
  m["scene"] = scene_name;
  m["encoding"] = name_of(encoding);
  m["vary"] = Json::array();
  for (const Vary& v : varies) m["vary"].push_back({{"pointer", v.pointer}, {"count", v.count}});
  m["frames"] = Json::array();
  for (int k = 0; k < total; ++k) {
    Json values = Json::object();
    std::vector<int> d = digits_of(k, varies);
    for (std::size_t i = 0; i < varies.size(); ++i)
      values[varies[i].pointer] = Json::parse(varies[i].text(d[i], ","));
    m["frames"].push_back({{"index", k}, {"file", frame_file_name(k, total)}, {"values", values}});
  }
  return m;
}

int run_sweep(const SweepArgs& args) {
  auto start = std::chrono::steady_clock::now();
  auto shard = parse_shard(args.shard);
  if (!shard) return report_error(shard.error().message, kExitBadInput);
  bool sharded = shard.value().count > 1;
  if (sharded && !args.output.empty())
    return report_error(
        "--shard renders part of the sweep, so it writes --frames only; make the sheet "
        "afterwards with --assemble --frames DIR -o SHEET",
        kExitBadInput);
  if (sharded && args.frames_dir.empty())
    return report_error("--shard needs --frames DIR", kExitBadInput);
  if (args.assemble && (args.frames_dir.empty() || args.output.empty() || sharded))
    return report_error("--assemble reads --frames DIR and writes -o SHEET, unsharded",
                        kExitBadInput);
  if (args.output.empty() && args.frames_dir.empty())
    return report_error("sweep needs -o SHEET, --frames DIR, or both", kExitBadInput);
  if (!args.output.empty())
    if (auto problem = output_image_problem(args.output))
      return report_error(*problem, kExitBadInput);
  if (args.varies.empty())
    return report_error("sweep needs at least one --vary POINTER=FROM:TO:COUNT", kExitBadInput);

  std::vector<Vary> varies;
  std::int64_t total = 1;
  for (const std::string& text : args.varies) {
    auto v = parse_vary(text);
    if (!v) return report_error(v.error().message, kExitBadInput);
    total *= v.value().count;
    if (total > args.max_frames)
      return report_error(v.value().argument + ": the sweep would have more than " +
                              std::to_string(args.max_frames) +
                              " frames, the limit (raise it with --max-frames)",
                          kExitBadInput);
    varies.push_back(std::move(v).value());
  }
  const int frames = int(total);
  auto edits_of = [&](int k) {
    std::vector<SceneEdit> edits;
    std::vector<int> d = digits_of(k, varies);
    for (std::size_t i = 0; i < varies.size(); ++i)
      edits.push_back({varies[i].pointer, varies[i].text(d[i], ","), varies[i].argument});
    return edits;
  };
  auto labels_of = [&](int k) {
    std::vector<std::string> labels;
    std::vector<int> d = digits_of(k, varies);
    for (std::size_t i = 0; i < varies.size(); ++i)
      labels.push_back(varies[i].pointer + " = " + varies[i].text(d[i], ", "));
    return labels;
  };

  auto source = open_scene(args.flags);
  if (!source) return kExitBadInput;
  // Every frame is checked before any is rendered: a bad value stops the sweep at once. The
  // first frame's scene is kept: its image size and encoding are the sheet's.
  std::optional<Scene> first;
  for (int k = 0; k < frames; ++k) {
    auto scene = args.flags.scene.parse(*source, edits_of(k), SceneFlags::Warnings::quiet);
    if (!scene) return kExitBadInput;
    if (k == 0) first = std::move(scene);
  }

  // How the frames and the sheet hold the colour: the scene's (its first frame's) or
  // --encoding; frames to assemble say in their sweep.json how they were written.
  ColorEncoding encoding = ColorEncoding::linear;
  std::optional<RenderOverrides> overrides;
  if (!args.assemble) {
    overrides = args.flags.frame_overrides();
    if (!first || !overrides) return kExitBadInput;
    encoding =
        overrides->encoding ? *parse_color_encoding(*overrides->encoding) : first->image.encoding;
    const bool transparent = overrides->background
                                 ? parse_background_text(*overrides->background)->transparent
                                 : first->image.transparent_background;
    if (transparent)
      return report_error(
          "a sweep draws its frames over a background (the contact sheet has no "
          "alpha): give --background R,G,B",
          kExitBadInput);
  }

  // The frames to assemble were rendered from these --vary arguments: sweep.json says which
  // (a sheet labelled with other values would show the wrong values under the images).
  if (args.assemble) {
    const std::filesystem::path listed = std::filesystem::path(args.frames_dir) / "sweep.json";
    std::ifstream in(listed, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    const Json found = Json::parse(text, nullptr, false);
    if (!in || found.is_discarded() || !found.is_object())
      return report_error("--assemble: " + listed.string() +
                              ": not a sweep's list of frames (was the sweep rendered with "
                              "--frames " +
                              args.frames_dir + "?)",
                          kExitBadInput);
    const std::optional<ColorEncoding> written =
        parse_color_encoding(found.value("encoding", std::string("linear")));
    if (!written)
      return report_error(
          "--assemble: " + listed.string() + ": \"encoding\" is not one of linear, srgb",
          kExitBadInput);
    encoding = *written;
    const Json expected = manifest(varies, frames, source->name, encoding);
    if (found.value("vary", Json()) != expected["vary"] ||
        found.value("frames", Json()) != expected["frames"])
      return report_error("--assemble: the frames in " + args.frames_dir +
                              " were rendered with other --vary values (" + listed.string() +
                              "): assemble with the --vary arguments they were rendered with",
                          kExitBadInput);
  }

  if (!args.frames_dir.empty() && !args.assemble) {
    auto made = make_frames_dir(args.frames_dir);
    if (!made) return report_error(made.error().message, kExitFailure);
  }

  std::optional<ContactSheet> sheet;
  int frame_width = 0, frame_height = 0;
  auto make_sheet = [&](int w, int h) -> int {
    SheetLayout layout = layout_sheet(
        frames, w, h, int(varies.size()),
        args.columns > 0 ? args.columns : default_columns(varies, frames), args.cell_width);
    if (std::int64_t(layout.width) * layout.height > args.flags.scene.max_pixels)
      return report_error("the contact sheet would be " + std::to_string(layout.width) + "x" +
                              std::to_string(layout.height) + ", more than the limit of " +
                              std::to_string(args.flags.scene.max_pixels) +
                              " pixels (smaller --cell-width, or raise --max-pixels)",
                          kExitBadInput);
    SheetOptions options;
    if (!args.font.empty()) options.font = args.font;
    auto created = ContactSheet::create(layout, options);
    // A --font that does not load is the user's input; the default font failing is not.
    if (!created)
      return report_error(created.error().message,
                          args.font.empty() ? kExitFailure : kExitBadInput);
    sheet.emplace(std::move(created).value());
    frame_width = w, frame_height = h;
    return kExitOk;
  };
  auto add_to_sheet = [&](int k, const Image& stored) -> int {
    if (!sheet) {
      if (int code = make_sheet(stored.width, stored.height); code != kExitOk) return code;
    }
    if (stored.width != frame_width || stored.height != frame_height)
      return report_error("frame " + std::to_string(k) + " is " + std::to_string(stored.width) +
                              "x" + std::to_string(stored.height) + ", frame 0 " +
                              std::to_string(frame_width) + "x" + std::to_string(frame_height) +
                              ": a contact sheet needs frames of one size",
                          kExitBadInput);
    sheet->place(k, stored, labels_of(k));
    return kExitOk;
  };

  // The sheet's size is known before anything is rendered: refuse an oversized one at once.
  if (!args.output.empty() && !args.assemble)
    if (int code = make_sheet(int(overrides->width.value_or(first->image.width)),
                              int(overrides->height.value_or(first->image.height)));
        code != kExitOk)
      return code;

  Progress progress(args.progress, args.quiet, "frames");
  int to_render = shard.value().frames_of(frames), done = 0;
  progress.start(to_render);
  for (int k = 0; k < frames; ++k) {
    if (!shard.value().owns(k)) continue;
    std::filesystem::path frame_file =
        args.frames_dir.empty()
            ? std::filesystem::path()
            : std::filesystem::path(args.frames_dir) / frame_file_name(k, frames);
    Image stored;
    if (args.assemble) {
      auto read = read_png(frame_file);
      if (!read)
        return report_error("--assemble: " + read.error().message + " (has every shard finished?)",
                            kExitBadInput);
      stored = light_of_frame(std::move(read).value(), encoding);
    } else {
      auto prepared = prepare_render(
          args.flags, *source, false, edits_of(k),
          k == shard.value().index ? SceneFlags::Warnings::print : SceneFlags::Warnings::quiet);
      if (!prepared) return kExitBadInput;
      stored = as_stored(render(prepared->input()).color, encoding);
      if (!frame_file.empty()) {
        auto written = write_image(frame_file, stored, WriteOptions{.encoding = encoding});
        if (!written) return report_error(written.error().message, kExitFailure);
      }
    }
    if (!args.output.empty())
      if (int code = add_to_sheet(k, stored); code != kExitOk) return code;
    progress.update(++done, to_render, k);
  }
  progress.finish();

  if (!args.frames_dir.empty() && !args.assemble) {
    // Every shard writes the same list of all frames, so any of them may be the last.
    auto written = write_text_file(std::filesystem::path(args.frames_dir) / "sweep.json",
                                   manifest(varies, frames, source->name, encoding).dump(2) + "\n");
    if (!written) return report_error(written.error().message, kExitFailure);
  }
  if (sheet) {
    auto written = write_image(args.output, sheet->image(), WriteOptions{.encoding = encoding});
    if (!written) return report_error(written.error().message, kExitFailure);
  }
  if (!args.quiet) {
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string what;
    if (sheet)
      what = "wrote " + args.output + ": " + std::to_string(frames) + " cells, " +
             std::to_string(sheet->layout().columns) + " columns x " +
             std::to_string(sheet->layout().rows) + " rows";
    if (!args.frames_dir.empty() && !args.assemble)
      what += std::string(what.empty() ? "wrote " : "; ") + std::to_string(done) + " of " +
              std::to_string(frames) + " frames to " + args.frames_dir +
              (sharded ? " (shard " + args.shard + ")" : "");
    std::fprintf(stderr, "phong: %s, %.3f s\n", what.c_str(), seconds);
  }
  return kExitOk;
}

}  // namespace

void add_sweep_command(CLI::App& app, std::vector<Command>& commands) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "Render every combination of varied scene values into a labelled contact sheet.");
  args->flags.add(*sub);
  sub->add_option(
         "--vary", args->varies,
         "POINTER=FROM:TO:COUNT: COUNT values from FROM to TO (numbers or arrays); repeatable")
      ->allow_extra_args(false);
  sub->add_option("-o,--output", args->output, "the contact sheet, .png or .exr");
  sub->add_option("--frames", args->frames_dir,
                  "also write every frame to this folder, frame_NNNN.png");
  sub->add_option("--shard", args->shard,
                  "I/N: render only frames k with k % N == I (needs --frames)");
  sub->add_flag("--assemble", args->assemble,
                "make the sheet from the frames in --frames instead of rendering");
  sub->add_option("--max-frames", args->max_frames, "refuse sweeps with more frames")
      ->check(positive_whole_number())
      ->capture_default_str();
  sub->add_option("--columns", args->columns,
                  "cells per row of the sheet (default: the last --vary's count)")
      ->check(positive_whole_number());
  sub->add_option("--cell-width", args->cell_width,
                  "frames wider than this are shrunk on the sheet")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  sub->add_option("--font", args->font, "label font file (default: DejaVu Sans)");
  sub->add_flag("-q,--quiet", args->quiet, "no progress bar and no summary line");
  add_progress_option(*sub, args->progress);
  commands.push_back({sub, [args] { return run_sweep(*args); }});
}

}  // namespace phong::cli
