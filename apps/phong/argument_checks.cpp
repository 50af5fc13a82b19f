#include "argument_checks.hpp"

#include "phong/lighting/kernel.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string_view>
#include <vector>

namespace phong::cli {

namespace {

// Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

CLI::Validator positive_whole_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (error == std::errc() && stop == end && value >= 1) return "";
        if (error == std::errc::result_out_of_range && stop == end && text.front() != '-')
          return "";  // larger than 64 bits: CLI11's conversion says so in its own words
        return "\"" + text + "\" is not a whole number of 1 or more";
      },
      "INT>=1");
}

std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0') return std::nullopt;
  const std::string word = argv[1];
  std::string nearest;
  std::size_t nearest_distance = 3;  // more than two edits: no suggestion
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == word) return std::nullopt;
    const std::size_t d = edit_distance(word, sub->get_name());
    if (d < nearest_distance) nearest_distance = d, nearest = sub->get_name();
  }
  std::string message = "\"" + word + "\" is not a command";
  if (!nearest.empty()) message += " (did you mean " + nearest + "?)";
  return message + "; phong --help lists them";
}

std::optional<std::string> unknown_simd_target() {
  const char* value = std::getenv("PHONG_SIMD");
  if (!value || !*value || parse_simd_target(value)) return std::nullopt;
  return std::string("PHONG_SIMD=") + value + " names no SIMD target (" + simd_target_names(", ") +
         " or automatic): the widest this processor runs is used";
}

}  // namespace phong::cli
