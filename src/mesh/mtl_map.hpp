// The texture-map statements of a Wavefront material library ("map_Kd -s 2 2 -clamp on
// .\wood.jpg"): their options and image path, as real files write them.
#pragma once

#include "phong/mesh/load.hpp"
#include "phong/mesh/mesh.hpp"
#include "text_scan.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phong::mesh_detail {

// The map a statement names, or why it names none (a warning: the material keeps its colour).
// unapplied: the options read but not applied (-blendu, -bm, -mm, ...), for a warning each.
struct MapStatement {
  std::optional<TextureMapRef> map;
  std::optional<std::string> problem;
  std::vector<std::string> unapplied;
};

// s is past the statement's keyword. The image path is resolved against `folder`, the
// library's own, by resolve_model_reference; a path the policy refuses throws ParseError
// (the model is refused, not drawn without the map).
MapStatement read_map_statement(LineScanner& s, const std::filesystem::path& folder,
                                const ModelPathPolicy& paths, const std::string& where);

}  // namespace phong::mesh_detail
