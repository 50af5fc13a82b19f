// MTL map statements (mtl_map.hpp). The options are those of the MTL specification (Wavefront's
// "mtl" format, Alias|Wavefront Advanced Visualizer manual, appendix B1).
#include "mtl_map.hpp"

#include "phong/mesh/model_paths.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace phong::mesh_detail {

namespace {

struct OptionShape {
  std::string_view name;
  int min_values, max_values;  // how many values follow it
  bool applied;
};

// -s, -o and -clamp change where and how the map is sampled, -bm a normal map's strength; the
// others are read and skipped.
constexpr std::array<OptionShape, 12> kOptions{{{"-s", 1, 3, true},
                                                {"-o", 1, 3, true},
                                                {"-clamp", 1, 1, true},
                                                {"-blendu", 1, 1, false},
                                                {"-blendv", 1, 1, false},
                                                {"-bm", 1, 1, true},
                                                {"-boost", 1, 1, false},
                                                {"-cc", 1, 1, false},
                                                {"-mm", 2, 2, false},
                                                {"-t", 1, 3, false},
                                                {"-texres", 1, 1, false},
                                                {"-imfchan", 1, 1, false}}};

}  // namespace

MapStatement read_map_statement(LineScanner& s, const std::filesystem::path& folder,
                                const ModelPathPolicy& paths, const std::string& where) {
  MapStatement out;
  TextureMapRef map;
  map.where = where;
  for (;;) {
    LineScanner before = s;
    Token t = s.next();
    if (t.empty()) {
      out.problem = where + ": the map names no image";
      return out;
    }
    if (t.text.front() != '-' || t.text.size() < 2) {
      s = before;
      break;
    }
    const auto shape = std::find_if(kOptions.begin(), kOptions.end(),
                                    [&](const OptionShape& o) { return o.name == t.text; });
    if (shape == kOptions.end()) {
      out.problem = where + ":" + std::to_string(t.column) + ": unknown map option \"" +
                    std::string(t.text) + "\"; the map is not used";
      return out;
    }
    std::vector<Token> values;
    while (int(values.size()) < shape->max_values) {
      LineScanner probe = s;
      Token v = probe.next();
      const bool number = !v.empty() && parse_float(v.text).has_value();
      const bool word = shape->name == "-clamp" || shape->name == "-blendu" ||
                        shape->name == "-blendv" || shape->name == "-cc" ||
                        shape->name == "-imfchan";
      if (v.empty() || (!number && !word) || (word && int(values.size()) >= 1)) break;
      s = probe;
      values.push_back(v);
    }
    if (int(values.size()) < shape->min_values) {
      out.problem = where + ":" + std::to_string(t.column) + ": \"" + std::string(t.text) +
                    "\" needs a value; the map is not used";
      return out;
    }
    if (!shape->applied) {
      out.unapplied.push_back(std::string(t.text));
      continue;
    }
    auto number = [&](std::size_t k, float fallback) {
      return k < values.size() ? *parse_float(values[k].text) : fallback;
    };
    if (shape->name == "-s") {
      map.scale = {number(0, 1), number(1, 1)};
    } else if (shape->name == "-o") {
      map.offset = {number(0, 0), number(1, 0)};
    } else if (shape->name == "-bm") {
      map.strength = number(0, 1);
    } else {  // -clamp on|off
      if (values[0].text != "on" && values[0].text != "off") {
        out.problem = where + ":" + std::to_string(values[0].column) +
                      ": -clamp takes on or off, not \"" + std::string(values[0].text) +
                      "\"; the map is not used";
        return out;
      }
      const TextureWrap wrap =
          values[0].text == "on" ? TextureWrap::clamp_to_edge : TextureWrap::repeat;
      map.sampler.wrap_s = map.sampler.wrap_t = wrap;
    }
  }
  Token file = s.rest();
  auto image = resolve_model_reference(folder, file.text, paths);
  if (!image)
    throw ParseError(where + ":" + std::to_string(file.column) + ": image " +
                     image.error().message);
  map.image = std::move(image).value();
  out.map = std::move(map);
  return out;
}

}  // namespace phong::mesh_detail
