#include "json_reader.hpp"

#include <cmath>
#include <sstream>

namespace phong::json_detail {

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

namespace {

std::string describe_range(Range r) {
  return std::string(r.min_open ? "(" : "[") + format_number(r.min) + ", " + format_number(r.max) +
         "]";
}

const char* type_name(const Json& v) { return v.type_name(); }

// Line and column (both from 1) of a byte offset, for syntax errors.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return {line, column};
}

// Tracks where the parser is, so a duplicate key can be named by its JSON pointer.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& source) : source_(source) {}

  bool operator()(int, Json::parse_event_t event, Json& parsed) {
    using Event = Json::parse_event_t;
    switch (event) {
      case Event::object_start: path_levels_.push_back({true, {}, {}, 0}); break;
      case Event::array_start: path_levels_.push_back({false, {}, {}, 0}); break;
      case Event::key: {
        PathLevel& top = path_levels_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw InputError(source_ + " " + pointer() + ": duplicate key \"" + top.key + "\"");
        break;
      }
      case Event::object_end:
      case Event::array_end:
        path_levels_.pop_back();
        element_done();
        break;
      case Event::value: element_done(); break;
    }
    return true;
  }

 private:
  struct PathLevel {
    bool is_object;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };

  void element_done() {
    if (!path_levels_.empty() && !path_levels_.back().is_object) ++path_levels_.back().index;
  }

  std::string pointer() const {
    std::string p;
    for (const PathLevel& f : path_levels_)
      p = f.is_object ? child_pointer(p, f.key) : child_pointer(p, f.index);
    return p;
  }

  const std::string& source_;
  std::vector<PathLevel> path_levels_;
};

}  // namespace

Json parse_json_strictly(std::string_view text, const std::string& source) {
  try {
    DuplicateKeyCheck check(source);
    return Json::parse(text, std::ref(check));
  } catch (const Json::parse_error& e) {
    auto [line, column] = line_column(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string what = e.what();
    // nlohmann's message repeats the position; keep only its reason.
    auto colon = what.rfind(": ");
    std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
    throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": invalid JSON: " + reason);
  } catch (const Json::exception& e) {
    // out_of_range for 1e999 and similar: not a syntax error, but still bad input.
    throw InputError(source + ": invalid JSON: " + e.what());
  }
}

std::string child_pointer(const std::string& pointer, std::string_view key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return pointer + "/" + escaped;
}

std::string child_pointer(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

ObjectReader::ObjectReader(const Json& value, std::string pointer, ReadContext& context)
    : value_(value), pointer_(std::move(pointer)), context_(context) {
  if (!value_.is_object()) fail_here(std::string("expected an object, found ") + type_name(value_));
}

bool ObjectReader::has(std::string_view key) const { return value_.contains(key); }

const Json* ObjectReader::get(std::string_view key) {
  auto it = value_.find(key);
  if (it == value_.end()) return nullptr;
  known_.emplace(key);
  return &*it;
}

void ObjectReader::fail(std::string_view key, const std::string& reason) const {
  fail_at(pointer_of(key), reason);
}

void ObjectReader::fail_at(const std::string& pointer, const std::string& reason) const {
  throw InputError(context_.source + " " + pointer + ": " + reason);
}

void ObjectReader::fail_here(const std::string& reason) const {
  throw InputError(context_.source + " " + (pointer_.empty() ? "/" : pointer_) + ": " + reason);
}

std::optional<double> ObjectReader::number(std::string_view key, Range range) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_number()) fail(key, std::string("expected a number, found ") + type_name(*v));
  double x = v->get<double>();
  if (!std::isfinite(x)) fail(key, "is not a finite number");
  bool below = range.min_open ? !(x > range.min) : !(x >= range.min);
  if (below || !(x <= range.max))
    fail(key, format_number(x) + " is outside " + describe_range(range));
  return x;
}

std::optional<int> ObjectReader::integer(std::string_view key, Range range) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_number()) fail(key, std::string("expected an integer, found ") + type_name(*v));
  double x = v->get<double>();
  if (!std::isfinite(x) || x != std::floor(x)) fail(key, format_number(x) + " is not an integer");
  if (x < range.min || x > range.max)
    fail(key, format_number(x) + " is outside " + describe_range(range));
  return int(x);
}

std::optional<bool> ObjectReader::boolean(std::string_view key) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_boolean()) fail(key, std::string("expected true or false, found ") + type_name(*v));
  return v->get<bool>();
}

std::optional<std::string> ObjectReader::string(std::string_view key) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_string()) fail(key, std::string("expected a string, found ") + type_name(*v));
  return v->get<std::string>();
}

namespace {

// An array of V::kSize finite floats.
template <class V>
V read_numbers(const ObjectReader& reader, std::string_view key, const Json& v) {
  constexpr std::size_t n = V::kSize;
  if (!v.is_array() || v.size() != n)
    reader.fail(key, "expected an array of " + std::to_string(n) + " numbers, found " +
                         (v.is_array() ? "an array of " + std::to_string(v.size())
                                       : std::string(type_name(v))));
  V out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].is_number())
      reader.fail_at(child_pointer(reader.pointer_of(key), i),
                     std::string("expected a number, found ") + type_name(v[i]));
    double x = v[i].get<double>();
    if (!std::isfinite(x) || std::abs(x) > 3.4e38)
      reader.fail_at(child_pointer(reader.pointer_of(key), i), "is not a finite float");
    out[i] = float(x);
  }
  return out;
}

}  // namespace

std::optional<Vec3> ObjectReader::vec3(std::string_view key) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  return read_numbers<Vec3>(*this, key, *v);
}

std::optional<Vec2> ObjectReader::vec2(std::string_view key) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  return read_numbers<Vec2>(*this, key, *v);
}

std::optional<Color> ObjectReader::color(std::string_view key) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  // A single number is grey, as MTL means it.
  if (v->is_number()) {
    double x = v->get<double>();
    // 3.4e38 is about the largest float: beyond it the colour would become infinite.
    if (!(x >= 0) || !(x <= 3.4e38))
      fail(key, format_number(x) + " is not a colour value in [0, 3.4e38]");
    return splat<Color>(float(x));
  }
  Color c = read_numbers<Color>(*this, key, *v);
  for (std::size_t i = 0; i < 3; ++i)
    if (c[i] < 0) fail_at(child_pointer(pointer_of(key), i), format_number(c[i]) + " is negative");
  return c;
}

void ObjectReader::ignore(std::string_view key, std::string_view why) {
  if (get(key))
    context_.warnings->push_back(context_.source + " " + pointer_of(key) + ": ignored, " +
                                 std::string(why));
}

void ObjectReader::finish() {
  for (const auto& [key, _] : value_.items())
    if (!known_.contains(key))
      context_.warnings->push_back(context_.source + " " + pointer_of(key) +
                                   ": unknown key, ignored");
}

}  // namespace phong::json_detail
