// Private to the report module: numbers and vectors as JSON values, tidied to their floats.
#pragma once

#include "phong/lighting/evaluate.hpp"
#include "phong/math/numbers.hpp"

#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <vector>

namespace phong::report {

using Json = nlohmann::ordered_json;

Json json_of(const std::vector<double>& v);

template <FloatVector V>
Json json_of(const V& v) {
  Json out = Json::array();
  for (std::size_t i = 0; i < V::kSize; ++i) out.push_back(tidy_number(v[i]));
  return out;
}

Json options_value(const LightingOptions& o);
Json breakdown_value(const LightingBreakdown& b, std::span<const Light> lights,
                     const LightingOptions& o);

inline std::string text_of(const Json& j, int indent) { return j.dump(indent); }

}  // namespace phong::report
