// The transfer function, and the 8-bit encoding decided by level boundaries: level k + 1 begins
// where the exact encoding reaches (k + 0.5) / 255, so rounding the encoded value to the nearest
// level is counting the boundaries at or below the linear value. A table indexed by the value's
// first bits gives the level at the start of its bucket, and the boundaries decide from there
// (at most two steps: the steepest part of the curve, 12.92 x 255 levels per unit, crosses less
// than one level per bucket of 1/4096).
#include "phong/math/srgb.hpp"

#include <cmath>

namespace phong {
namespace {

double decode(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }

double encode(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

constexpr int kBuckets = 4096;

struct EncodeTables {
  // boundary[k]: the least float whose level is k + 1 (k = 0..254); boundary[255] beyond 1.
  std::array<float, 256> boundary{};
  std::array<std::uint8_t, kBuckets + 1> level_at_bucket{};

  EncodeTables() {
    for (int k = 0; k < 255; ++k) {
      const double exact = decode((k + 0.5) / 255.0);
      float f = float(exact);
      if (double(f) < exact) f = std::nextafter(f, 2.0f);
      boundary[std::size_t(k)] = f;
    }
    boundary[255] = 2.0f;
    int level = 0;
    for (int b = 0; b <= kBuckets; ++b) {
      const float start = float(b) / float(kBuckets);
      while (level < 255 && start >= boundary[std::size_t(level)]) ++level;
      level_at_bucket[std::size_t(b)] = std::uint8_t(level);
    }
  }
};

const EncodeTables& encode_tables() {
  static const EncodeTables tables;
  return tables;
}

std::uint8_t level_of(const EncodeTables& t, float v) {
  if (!(v > 0.0f)) return 0;  // NaN too
  if (v >= 1.0f) return 255;
  // float(b) / kBuckets <= v: the bucket's starting level is at most v's.
  int level = t.level_at_bucket[std::size_t(v * float(kBuckets))];
  while (v >= t.boundary[std::size_t(level)]) ++level;
  return std::uint8_t(level);
}

}  // namespace

float srgb_decode(float encoded) {
  const double e = encoded > 0.0f ? (encoded < 1.0f ? double(encoded) : 1.0) : 0.0;
  return float(decode(e));
}

float srgb_encode(float linear) {
  const double v = linear > 0.0f ? (linear < 1.0f ? double(linear) : 1.0) : 0.0;
  return float(encode(v));
}

const std::array<float, 256>& srgb8_decoded() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int k = 0; k < 256; ++k) t[std::size_t(k)] = float(decode(k / 255.0));
    return t;
  }();
  return table;
}

std::uint8_t srgb8_of_linear(float v) { return level_of(encode_tables(), v); }

void to_srgb8(const float* in, std::uint8_t* out, std::size_t n) {
  const EncodeTables& tables = encode_tables();
  for (std::size_t i = 0; i < n; ++i) out[i] = level_of(tables, in[i]);
}

}  // namespace phong
