// libFuzzer target: Wavefront MTL material libraries.
#include "promises.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::string name = "fuzz.mtl";
  auto r = parse_mtl({reinterpret_cast<const char*>(data), size}, name);
  if (!r) {
    fuzz::check_error(r.error(), name);
    return 0;
  }
  for (const MeshMaterial& m : r.value().materials) fuzz::check_material(m.material);
  fuzz::check_warnings(r.value().warnings);
  return 0;
}
