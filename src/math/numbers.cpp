#include "phong/math/numbers.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace phong {

std::string format_number(double x) {
  float shown = float(x);
  if (shown == 0) shown = 0;  // no "-0" in tables meant for people
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, shown);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string format_numbers(const std::vector<double>& v) {
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format_number(v[i]);
  return out + ")";
}

double tidy_number(double x) {
  if (!std::isfinite(x)) return x;
  return std::strtod(format_number(x).c_str(), nullptr);
}

}  // namespace phong
