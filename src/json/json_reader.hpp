// Typed, range-checked reading of a parsed JSON document, reporting by JSON pointer.
// nlohmann-json accepts -5 as unsigned and keeps the last of duplicate keys; everything here
// checks type, finiteness and range itself and names the exact place on failure.
#pragma once

#include "phong/math/vec.hpp"
#include "phong/printable.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace phong::json_detail {

using Json = nlohmann::ordered_json;

// Thrown inside the loader only; load_scene turns it into an Error.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ReadContext {
  std::string source;  // file name, for messages
  std::vector<std::string>* warnings;
};

// Parses text, rejecting duplicate keys and reporting syntax errors as source:line:column.
Json parse_json_strictly(std::string_view text, const std::string& source);

std::string format_number(double x);
// Control characters as escapes: a message quoting a key or string from the file stays one line.
using phong::printable;
std::string child_pointer(const std::string& pointer, std::string_view key);
std::string child_pointer(const std::string& pointer, std::size_t index);

struct Range {
  double min, max;
  bool min_open = false;  // (min, ...] rather than [min, ...]
};

// An object being read: every key fetched is marked known; finish() warns about the others.
class ObjectReader {
 public:
  ObjectReader(const Json& value, std::string pointer, ReadContext& context);

  bool has(std::string_view key) const;
  const Json* get(std::string_view key);
  std::string pointer_of(std::string_view key) const { return child_pointer(pointer_, key); }
  const std::string& pointer() const { return pointer_; }

  std::optional<double> number(std::string_view key, Range range);
  std::optional<int> integer(std::string_view key, Range range);
  std::optional<bool> boolean(std::string_view key);
  std::optional<std::string> string(std::string_view key);
  std::optional<Vec3> vec3(std::string_view key);
  std::optional<Vec2> vec2(std::string_view key);
  std::optional<Color> color(std::string_view key);  // each channel >= 0, finite

  // Keys that are valid here but ignored in this case, warned about with a reason.
  void ignore(std::string_view key, std::string_view why);
  void finish();

  [[noreturn]] void fail(std::string_view key, const std::string& reason) const;
  [[noreturn]] void fail_here(const std::string& reason) const;
  [[noreturn]] void fail_at(const std::string& pointer, const std::string& reason) const;
  ReadContext& context() { return context_; }

 private:
  const Json& value_;
  std::string pointer_;
  ReadContext& context_;
  std::set<std::string, std::less<>> known_;
};

}  // namespace phong::json_detail
