// Shared pieces of the command line: exit codes, vector arguments, number formatting, errors.
// The command line is the only part of phong that prints.
#pragma once

#include "phong/math/vec.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace phong::cli {

// Documented in docs/cli.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // anything that is not the user's input
inline constexpr int kExitBadInput = 2;    // usage errors and bad input files

using Json = nlohmann::ordered_json;

// "1,0" or "1,0,0": finite numbers separated by commas. Returns the reason on failure.
struct ParsedVector {
  std::vector<double> values;
  std::string error;
};
ParsedVector parse_vector(const std::string& text);

// Shortest text that reads back as the same float: 0.1f prints as 0.1, not 0.100000001.
// Doubles are shown rounded to float: the toolkit's double answers are exact to that.
std::string format(double x);
std::string format(const std::vector<double>& v);
template <FloatVector V>
std::string format(const V& v) {
  std::vector<double> values;
  for (std::size_t i = 0; i < V::kSize; ++i) values.push_back(v[i]);
  return format(values);
}

// The double whose shortest decimal form is the float's, so JSON shows 0.1 rather than
// 0.10000000149011612.
double tidy(double x);
Json to_json(const std::vector<double>& v);
template <FloatVector V>
Json to_json(const V& v) {
  Json out = Json::array();
  for (std::size_t i = 0; i < V::kSize; ++i) out.push_back(tidy(v[i]));
  return out;
}

// One line on stderr, "phong: message", and the exit code to return.
int report_error(const std::string& message, int exit_code);
void report_warning(const std::string& message);

}  // namespace phong::cli
