// libFuzzer target: Wavefront OBJ text (mtllib statements are not followed: the MTL reader has
// its own target).
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string name = "fuzz.obj";
  auto r = parse_obj({reinterpret_cast<const char*>(data), size}, name, std::nullopt,
                     fuzz::kFuzzMeshLimits);
  if (!r) {
    fuzz::check_error(r.error(), name);
    return 0;
  }
  fuzz::check_mesh(r.value().mesh, fuzz::kFuzzMeshLimits);
  fuzz::check_warnings(r.value().warnings);
  return 0;
}
