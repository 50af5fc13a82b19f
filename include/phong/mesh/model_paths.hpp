// The one rule for the paths inside model files (an OBJ's mtllib, MTL texture maps, glTF
// buffer and image URIs): how the text a file writes becomes a path, and where it may lead
// (ModelPathPolicy, phong/mesh/load.hpp): the loaders' rule, and the scene files' under --confine.
#pragma once

#include "phong/mesh/load.hpp"
#include "phong/result.hpp"

#include <filesystem>
#include <optional>
#include <string_view>

namespace phong {

// The path `referenced` (as the model file writes it, already URI-decoded for glTF) names,
// against `folder`, the folder of the file that names it. Backslashes are folder separators
// (Windows exporters write ".\SpiderTex.jpg"). Whether the file exists is the caller's to
// check. With policy.confine, a path that resolves outside it (through "..", an absolute path
// or a symlink) is an Error naming the path; the path returned is then the resolved one, so
// the file opened is the file checked. The Error's message has no place: the caller prefixes
// its "file:line:column".
Result<std::filesystem::path> resolve_model_reference(const std::filesystem::path& folder,
                                                      std::string_view referenced,
                                                      const ModelPathPolicy& policy);

// Why a model file named on the command line or by a scene may not be read under policy
// (naming it), or nothing when it may.
std::optional<Error> refuse_model_file(const std::filesystem::path& path,
                                       const ModelPathPolicy& policy);

}  // namespace phong
