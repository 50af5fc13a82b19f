// The numbers of an OBJ's v, vt, vn and f lines, parsed quickly for the common spellings and
// exactly as text_scan.hpp's parse_float and parse_integer for every spelling: a token that is
// not plain digits ("1e-3", "+2", "nan", "0x1") is handed to them, so what is accepted, refused
// and the value read are theirs.
#pragma once

#include "text_scan.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

namespace phong::mesh_detail {

// Plain decimals, "-12.375", of at most 19 digits. parse_float rounds the decimal to the nearest
// double, then to float; here, when the digits are a whole number w <= 2^53 (exact as a double),
// w / 10^d (d <= 19 fraction digits: 10^d is exact as a double too) is one IEEE division of exact
// operands, so correctly rounded: the same double (Clinger's fast path), then the same float.
// Reads a plain decimal from p (before end) into value; the end of its digits, or nullptr when
// what starts at p is not one (the caller then reads it with parse_float).
inline const char* scan_plain_float(const char* p, const char* end, float& value) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,
                                      1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19};
  const bool negative = p != end && *p == '-';
  p += negative;
  std::uint64_t w = 0;
  int digits = 0, fraction = 0;
  for (; p != end && unsigned(*p - '0') < 10; ++p, ++digits) w = 10 * w + unsigned(*p - '0');
  if (digits == 0) return nullptr;
  if (p != end && *p == '.') {
    ++p;
    for (; p != end && unsigned(*p - '0') < 10; ++p, ++fraction) w = 10 * w + unsigned(*p - '0');
    if (fraction == 0) return nullptr;
    digits += fraction;
  }
  if (digits > 19 || w > (std::uint64_t(1) << 53)) return nullptr;
  const double magnitude = double(w) / kPow10[fraction];
  value = float(negative ? -magnitude : magnitude);
  return p;
}

inline std::optional<float> parse_obj_float(std::string_view s) {
  float value = 0;
  const char* end = s.data() + s.size();
  if (scan_plain_float(s.data(), end, value) == end) return value;
  return parse_float(s);
}

// Reads a plain integer, "-17" (at most 18 digits: no overflow), from p into value; the end of
// its digits, or nullptr when what starts at p is not one.
inline const char* scan_plain_integer(const char* p, const char* end, std::int64_t& value) {
  const bool negative = p != end && *p == '-';
  p += negative;
  const char* const first = p;
  std::uint64_t v = 0;
  for (; p != end && unsigned(*p - '0') < 10; ++p) v = 10 * v + unsigned(*p - '0');
  if (p == first || p - first > 18) return nullptr;
  value = negative ? -std::int64_t(v) : std::int64_t(v);
  return p;
}

inline std::optional<std::int64_t> parse_obj_integer(std::string_view s) {
  std::int64_t value = 0;
  const char* end = s.data() + s.size();
  if (scan_plain_integer(s.data(), end, value) == end) return value;
  return parse_integer(s);
}

}  // namespace phong::mesh_detail
