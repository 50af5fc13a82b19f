// phong: the command line. Parses arguments, runs one subcommand, maps failures to the exit
// codes of docs/cli.md (0 ok, 1 failure, 2 usage or bad input).
#include "argument_checks.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "phong/image/atomic_file.hpp"
#include "phong/lighting/kernel.hpp"
#include "process_memory.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  using namespace phong::cli;
  use_huge_page_heap();
  phong::remove_temporaries_on_signals();
  CLI::App app{"phong: the Phong lighting model, complete, checkable and fast."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "phong " PHONG_VERSION);
  app.footer("Environment: PHONG_SIMD=" + phong::simd_target_names() +
             " forces a SIMD target (default: the widest this processor runs).");
  std::vector<Command> commands;
  add_render_command(app, commands);
  add_explain_command(app, commands);
  add_validate_command(app, commands);
  add_sweep_command(app, commands);
  add_compare_command(app, commands);
  add_shade_command(app, commands);
  add_interpolation_commands(app, commands);

  if (auto unknown = unknown_command(app, argc, argv)) return report_error(*unknown, kExitBadInput);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::printf("%s", app.help("", CLI::AppFormatMode::All).c_str());
    return kExitOk;
  } catch (const CLI::CallForVersion&) {
    std::printf("phong 0.1.0\n");
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    // CLI11 exits 100-127 and prints several lines; phong prints one and exits 2.
    std::string what = e.what();
    return report_error(what + " (run with --help for usage)", kExitBadInput);
  }

  if (auto warning = unknown_simd_target()) report_warning(*warning);
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const std::exception& e) {
    return report_error(std::string("internal error: ") + e.what(), kExitFailure);
  }
  return kExitFailure;
}
