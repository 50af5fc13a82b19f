// Each subcommand registers itself on the CLI11 app and hands back what runs it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace phong::cli {

struct Command {
  CLI::App* app;
  std::function<int()> run;  // returns the exit code
};

void add_interpolation_commands(CLI::App& app, std::vector<Command>& commands);
void add_shade_command(CLI::App& app, std::vector<Command>& commands);
void add_render_command(CLI::App& app, std::vector<Command>& commands);
void add_explain_command(CLI::App& app, std::vector<Command>& commands);
void add_validate_command(CLI::App& app, std::vector<Command>& commands);
void add_compare_command(CLI::App& app, std::vector<Command>& commands);
void add_sweep_command(CLI::App& app, std::vector<Command>& commands);

}  // namespace phong::cli
