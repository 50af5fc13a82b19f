// Checks of the command line's arguments that CLI11 has no words for, or the wrong ones: whole
// numbers of 1 or more, a mistyped command, an environment variable that names nothing.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace phong::cli {

// A whole number of 1 or more; the message quotes what was given: "0" is not a whole number of
// 1 or more (CLI11's own printed its range up to DBL_MAX, 309 digits).
CLI::Validator positive_whole_number();

// When argv[1] is a word that names no command of `app`: the one line that says so, with the
// nearest command's name when one is at most two edits away ("rendr": render).
std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv);

// When PHONG_SIMD is set to a name that is no SIMD target: the warning that says which are.
std::optional<std::string> unknown_simd_target();

}  // namespace phong::cli
