// libFuzzer target: STL, ascii and binary (told apart by size, so both come from one input).
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string name = "fuzz.stl";
  auto r = parse_stl({reinterpret_cast<const char*>(data), size}, name, fuzz::kFuzzMeshLimits);
  if (!r) {
    fuzz::check_error(r.error(), name);
    return 0;
  }
  fuzz::check_mesh(r.value().mesh, fuzz::kFuzzMeshLimits);
  fuzz::check_warnings(r.value().warnings);
  return 0;
}
