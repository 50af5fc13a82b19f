// A glTF 2.0 asset's JSON and buffers, and its accessors read into plain arrays: every
// buffer view and accessor is checked against the bytes it names before one byte is read.
// Errors are json_detail::InputError "file /accessors/3/count: reason".
#pragma once

#include "json_reader.hpp"
#include "phong/mesh/load.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong::gltf_detail {

using json_detail::InputError;
using json_detail::Json;

struct Document {
  std::string name;  // the file, for messages
  std::optional<std::filesystem::path> folder;
  Json root;
  std::vector<std::vector<std::uint8_t>> buffers;  // /buffers/i, exactly byteLength bytes each
  std::vector<std::string>* warnings = nullptr;
  ModelPathPolicy paths;  // where the URIs of files beside the asset may lead

  [[noreturn]] void fail(const std::string& pointer, const std::string& reason) const;
  void warn(const std::string& pointer, const std::string& reason) const;
};

// Parses .gltf text or a .glb container (told apart by the magic "glTF") and reads its buffers:
// the GLB's BIN chunk, data: URIs (base64) and files the URIs name (percent-decoded, resolved
// as every path inside a model file is: model_paths.hpp). Only asset.version 2.x is read.
Document read_document(std::string_view data, const std::string& name,
                       const std::optional<std::filesystem::path>& folder, const MeshLimits& limits,
                       std::vector<std::string>& warnings);

// /<array>/<index> of the root, checked to exist and be an object; pointer of the reference
// for the message ("/meshes/0/primitives/0/indices: 7 is not an index of /accessors (5)").
const Json& element(const Document& doc, std::string_view array, const Json& index,
                    const std::string& pointer);
std::size_t index_of(const Document& doc, std::string_view array, const Json& index,
                     const std::string& pointer);
// The number of elements of a root array (0 when absent), checked to be an array.
std::size_t count_of(const Document& doc, std::string_view array);

// object[key], or a null value when absent (or object is not an object).
const Json& member(const Json& object, std::string_view key);

// A checked, finite, non-negative integer of an object, or fallback when absent.
std::uint64_t unsigned_of(const Document& doc, const Json& object, const std::string& pointer,
                          std::string_view key, std::optional<std::uint64_t> fallback,
                          std::uint64_t max = std::uint64_t(1) << 53);
// A finite number, or fallback when absent.
double number_of(const Document& doc, const Json& object, const std::string& pointer,
                 std::string_view key, double fallback);
// An array of n finite numbers, or fallback when absent.
std::vector<double> numbers_of(const Document& doc, const Json& object, const std::string& pointer,
                               std::string_view key, std::size_t n, std::vector<double> fallback);
std::optional<std::string> string_of(const Document& doc, const Json& object,
                                     const std::string& pointer, std::string_view key);
// An object's "name", or fallback when it has none or one that is not a string (read_document
// warns about those once).
std::string name_of(const Json& object, const std::string& fallback);

// An accessor's elements as floats, components per element (SCALAR 1 ... VEC4 4, MAT4 16):
// normalized integers mapped to [0, 1] or [-1, 1] as the spec says, other integers as their
// values; sparse substitutions applied; every value finite (an infinity is an error naming the
// accessor). max_count bounds what an accessor may make this allocate.
struct FloatAccessor {
  std::vector<float> values;
  int components = 0;
  std::size_t count = 0;
};
FloatAccessor read_floats(const Document& doc, std::size_t accessor, std::size_t max_count);

// An index accessor (SCALAR, unsigned byte, short or int, not normalized) as 32-bit indices.
std::vector<std::uint32_t> read_indices(const Document& doc, std::size_t accessor,
                                        std::size_t max_count);

// The bytes of a buffer view, checked against its buffer (an image stored in the asset).
std::span<const std::uint8_t> buffer_view_bytes(const Document& doc, std::size_t view);

// The bytes a URI names: a data: URI decoded, or a file beside the asset (error if none).
std::vector<std::uint8_t> read_uri(const Document& doc, const std::string& uri,
                                   const std::string& pointer, const MeshLimits& limits);
// The file a relative URI names, percent-decoded and resolved against the asset's folder under
// the document's path policy.
std::filesystem::path path_of_uri(const Document& doc, const std::string& uri,
                                  const std::string& pointer);
bool is_data_uri(std::string_view uri);

}  // namespace phong::gltf_detail
