// Shared pieces of the command line: exit codes, vector arguments, number formatting, errors.
// The command line is the only part of phong that prints.
#pragma once

#include "phong/math/numbers.hpp"
#include "phong/math/vec.hpp"
#include "phong/result.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phong::cli {

// Documented in docs/cli.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // anything that is not the user's input
inline constexpr int kExitBadInput = 2;  // usage errors and bad input files

using Json = nlohmann::ordered_json;

// "1,0" or "1,0,0": finite numbers separated by commas. Returns the reason on failure.
struct ParsedVector {
  std::vector<double> values;
  std::string error;
};
ParsedVector parse_vector(const std::string& text);

// Numbers as phong shows them (the report module's shortest float text).
inline std::string format(double x) { return format_number(x); }
inline std::string format(const std::vector<double>& v) { return format_numbers(v); }
template <FloatVector V>
std::string format(const V& v) {
  return format_numbers(v);
}

// One line on stderr, "phong: message", and the exit code to return.
int report_error(const std::string& message, int exit_code);
void report_warning(const std::string& message);

// What is wrong with `-o OUTPUT` for an image, found before any rendering (which can take
// minutes): not .png, .exr or .jpg, or a folder that does not exist or takes no new files. The one
// line to report, or nothing.
std::optional<std::string> output_image_problem(const std::string& output);

// Writes text to a temporary file beside path and renames it over path, so a failed run never
// leaves half a file (as the image writers do).
Result<bool> write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace phong::cli
