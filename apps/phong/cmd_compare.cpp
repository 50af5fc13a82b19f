// phong compare: two 8-bit PNGs side by side, as the OpenGL conformance test judges them.
#include "cli_support.hpp"
#include "commands.hpp"
#include "phong/image/compare.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

namespace phong::cli {

namespace {

struct CompareArgs {
  std::string a, b, diff, background;
  double max_coverage_mismatch = 0.001, min_within_one = 0.999;
  int max_difference = 3;
  bool json = false;
};

int run_compare(const CompareArgs& args) {
  auto a = read_png(args.a);
  if (!a) return report_error(a.error().message, kExitBadInput);
  auto b = read_png(args.b);
  if (!b) return report_error(b.error().message, kExitBadInput);
  if (a.value().width != b.value().width || a.value().height != b.value().height)
    return report_error(args.a + " is " + std::to_string(a.value().width) + "x" +
                            std::to_string(a.value().height) + " but " + args.b + " is " +
                            std::to_string(b.value().width) + "x" +
                            std::to_string(b.value().height),
                        kExitBadInput);
  std::optional<Color> background;
  if (!args.background.empty()) {
    ParsedVector v = parse_vector(args.background);
    if (!v.error.empty() || v.values.size() != 3)
      return report_error("--background: needs r,g,b", kExitBadInput);
    background = Color{float(v.values[0]), float(v.values[1]), float(v.values[2])};
  }
  ImageComparison r = compare_images(a.value(), b.value(), background);
  if (!args.diff.empty()) {
    auto written = write_png(args.diff, r.difference);
    if (!written) return report_error(written.error().message, kExitFailure);
  }
  bool pass = r.coverage_mismatch_share() <= args.max_coverage_mismatch &&
              r.within_one_share() >= args.min_within_one &&
              r.largest_difference <= args.max_difference;
  if (args.json) {
    Json j{{"pixels", r.pixels},
           {"coverage_mismatch", r.coverage_mismatch},
           {"coverage_mismatch_share", r.coverage_mismatch_share()},
           {"both_covered", r.both_covered},
           {"within_one_share", r.within_one_share()},
           {"largest_difference", r.largest_difference},
           {"pass", pass}};
    j["psnr_db"] = std::isinf(r.psnr_db) ? Json(nullptr) : Json(r.psnr_db);
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("coverage mismatch: %zu of %zu pixels (%.4f%%)\n", r.coverage_mismatch, r.pixels,
                100 * r.coverage_mismatch_share());
    std::printf("within 1/255 where both cover: %.4f%% of %zu\n", 100 * r.within_one_share(),
                r.both_covered);
    std::printf("largest difference: %d/255\n", r.largest_difference);
    if (std::isinf(r.psnr_db))
      std::printf("PSNR: infinite (identical)\n");
    else
      std::printf("PSNR: %.2f dB\n", r.psnr_db);
    std::printf("%s\n", pass ? "pass" : "FAIL");
  }
  return pass ? kExitOk : kExitFailure;
}

}  // namespace

void add_compare_command(CLI::App& app, std::vector<Command>& commands) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Compare two PNGs: coverage, agreement within 1/255, largest difference, PSNR.");
  sub->add_option("A", args->a, "first image (PNG)")->required();
  sub->add_option("B", args->b, "second image (PNG)")->required();
  sub->add_option("--diff", args->diff, "write |A - B| x 16 as a PNG");
  sub->add_option("--background", args->background,
                  "r,g,b of the background, to count coverage (default: every pixel covered)");
  sub->add_option("--max-coverage-mismatch", args->max_coverage_mismatch,
                  "largest share of pixels covered in only one image")
      ->capture_default_str();
  sub->add_option("--min-within-one", args->min_within_one,
                  "smallest share of both-covered pixels within 1/255")
      ->capture_default_str();
  sub->add_option("--max-difference", args->max_difference, "largest difference allowed, in 1/255")
      ->capture_default_str();
  sub->add_flag("--json", args->json, "print a JSON object");
  commands.push_back({sub, [args] { return run_compare(*args); }});
}

}  // namespace phong::cli
