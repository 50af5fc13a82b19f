// libFuzzer target: glTF 2.0 JSON (.gltf), or with PHONG_GLB the chunks of a .glb after its
// 12-byte header, which the target writes itself so that inputs reach the chunk reader. No
// folder is given: buffers and images come from data: URIs and the GLB's binary chunk only.
#include "promises.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  std::string bytes;
#ifdef PHONG_GLB
  const std::uint32_t length = std::uint32_t(12 + size);
  bytes = std::string("glTF\2\0\0\0", 8);
  for (int i = 0; i < 4; ++i) bytes += char(length >> (8 * i) & 0xff);
  const std::string name = "fuzz.glb";
#else
  const std::string name = "fuzz.gltf";
#endif
  bytes.append(reinterpret_cast<const char*>(data), size);
  auto r = parse_gltf(bytes, name, std::nullopt, fuzz::kFuzzMeshLimits);
  if (!r) {
    fuzz::check_error(r.error(), name);
    return 0;
  }
  fuzz::check_mesh(r.value().mesh, fuzz::kFuzzMeshLimits);
  fuzz::check_warnings(r.value().warnings);
  for (const ModelLight& l : r.value().lights)
    fuzz::require(!find_light_problem(l.light), "a model's light passes find_light_problem");
  return 0;
}
