#include "cli_support.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace phong::cli {

ParsedVector parse_vector(const std::string& text) {
  ParsedVector out;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    std::string part = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                     : comma - start);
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
      out.error = "\"" + text + "\": component " + std::to_string(out.values.size() + 1) +
                  " is not finite";
      return out;
    }
    out.values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string format(double x) {
  float shown = float(x);
  if (shown == 0) shown = 0;  // no "-0" in tables meant for people
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, shown);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string format(const std::vector<double>& v) {
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format(v[i]);
  return out + ")";
}

double tidy(double x) {
  if (!std::isfinite(x)) return double(x);
  return std::strtod(format(x).c_str(), nullptr);
}

Json to_json(const std::vector<double>& v) {
  Json out = Json::array();
  for (double x : v) out.push_back(tidy(x));
  return out;
}

int report_error(const std::string& message, int exit_code) {
  std::fprintf(stderr, "phong: %s\n", message.c_str());
  return exit_code;
}

void report_warning(const std::string& message) {
  std::fprintf(stderr, "phong: warning: %s\n", message.c_str());
}

}  // namespace phong::cli
