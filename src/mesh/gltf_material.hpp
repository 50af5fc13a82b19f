// glTF materials, textures and KHR_lights_punctual lights read into the Phong model's terms.
#pragma once

#include "gltf_document.hpp"

#include <optional>
#include <string>
#include <vector>

namespace phong::gltf_detail {

// The file's materials made into MeshMaterials as primitives name them: each once, in the order
// first used; a primitive without a material gets phong's default model material.
class MaterialMapper {
 public:
  // Warnings go to the document's (Document::warn), with their JSON pointers.
  MaterialMapper(const Document& doc, const MeshLimits& limits) : doc_(doc), limits_(limits) {}

  // The index into materials of the file's material (or the default), added on first use.
  std::uint32_t slot_of(std::optional<std::size_t> material, std::vector<MeshMaterial>& materials);

 private:
  const Document& doc_;
  const MeshLimits& limits_;
  std::vector<std::optional<std::uint32_t>> slots_;
  std::optional<std::uint32_t> default_slot_;

  MeshMaterial read_material(std::size_t index);
  // encoding: srgb for the colour textures (base colour, emissive), linear for data (normals).
  std::optional<TextureMapRef> read_texture(const Json& info, const std::string& pointer,
                                            ColorEncoding encoding);
};

// A light of /extensions/KHR_lights_punctual/lights: its colour x intensity / pi as the Phong
// model's I_d and I_s (docs/lighting.md), inverse-square attenuation within its range, a spot's
// cones; position and direction are the caller's, from the node.
ModelLight read_punctual_light(const Document& doc, const Json& light, const std::string& pointer);

}  // namespace phong::gltf_detail
