// Numbers as phong shows them to people: the shortest decimal text that reads back as the same
// float (0.1f is "0.1", not "0.100000001"). Doubles are shown rounded to float: the toolkit's
// double answers are exact to that, and the lighting is computed in float.
#pragma once

#include "phong/math/vec.hpp"

#include <string>
#include <vector>

namespace phong {

std::string format_number(double x);
std::string format_numbers(const std::vector<double>& v);  // "(1, 0.5, 2)"

template <FloatVector V>
std::string format_numbers(const V& v) {
  std::vector<double> values;
  for (std::size_t i = 0; i < V::kSize; ++i) values.push_back(v[i]);
  return format_numbers(values);
}

// The double whose shortest decimal form is the float's, so JSON shows 0.1 rather than
// 0.10000000149011612. Infinities and NaN pass through.
double tidy_number(double x);

}  // namespace phong
