// libFuzzer target: PLY in one body format, chosen at compile time (PHONG_PLY_FORMAT is
// "ascii", "binary_little_endian" or "binary_big_endian"). The input is everything after the
// "ply" and "format" lines, so every input exercises that format's body reader.
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string name = "fuzz.ply";
  std::string file = "ply\nformat " PHONG_PLY_FORMAT " 1.0\n";
  file.append(reinterpret_cast<const char*>(data), size);
  auto r = parse_ply(file, name, fuzz::kFuzzMeshLimits);
  if (!r) {
    fuzz::check_error(r.error(), name);
    return 0;
  }
  fuzz::check_mesh(r.value().mesh, fuzz::kFuzzMeshLimits);
  fuzz::check_warnings(r.value().warnings);
  return 0;
}
