// libFuzzer target: the command line's vector parser ("1,0,0", apps/phong/cli_support.cpp).
#include "cli_support.hpp"
#include "promises.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string text(reinterpret_cast<const char*>(data), size);
  cli::ParsedVector v = cli::parse_vector(text);
  if (!v.error.empty()) return 0;
  const auto commas = std::size_t(std::count(text.begin(), text.end(), ','));
  fuzz::require(v.values.size() == commas + 1, "one value per comma-separated part");
  for (double x : v.values) fuzz::require(std::isfinite(x), "every value is finite");
  return 0;
}
