// phong lerp | inverse-lerp | barycentric: the interpolation toolkit, checkable by hand.
#include "cli_support.hpp"
#include "commands.hpp"
#include "phong/report/report.hpp"

#include <cstdio>
#include <memory>

namespace phong::cli {

namespace {

struct VectorArgs {
  std::vector<std::string> texts;
  bool json = false;
};

// Parses every argument as a vector of one shared dimension within [min_dim, max_dim].
std::optional<std::vector<std::vector<double>>> parse_all(const std::vector<std::string>& texts,
                                                          const std::vector<const char*>& names,
                                                          std::size_t min_dim,
                                                          std::size_t max_dim) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    ParsedVector p = parse_vector(texts[i]);
    if (!p.error.empty()) {
      report_error(std::string(names[i]) + ": " + p.error, kExitBadInput);
      return std::nullopt;
    }
    if (p.values.size() < min_dim || p.values.size() > max_dim) {
      report_error(std::string(names[i]) + ": \"" + texts[i] + "\" has " +
                       std::to_string(p.values.size()) + " components; expected " +
                       std::to_string(min_dim) + " to " + std::to_string(max_dim),
                   kExitBadInput);
      return std::nullopt;
    }
    if (!out.empty() && p.values.size() != out.front().size()) {
      report_error(std::string(names[i]) + ": \"" + texts[i] + "\" has " +
                       std::to_string(p.values.size()) + " components but " + names[0] + " has " +
                       std::to_string(out.front().size()),
                   kExitBadInput);
      return std::nullopt;
    }
    out.push_back(std::move(p.values));
  }
  return out;
}

void print_json(const std::string& text) { std::printf("%s\n", text.c_str()); }

int run_lerp(const VectorArgs& args) {
  auto ends = parse_all({args.texts[0], args.texts[1]}, {"X1", "X2"}, 1, 4);
  if (!ends) return kExitBadInput;
  auto alpha_parsed = parse_vector(args.texts[2]);
  if (!alpha_parsed.error.empty() || alpha_parsed.values.size() != 1)
    return report_error("ALPHA: \"" + args.texts[2] + "\" is not a single finite number",
                        kExitBadInput);
  double alpha = alpha_parsed.values[0];
  // The dimensions were checked with the arguments' own texts above.
  const std::vector<double> point =
      report::lerp_vectors((*ends)[0], (*ends)[1], alpha).value().point;
  if (args.json) {
    print_json(report::lerp_json({point}));
  } else {
    std::printf("x1 = %s, x2 = %s, alpha = %s\n", format((*ends)[0]).c_str(),
                format((*ends)[1]).c_str(), format(alpha).c_str());
    std::printf("lerp(x1, x2, alpha) = (1 - alpha) x1 + alpha x2 = %s\n", format(point).c_str());
    if (alpha < 0 || alpha > 1)
      std::printf("alpha is outside [0, 1]: this is linear extrapolation\n");
  }
  return kExitOk;
}

int run_inverse_lerp(const VectorArgs& args) {
  auto v = parse_all(args.texts, {"X1", "X2", "U"}, 1, 4);
  if (!v) return kExitBadInput;
  const report::InverseLerpAnswer a =
      report::inverse_lerp_vectors((*v)[0], (*v)[1], (*v)[2]).value();
  if (a.degeneracy != Degeneracy::none)
    report_warning(std::string(describe(a.degeneracy)) + ": alpha is taken as 0, closest as X1");
  if (args.json) {
    print_json(report::inverse_lerp_json(a));
  } else {
    std::printf("alpha = (u - x1).(x2 - x1) / |x2 - x1|^2 = %s\n", format(a.alpha).c_str());
    std::printf("closest point on the line: lerp(x1, x2, alpha) = %s\n", format(a.closest).c_str());
    std::printf("distance from u to the line: %s%s\n", format(a.distance).c_str(),
                a.distance > 0 ? " (u is off the line)" : " (u is on the line)");
  }
  return kExitOk;
}

int run_barycentric(const VectorArgs& args) {
  auto v = parse_all(args.texts, {"A", "B", "C", "P"}, 2, 3);
  if (!v) return kExitBadInput;
  const std::size_t dim = (*v)[0].size();
  const report::BarycentricAnswer b =
      report::barycentric_vectors((*v)[0], (*v)[1], (*v)[2], (*v)[3]).value();
  if (b.degeneracy != Degeneracy::none) report_warning(describe(b.degeneracy));
  if (args.json) {
    print_json(report::barycentric_json(b));
  } else {
    std::printf("barycentric coordinates (alpha, beta, gamma) = %s, sum 1\n",
                format(std::vector<double>(b.coords.begin(), b.coords.end())).c_str());
    std::printf("alpha A + beta B + gamma C = %s%s\n", format(b.point).c_str(),
                dim == 3 ? " (P projected onto the triangle's plane)" : "");
    std::printf("P is %s the triangle\n", b.inside ? "inside (or on an edge of)" : "outside");
  }
  return kExitOk;
}

void add_vector_command(CLI::App& app, std::vector<Command>& commands, const char* name,
                        const char* description, std::vector<const char*> positionals,
                        int (*run)(const VectorArgs&)) {
  auto args = std::make_shared<VectorArgs>();
  args->texts.resize(positionals.size());
  CLI::App* sub = app.add_subcommand(name, description);
  for (std::size_t i = 0; i < positionals.size(); ++i)
    sub->add_option(positionals[i], args->texts[i])->required();
  sub->add_flag("--json", args->json, "print a JSON object instead of text");
  commands.push_back({sub, [args, run] { return run(*args); }});
}

}  // namespace

void add_interpolation_commands(CLI::App& app, std::vector<Command>& commands) {
  add_vector_command(app, commands, "lerp",
                     "Linear interpolation (1-alpha) X1 + alpha X2; any alpha extrapolates. "
                     "Vectors are written 1,0 or 1,0,0.",
                     {"X1", "X2", "ALPHA"}, run_lerp);
  add_vector_command(app, commands, "inverse-lerp",
                     "The alpha with lerp(X1, X2, alpha) closest to U, and that closest point.",
                     {"X1", "X2", "U"}, run_inverse_lerp);
  add_vector_command(app, commands, "barycentric",
                     "Barycentric coordinates of P in triangle ABC, in 2D or 3D.",
                     {"A", "B", "C", "P"}, run_barycentric);
}

}  // namespace phong::cli
