// Prints a lighting breakdown as a table a student can check line by line (the JSON form is
// the report module's). Used by `phong shade` and `phong explain`.
#pragma once

#include "cli_support.hpp"
#include "phong/lighting/evaluate.hpp"

#include <span>

namespace phong::cli {

void print_options(const LightingOptions& o);
void print_breakdown(const LightingBreakdown& b, std::span<const Light> lights, const Material& m,
                     const LightingOptions& o);

}  // namespace phong::cli
