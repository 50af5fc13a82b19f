// std::from_chars for double and the shortest std::to_chars for float, for C++ libraries that
// lack them (emscripten 3.1.6's libc++): the model loaders parse numbers with the first, the
// report module prints them with the second. Same contracts as the standard's:
// from_chars as chars_format::general (no leading whitespace or '+', no hex prefix, correctly
// rounded by musl's strtod, ERANGE as result_out_of_range, reads only [first, last));
// to_chars the shortest text that reads back as the same float, fixed or scientific whichever
// is shorter (fixed on a tie).
#pragma once

#include <version>

#if defined(__cplusplus) && !defined(__cpp_lib_to_chars)
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

namespace std {

inline from_chars_result from_chars(const char* first, const char* last, double& value) {
  const char* p = first;
  if (p != last && *p == '-') ++p;
  bool digit_or_dot = p != last && ((*p >= '0' && *p <= '9') || *p == '.');
  bool word = p != last && (*p == 'i' || *p == 'I' || *p == 'n' || *p == 'N');
  if (!digit_or_dot && !word) return {first, errc::invalid_argument};
  // strtod would read "0x1p3" as hex; general format reads only the "0".
  if (p + 1 < last && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
    value = first[0] == '-' ? -0.0 : 0.0;
    return {p + 1, errc{}};
  }
  std::string text(first, last);  // strtod needs the terminating zero
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {first, errc::invalid_argument};
  const char* stop = first + (end - text.c_str());
  if (errno == ERANGE) return {stop, errc::result_out_of_range};
  value = v;
  return {stop, errc{}};
}

inline to_chars_result to_chars(char* first, char* last, float value) {
  std::string text;
  if (std::isnan(value)) {
    text = std::signbit(value) ? "-nan" : "nan";
  } else if (std::isinf(value)) {
    text = value < 0 ? "-inf" : "inf";
  } else if (value == 0) {
    text = std::signbit(value) ? "-0" : "0";
  } else {
    // The fewest significant digits that read back as value; printf rounds correctly, so it
    // is also the nearest such decimal, as the standard asks.
    char sci[32];
    for (int digits = 1; digits <= 9; ++digits) {
      std::snprintf(sci, sizeof sci, "%.*e", digits - 1, double(value));
      if (std::strtof(sci, nullptr) == value) break;
    }
    const char* p = sci;
    std::string sign;
    if (*p == '-') sign = "-", ++p;
    std::string mantissa;
    for (; *p && *p != 'e'; ++p)
      if (*p != '.') mantissa += *p;
    int exponent = std::atoi(p + 1);
    std::string scientific = sign + mantissa.substr(0, 1) +
                             (mantissa.size() > 1 ? "." + mantissa.substr(1) : "") + "e" +
                             (exponent < 0 ? "-" : "+") + (std::abs(exponent) < 10 ? "0" : "") +
                             std::to_string(std::abs(exponent));
    std::string fixed;
    int n = int(mantissa.size());
    if (exponent >= 0) {
      if (n <= exponent + 1) {
        // A whole number in fixed form is printed exactly (as printf's %.0f), not as the
        // shortest digits padded with zeros: 123456792, not 123456790.
        char whole[64];
        std::snprintf(whole, sizeof whole, "%.0f", std::fabs(double(value)));
        fixed = whole;
      } else {
        fixed = mantissa.substr(0, std::size_t(exponent + 1)) + "." +
                mantissa.substr(std::size_t(exponent + 1));
      }
    } else {
      fixed = "0." + std::string(std::size_t(-exponent - 1), '0') + mantissa;
    }
    fixed = sign + fixed;
    text = fixed.size() <= scientific.size() ? fixed : scientific;
  }
  if (last - first < std::ptrdiff_t(text.size())) return {last, errc::value_too_large};
  std::memcpy(first, text.data(), text.size());
  return {first + text.size(), errc{}};
}

}  // namespace std
#endif
