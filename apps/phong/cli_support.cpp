#include "cli_support.hpp"

#include "phong/image/atomic_file.hpp"
#include "phong/image/image.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace phong::cli {

ParsedVector parse_vector(const std::string& text) {
  ParsedVector out;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // from_chars rejects a leading '+', which people write; accept it.
    std::string_view digits = part;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
      out.error = "\"" + text + "\" is not a comma-separated list of numbers (component " +
                  std::to_string(out.values.size() + 1) + " is \"" + part + "\")";
      return out;
    }
    if (!std::isfinite(value)) {
      out.error =
          "\"" + text + "\": component " + std::to_string(out.values.size() + 1) + " is not finite";
      return out;
    }
    out.values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int report_error(const std::string& message, int exit_code) {
  std::fprintf(stderr, "phong: %s\n", message.c_str());
  return exit_code;
}

std::optional<std::string> output_image_problem(const std::string& output) {
  if (!is_supported_image_path(output))
    return "-o: \"" + output + "\" must end in .png, .exr or .jpg";
  if (auto refused = folder_refuses_files(output))
    return "-o: cannot write \"" + output + "\": " + *refused;
  return std::nullopt;
}

void report_warning(const std::string& message) {
  std::fprintf(stderr, "phong: warning: %s\n", message.c_str());
}

Result<bool> write_text_file(const std::filesystem::path& path, const std::string& text) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  return write_atomically(path, std::span(bytes, text.size()));
}

}  // namespace phong::cli
