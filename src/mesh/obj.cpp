// Wavefront OBJ and MTL, written for untrusted input: every index is range-checked (negative,
// relative indices included), numbers are strict, the files it names are resolved by
// model_paths.hpp's rule, and a failure is an error with file:line:column, never a partial mesh.
#include "mtl_map.hpp"
#include "obj_numbers.hpp"
#include "phong/math/normalize_wide.hpp"
#include "phong/mesh/load.hpp"
#include "phong/mesh/model_paths.hpp"
#include "text_scan.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace phong {

using mesh_detail::LineReader;
using mesh_detail::LineScanner;
using mesh_detail::ParseError;
using mesh_detail::Token;

namespace {

// Made for every line: it refers to the file's name (which outlives it) rather than copying it.
class Place {
 public:
  Place(const std::string& file, std::size_t line) : file_(file), line_(line) {}
  [[noreturn]] void fail(const Token& at, const std::string& reason) const {
    throw ParseError(file_ + ":" + std::to_string(line_) + ":" + std::to_string(at.column) + ": " +
                     reason);
  }
  std::string where() const { return file_ + ":" + std::to_string(line_); }

 private:
  const std::string& file_;
  std::size_t line_;
};

float read_number(LineScanner& s, const Place& place, const char* what) {
  Token t = s.next();
  if (t.empty()) place.fail(t, std::string("missing ") + what);
  auto v = mesh_detail::parse_obj_float(t.text);
  if (!v) place.fail(t, "\"" + std::string(t.text) + "\" is not a finite number");
  return *v;
}

// Colours are light reflected or emitted: a negative component is refused, never clamped.
float read_colour_component(const Token& t, const Place& place, const char* what) {
  if (t.empty()) place.fail(t, std::string("missing ") + what);
  auto v = mesh_detail::parse_obj_float(t.text);
  if (!v) place.fail(t, "\"" + std::string(t.text) + "\" is not a finite number");
  if (*v < 0) place.fail(t, "negative colour component " + std::string(t.text));
  return *v;
}

// "Kd 0.5" means grey, as MTL defines it; "Kd r g b" a colour.
// The MTL statements phong applies as maps, and what each scales.
std::optional<MapSlot> slot_of_map_statement(std::string_view key) {
  if (key == "map_Kd") return MapSlot::diffuse;
  if (key == "map_Ka") return MapSlot::ambient;
  if (key == "map_Ks") return MapSlot::specular;
  if (key == "map_Ke") return MapSlot::emissive;
  return std::nullopt;
}

bool is_normal_map_statement(std::string_view key) {
  return key == "norm" || key == "bump" || key == "map_Bump" || key == "map_bump";
}

Color read_mtl_color(LineScanner& s, const Place& place) {
  Token first = s.next();
  if (first.text == "spectral" || first.text == "xyz")
    place.fail(first, "\"" + std::string(first.text) + "\" colours are not supported; use r g b");
  float r = read_colour_component(first, place, "colour");
  if (s.at_end()) return splat<Color>(r);
  float g = read_colour_component(s.next(), place, "green");
  return {r, g, read_colour_component(s.next(), place, "blue")};
}

void read_mtl(std::string_view text, const std::string& name, const ModelPathPolicy& paths,
              std::vector<MeshMaterial>& materials, std::vector<std::string>& warnings) {
  if (auto problem = mesh_detail::find_text_encoding_problem(text))
    throw ParseError(name + ": " + *problem);
  LineReader lines(text);
  std::string_view line;
  MeshMaterial* current = nullptr;
  std::string current_place;  // its newmtl line
  const std::filesystem::path folder = std::filesystem::path(name).parent_path();
  std::vector<std::string> warned_options, warned_maps;  // each warned once a library
  // "Ns 0" with a specular colour (3ds Max writes it for no gloss) would make (h.n)^0 = 1 light
  // every lit point with the whole Ks: read as no highlight, as Blender's importer makes such a
  // material fully rough (docs/scene-format.md).
  auto finish_material = [&] {
    // A material that says it is see-through (d < 1, Tr > 0, map_d) is blended, as Blender's
    // importer makes it.
    SurfaceAlpha& alpha = current->alpha;
    alpha.mode = alpha.alpha < 1 || current->alpha_map ? AlphaMode::blend : AlphaMode::opaque;
    const Material& m = current->material;
    if (m.shininess != 0 || m.specular == Color{}) return;
    warnings.push_back(current_place + ": material \"" + current->name +
                       "\" has Ns 0 with a specular colour: read as no highlight (Ks 0)");
    current->material.specular = Color{};
  };
  while (lines.next(line)) {
    Place place(name, lines.line_number());
    LineScanner s(line);
    Token key = s.next();
    if (key.empty() || key.text.front() == '#') continue;
    if (key.text == "newmtl") {
      if (current) finish_material();
      // An empty name is what some exporters write for an unnamed material; "usemtl" with no
      // name then selects it.
      materials.push_back({std::string(s.rest().text), Material{}, std::nullopt});
      current = &materials.back();
      current_place = place.where();
      continue;
    }
    if (!current) place.fail(key, "\"" + std::string(key.text) + "\" before any newmtl");
    Material& m = current->material;
    if (key.text == "Ka")
      m.ambient = read_mtl_color(s, place);
    else if (key.text == "Kd")
      m.diffuse = read_mtl_color(s, place);
    else if (key.text == "Ks")
      m.specular = read_mtl_color(s, place);
    else if (key.text == "Ke")
      m.emissive = read_mtl_color(s, place);
    else if (key.text == "Ns") {
      float ns = read_number(s, place, "shininess");
      if (ns < 0) place.fail(key, "negative shininess");
      m.shininess = ns;
    } else if (key.text == "illum") {
      Token t = s.next();
      auto model = mesh_detail::parse_integer(t.text);
      if (!model || *model < 0 || *model > 10) place.fail(t, "illum must be 0 to 10");
      // illum 0: colour only, no lighting: shown as emission of Kd. 1: no specular.
      if (*model == 0) m.emissive = m.diffuse, m.ambient = m.diffuse = m.specular = Color{};
      if (*model == 1) m.specular = Color{};
    } else if (key.text == "d" || key.text == "Tr") {
      // Dissolve, and its complement Tr (transparency, as some exporters write it).
      Token t = s.next();
      if (t.text == "-halo") {
        warnings.push_back(place.where() + ": d -halo is not applied (read as d)");
        t = s.next();
      }
      float value = read_colour_component(t, place, key.text == "d" ? "dissolve" : "transparency");
      if (value > 1) place.fail(t, std::string(key.text) + " must be 0 to 1");
      current->alpha.alpha = key.text == "d" ? value : 1 - value;
    } else if (key.text == "Tf" || key.text == "Ni") {
      // Transmission filter and refraction are outside the Phong model phong renders.
    } else if (key.text == "map_d") {
      mesh_detail::MapStatement map =
          mesh_detail::read_map_statement(s, folder, paths, place.where());
      if (map.problem) warnings.push_back(*map.problem);
      if (map.map) current->alpha_map = std::move(map.map);
    } else if (const std::optional<MapSlot> slot = slot_of_map_statement(key.text);
               slot || is_normal_map_statement(key.text) || key.text == "map_Ns") {
      // norm, bump and map_Bump are read as tangent-space normal maps, as Blender's exporter
      // writes one (map_Bump -bm); map_Ns scales Ns at each pixel (PixelMaps::shininess).
      mesh_detail::MapStatement map =
          mesh_detail::read_map_statement(s, folder, paths, place.where());
      if (map.problem) warnings.push_back(*map.problem);
      for (const std::string& option : map.unapplied) {
        if (std::find(warned_options.begin(), warned_options.end(), option) != warned_options.end())
          continue;
        warned_options.push_back(option);
        warnings.push_back(place.where() + ": map option " + option + " is not applied");
      }
      if (map.map)
        (slot                   ? current->maps[*slot]
         : key.text == "map_Ns" ? current->pixel_maps.shininess
                                : current->normal_map) = std::move(map.map);
    } else if (key.text.starts_with("map_") || key.text == "disp" || key.text == "decal" ||
               key.text == "refl" || key.text == "norm") {
      const std::string statement(key.text);
      if (std::find(warned_maps.begin(), warned_maps.end(), statement) == warned_maps.end())
        warnings.push_back(place.where() + ": " + statement +
                           " is not applied (phong applies map_Kd, map_Ka, map_Ks, map_Ke, map_Ns, "
                           "map_d and normal maps)");
      warned_maps.push_back(statement);
    } else {
      warnings.push_back(place.where() + ": unknown MTL statement \"" + std::string(key.text) +
                         "\" ignored");
    }
  }
  if (current) finish_material();
}

void load_mtl(const std::filesystem::path& path, const MeshLimits& limits,
              std::vector<MeshMaterial>& materials, std::vector<std::string>& warnings) {
  auto file = mesh_detail::read_model_file(path, limits.max_file_bytes);
  if (!file) throw ParseError(file.error().message);
  read_mtl(file.value(), path.string(), limits.paths, materials, warnings);
}

struct Corner {
  std::int64_t v, vt, vn;  // 0-based; vt, vn = -1 when absent
};

// "7", "7/2", "7//3", "7/2/3", with negative indices counting back from the latest.
Corner read_corner(const Token& t, const Place& place, std::size_t v_count, std::size_t vt_count,
                   std::size_t vn_count) {
  std::string_view text = t.text;
  std::string_view parts[3];
  int n = 0;
  std::size_t start = 0;
  while (n < 3) {
    std::size_t slash = text.find('/', start);
    parts[n++] = text.substr(
        start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
    if (n == 3) place.fail(t, "\"" + std::string(text) + "\" has more than three indices");
  }
  auto resolve = [&](std::string_view s, std::size_t count, const char* what,
                     const char* plural) -> std::int64_t {
    auto i = mesh_detail::parse_obj_integer(s);
    if (!i) place.fail(t, "\"" + std::string(s) + "\" is not a " + what + " index");
    std::int64_t index = *i > 0 ? *i - 1 : std::int64_t(count) + *i;
    if (*i == 0 || index < 0 || index >= std::int64_t(count))
      place.fail(t, std::string(what) + " index " + std::to_string(*i) + " out of range (" +
                        std::to_string(count) + " " + (count == 1 ? what : plural) + " so far)");
    return index;
  };
  Corner c{resolve(parts[0], v_count, "vertex", "vertices"), -1, -1};
  if (n >= 2 && !parts[1].empty())
    c.vt = resolve(parts[1], vt_count, "texture coordinate", "texture coordinates");
  if (n >= 3 && !parts[2].empty()) c.vn = resolve(parts[2], vn_count, "normal", "normals");
  return c;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

const char* skip_blanks(const char* p, const char* end) {
  while (p != end && is_blank(*p)) ++p;
  return p;
}

// The two statements a big OBJ is made of, in their plain spellings, read without tokens:
// "v x y z" with plain decimals and nothing after, and "f" with plain corners ("7", "7/2",
// "7//3", "7/2/3") all in range. Any other line, or one of these spelt otherwise, is read token
// by token, which reads the same mesh from it or fails naming the place.
std::optional<Vec3> plain_position(std::string_view line) {
  const char* p = line.data();
  const char* const end = p + line.size();
  if (line.size() < 2 || p[0] != 'v' || !is_blank(p[1])) return std::nullopt;
  ++p;
  Vec3 position;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (p == end || !is_blank(*p)) return std::nullopt;
    p = mesh_detail::scan_plain_float(skip_blanks(p, end), end, position[axis]);
    if (!p) return std::nullopt;
  }
  if (skip_blanks(p, end) != end) return std::nullopt;
  return position;
}

// Appends the face's corners and says true, or appends nothing and says false.
bool read_plain_face(std::string_view line, std::size_t v_count, std::size_t vt_count,
                     std::size_t vn_count, std::vector<Corner>& corners) {
  const char* p = line.data();
  const char* const end = p + line.size();
  if (line.size() < 2 || p[0] != 'f' || !is_blank(p[1])) return false;
  const std::size_t first = corners.size();
  auto refuse = [&] {
    corners.resize(first);
    return false;
  };
  auto index = [&](std::size_t count, std::int64_t& out) {
    std::int64_t i = 0;
    p = mesh_detail::scan_plain_integer(p, end, i);
    if (!p) return false;
    out = i > 0 ? i - 1 : std::int64_t(count) + i;
    return i != 0 && out >= 0 && out < std::int64_t(count);
  };
  for (p = skip_blanks(p + 1, end); p != end; p = skip_blanks(p, end)) {
    Corner c{0, -1, -1};
    if (!index(v_count, c.v)) return refuse();
    if (p != end && *p == '/') {
      ++p;
      if (p != end && *p != '/' && !index(vt_count, c.vt)) return refuse();
      if (p != end && *p == '/' && (++p, !index(vn_count, c.vn))) return refuse();
    }
    if (p != end && !is_blank(*p)) return refuse();
    corners.push_back(c);
  }
  return true;
}

// How many lines start "v " and "f ", from a first pass over the line starts that takes a
// small part of the reading's time: the big arrays are allocated once, at about their size,
// rather than grown by doubling, each step copying them and faulting in fresh pages.
struct LineCounts {
  std::size_t positions = 0, faces = 0;
};
LineCounts count_position_and_face_lines(std::string_view text) {
  LineCounts counts;
  for (std::size_t at = 0; at + 1 < text.size();) {
    if (is_blank(text[at + 1])) {
      counts.positions += text[at] == 'v';
      counts.faces += text[at] == 'f';
    }
    const std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  return counts;
}

// The distinct corners (position, uv and normal indices) faces use, numbered in the order they
// first appear: the output vertices. Most positions are used with one uv and normal only, so a
// corner is looked for first in its position's slot, which holds the first corner numbered with
// that position, and only the others in a map.
class CornerNumbering {
 public:
  explicit CornerNumbering(std::size_t positions = 0) : first_of_position_(positions, kNone) {}
  void add_position() { first_of_position_.push_back(kNone); }
  void reserve(std::size_t positions, std::size_t corners) {
    first_of_position_.reserve(positions);
    corners_.reserve(corners);
  }

  // c's number; corners().size() before the call when c is new.
  std::uint32_t number(const Corner& c) {
    std::uint32_t& first = first_of_position_[std::size_t(c.v)];
    if (first == kNone) return first = append(c);
    const Corner& known = corners_[first];
    if (known.vt == c.vt && known.vn == c.vn) return first;
    auto [it, inserted] = others_.try_emplace(c, std::uint32_t(corners_.size()));
    if (inserted) append(c);
    return it->second;
  }
  const std::vector<Corner>& corners() const { return corners_; }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Hash {
    std::size_t operator()(const Corner& c) const {
      return std::size_t(c.v) * 73856093u ^ std::size_t(c.vt + 1) * 19349663u ^
             std::size_t(c.vn + 1) * 83492791u;
    }
  };
  struct Equal {
    bool operator()(const Corner& a, const Corner& b) const {
      return a.v == b.v && a.vt == b.vt && a.vn == b.vn;
    }
  };
  std::uint32_t append(const Corner& c) {
    corners_.push_back(c);
    return std::uint32_t(corners_.size() - 1);
  }
  std::vector<std::uint32_t> first_of_position_;
  std::vector<Corner> corners_;
  std::unordered_map<Corner, std::uint32_t, Hash, Equal> others_;
};

}  // namespace

Result<LoadedMaterials> parse_mtl(std::string_view text, const std::string& name) {
  LoadedMaterials out;
  try {
    read_mtl(text, name, ModelPathPolicy{}, out.materials, out.warnings);
  } catch (const ParseError& e) {
    return Error{printable(e.what())};
  }
  for (std::string& warning : out.warnings) warning = printable(warning);
  return out;
}

Result<LoadedMesh> load_obj(const std::filesystem::path& path, const MeshLimits& limits) {
  if (auto refusal = refuse_model_file(path, limits.paths))
    return Error{printable(refusal->message)};
  // A binary file is refused from its start, before the rest is read.
  auto start = mesh_detail::read_model_file_start(path, limits.max_file_bytes,
                                                  mesh_detail::kEncodingProbeBytes);
  if (!start) return start.error();
  if (auto problem = mesh_detail::find_text_encoding_problem(start.value().bytes))
    return Error{printable(path.string() + ": " + *problem)};
  auto file = mesh_detail::read_model_file(path, limits.max_file_bytes);
  if (!file) return file.error();
  return parse_obj(file.value(), path.string(), path.parent_path(), limits);
}

namespace {

Result<LoadedMesh> parse_obj_unescaped(std::string_view text, const std::string& name,
                                       const std::optional<std::filesystem::path>& material_folder,
                                       const MeshLimits& limits) {
  if (auto problem = mesh_detail::find_text_encoding_problem(text))
    return Error{name + ": " + *problem};

  LoadedMesh out;
  TriangleMesh& mesh = out.mesh;
  std::vector<Vec3> positions, normals;
  std::vector<Color> colors;
  std::vector<Vec2> uvs;
  std::size_t colored = 0;
  // The faces are numbered and triangulated as they are read, with every corner's normal
  // index kept; whether the normals are used is known at the end only (below).
  CornerNumbering numbering;
  {
    // Counted lines are not yet read ones: what a file of "v" or "f" alone would reserve is
    // bounded by the triangle limit (at most three new vertices a triangle), and the output
    // vertices by the corners the faces can have.
    const LineCounts counted = count_position_and_face_lines(text);
    const std::size_t most_vertices = 3 * limits.max_triangles;
    const std::size_t expected_positions = std::min(counted.positions, most_vertices);
    const std::size_t expected_vertices =
        std::min(expected_positions, 3 * std::min(counted.faces, limits.max_triangles));
    positions.reserve(expected_positions);
    numbering.reserve(expected_positions, expected_vertices);
    mesh.positions.reserve(expected_vertices);
    mesh.triangles.reserve(std::min(counted.faces, limits.max_triangles));
  }
  bool every_corner_has_normal = true, any_corner_has_uv = false;
  std::size_t corners_without_uv = 0, face_count = 0;
  std::vector<std::uint32_t> polygon;
  // (first triangle, material) where the faces' material changes; applied at the end, when it
  // is known whether any usemtl names one.
  std::vector<std::pair<std::size_t, std::uint32_t>> material_runs;
  std::vector<MeshMaterial> library;
  std::unordered_map<std::string, std::uint32_t> used_materials;  // name -> index in out
  constexpr std::uint32_t kNoMaterial = 0xffffffffu;              // faces before any usemtl
  std::uint32_t current_material = kNoMaterial;
  bool any_material = false;
  std::size_t triangle_estimate = 0;
  bool warned_lines = false;

  std::vector<Corner> face;
  auto add_face = [&](const Place& place, const Token& key) {
    if (face.size() < 3)
      place.fail(key,
                 "a face needs at least 3 vertices, this one has " + std::to_string(face.size()));
    triangle_estimate += face.size() - 2;
    if (triangle_estimate > limits.max_triangles)
      place.fail(key, "more than " + std::to_string(limits.max_triangles) +
                          " triangles (raise the limit with --max-triangles)");
    ++face_count;
    polygon.clear();
    for (const Corner& c : face) {
      every_corner_has_normal = every_corner_has_normal && c.vn >= 0;
      any_corner_has_uv = any_corner_has_uv || c.vt >= 0;
      corners_without_uv += c.vt < 0;
      const std::uint32_t vertex = numbering.number(c);
      if (vertex == mesh.positions.size()) mesh.positions.push_back(positions[std::size_t(c.v)]);
      polygon.push_back(vertex);
    }
    if (material_runs.empty() || material_runs.back().second != current_material)
      material_runs.push_back({mesh.triangles.size(), current_material});
    triangulate_polygon(mesh.positions, polygon, mesh.triangles);
  };

  try {
    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
      if (std::optional<Vec3> p = plain_position(line)) {
        positions.push_back(*p);
        numbering.add_position();
        continue;
      }
      Place place(name, lines.line_number());
      face.clear();
      if (read_plain_face(line, positions.size(), uvs.size(), normals.size(), face)) {
        add_face(place, Token{line.substr(0, 1), 1});
        continue;
      }
      LineScanner s(line);
      Token key = s.next();
      if (key.empty() || key.text.front() == '#') continue;
      if (key.text == "f") {
        face.clear();
        for (Token t = s.next(); !t.empty(); t = s.next())
          face.push_back(read_corner(t, place, positions.size(), uvs.size(), normals.size()));
        add_face(place, key);
      } else if (key.text == "v") {
        Vec3 p{read_number(s, place, "x"), read_number(s, place, "y"), read_number(s, place, "z")};
        positions.push_back(p);
        numbering.add_position();
        if (!s.at_end()) {
          // "v x y z r g b" carries a colour; "v x y z w" a weight, which phong ignores.
          Token t4 = s.next();
          auto fourth = mesh_detail::parse_obj_float(t4.text);
          if (!fourth) place.fail(t4, "\"" + std::string(t4.text) + "\" is not a finite number");
          if (!s.at_end()) {
            float red = read_colour_component(t4, place, "red");
            float green = read_colour_component(s.next(), place, "green");
            Color c{red, green, read_colour_component(s.next(), place, "blue")};
            colors.resize(positions.size() - 1, Color{1, 1, 1});
            colors.push_back(c);
            ++colored;
          }
        }
      } else if (key.text == "vn") {
        normals.push_back(
            {read_number(s, place, "x"), read_number(s, place, "y"), read_number(s, place, "z")});
      } else if (key.text == "vt") {
        // "vt u [v [w]]": v defaults to 0; w (a 3D texture's) is not used.
        Vec2 uv{read_number(s, place, "u"), 0};
        if (!s.at_end()) uv.y = read_number(s, place, "v");
        uvs.push_back(uv);
      } else if (key.text == "mtllib") {
        Token library_name = s.rest();
        if (library_name.empty()) {
          out.warnings.push_back(place.where() + ": mtllib names no file; ignored");
          continue;
        }
        if (!material_folder) {
          out.warnings.push_back(place.where() + ": material library \"" +
                                 std::string(library_name.text) +
                                 "\" not read (no folder to read it from); its materials get the "
                                 "default");
          continue;
        }
        auto resolved = resolve_model_reference(*material_folder, library_name.text, limits.paths);
        if (!resolved) place.fail(library_name, "material library " + resolved.error().message);
        const std::filesystem::path& mtl = resolved.value();
        std::error_code ec;
        if (!std::filesystem::exists(mtl, ec))
          out.warnings.push_back(place.where() + ": material library \"" + mtl.string() +
                                 "\" not found; its materials get the default");
        else
          load_mtl(mtl, limits, library, out.warnings);
      } else if (key.text == "usemtl") {
        std::string material(s.rest().text);
        auto [it, inserted] =
            used_materials.try_emplace(material, std::uint32_t(out.mesh.materials.size()));
        if (inserted) {
          Material m;
          const MeshMaterial* found = nullptr;
          for (const MeshMaterial& candidate : library)
            if (candidate.name == material) found = &candidate;
          if (!found)
            out.warnings.push_back(place.where() + ": material \"" + material +
                                   "\" is not in any material library; using the default");
          out.mesh.materials.push_back(found ? *found : MeshMaterial{material, m, std::nullopt});
        }
        current_material = it->second;
        any_material = true;
      } else if (key.text == "l" || key.text == "p") {
        if (!warned_lines)
          out.warnings.push_back(place.where() + ": lines and points are not drawn");
        warned_lines = true;
      } else if (key.text == "o" || key.text == "g" || key.text == "s" || key.text == "vp" ||
                 key.text == "cstype" || key.text == "mg") {
        // Grouping and smoothing-group statements: phong smooths by crease angle instead.
      } else {
        out.warnings.push_back(place.where() + ": unknown statement \"" + std::string(key.text) +
                               "\" ignored");
      }
    }
  } catch (const ParseError& e) {
    return Error{e.what()};
  }
  if (face_count == 0)
    return Error{name + ": no faces (phong draws triangles; points and lines are not drawn)"};

  // Normals are used only if every corner has one and none is zero; otherwise generated. Any
  // other length is normalised in double (normalize_wide_or_zero), so 3e38 and 1e-30 are unit too.
  for (Vec3& n : normals) n = normalize_wide_or_zero(n);
  bool use_normals = !normals.empty() && every_corner_has_normal;
  for (const Corner& c : numbering.corners())
    if (use_normals && normals[c.vn] == Vec3{}) use_normals = false;
  if (!normals.empty() && !use_normals)
    out.warnings.push_back(
        name + ": some faces have no normal or a zero normal; all normals are generated");
  // Texture coordinates are used if any corner has one; a corner without gets (0, 0), as
  // OpenGL's default texture coordinate.
  const bool use_uvs = any_corner_has_uv;
  if (use_uvs && corners_without_uv > 0)
    out.warnings.push_back(name + ": " + std::to_string(corners_without_uv) +
                           " face corners have no texture coordinate; they get (0, 0)");
  if (colored > 0 && colored != positions.size()) {
    out.warnings.push_back(name + ": only some vertices have colours; the rest are white");
    colors.resize(positions.size(), Color{1, 1, 1});
  }

  // One output vertex per distinct (position, uv, normal) the faces use, in the order they
  // first appear. Without normals, corners that differ in their normal only are one vertex:
  // numbered again without it. A corner's first appearance is its first numbered corner's
  // (the list is in the order of first appearance), so the order is that of numbering the
  // corners themselves without their normals.
  const std::vector<Corner>* vertices = &numbering.corners();
  CornerNumbering without_normals;
  const bool any_normal_index =
      std::any_of(vertices->begin(), vertices->end(), [](const Corner& c) { return c.vn >= 0; });
  if (!use_normals && any_normal_index) {
    without_normals = CornerNumbering(positions.size());
    std::vector<std::uint32_t> renumbered(vertices->size());
    for (std::size_t i = 0; i < vertices->size(); ++i)
      renumbered[i] = without_normals.number({(*vertices)[i].v, (*vertices)[i].vt, -1});
    for (auto& t : mesh.triangles)
      for (std::uint32_t& v : t) v = renumbered[v];
    vertices = &without_normals.corners();
    mesh.positions.clear();
    for (const Corner& c : *vertices) mesh.positions.push_back(positions[c.v]);
  }
  if (use_normals) {
    mesh.normals.reserve(vertices->size());
    for (const Corner& c : *vertices) mesh.normals.push_back(normals[c.vn]);
  }
  if (!colors.empty()) {
    mesh.colors.reserve(vertices->size());
    for (const Corner& c : *vertices) mesh.colors.push_back(colors[c.v]);
  }
  if (use_uvs) {
    mesh.uvs.reserve(vertices->size());
    for (const Corner& c : *vertices) mesh.uvs.push_back(c.vt >= 0 ? uvs[c.vt] : Vec2{});
  }

  if (any_material) {
    std::uint32_t default_material = kNoMaterial;
    mesh.triangle_materials.reserve(mesh.triangles.size());
    for (std::size_t run = 0; run < material_runs.size(); ++run) {
      std::uint32_t material = material_runs[run].second;
      if (material == kNoMaterial) {
        if (default_material == kNoMaterial) {
          default_material = std::uint32_t(mesh.materials.size());
          mesh.materials.push_back({"(default)", Material{}, std::nullopt});
        }
        material = default_material;
      }
      const std::size_t end =
          run + 1 < material_runs.size() ? material_runs[run + 1].first : mesh.triangles.size();
      mesh.triangle_materials.resize(end, material);
    }
  }
  return out;
}

}  // namespace

Result<LoadedMesh> parse_obj(std::string_view text, const std::string& name,
                             const std::optional<std::filesystem::path>& material_folder,
                             const MeshLimits& limits) {
  return mesh_detail::with_printable_messages(
      parse_obj_unescaped(text, name, material_folder, limits));
}

}  // namespace phong
