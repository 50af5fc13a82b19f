// PLY, ascii and binary (either byte order). Counts are checked against the bytes left before
// anything is allocated, the header must end within the first 64 KiB, and every face index is
// range-checked: a hostile header cannot make phong hang or allocate gigabytes.
#include "phong/math/normalize_wide.hpp"
#include "phong/math/numbers.hpp"
#include "phong/mesh/load.hpp"
#include "phong/mesh/model_paths.hpp"
#include "text_scan.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace phong {

using mesh_detail::LineReader;
using mesh_detail::LineScanner;
using mesh_detail::ParseError;
using mesh_detail::Token;

namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
constexpr std::int64_t kMaxPolygonVertices = 1 << 16;

enum class Format { ascii, binary_little, binary_big };
enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<Type> parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return Type::int8;
  if (s == "uchar" || s == "uint8") return Type::uint8;
  if (s == "short" || s == "int16") return Type::int16;
  if (s == "ushort" || s == "uint16") return Type::uint16;
  if (s == "int" || s == "int32") return Type::int32;
  if (s == "uint" || s == "uint32") return Type::uint32;
  if (s == "float" || s == "float32") return Type::float32;
  if (s == "double" || s == "float64") return Type::float64;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
    case Type::int8:
    case Type::uint8: return 1;
    case Type::int16:
    case Type::uint16: return 2;
    case Type::int32:
    case Type::uint32:
    case Type::float32: return 4;
    case Type::float64: return 8;
  }
  return 1;
}

struct Property {
  std::string name;
  Type type;
  bool is_list = false;
  Type count_type = Type::uint8;
};

struct Element {
  std::string name;
  std::uint64_t count;
  std::vector<Property> properties;
};

// A value read from the file, for a message: a whole number exactly, any other in float's
// shortest form. (Converting to an integer first is undefined outside int64's range, and an
// ascii file can write 1e19 as a face index or 9223372036854775807 as a list's count.)
std::string describe_value(double v) {
  if (std::abs(v) < 0x1p53 && v == std::floor(v)) return std::to_string(std::int64_t(v));
  return format_number(v);
}

// Reads values from the body, ascii or binary, with positions for messages.
class BodyReader {
 public:
  BodyReader(std::string_view body, std::size_t body_offset, Format format, const std::string& file,
             std::size_t first_line)
      : body_(body),
        offset_(body_offset),
        format_(format),
        file_(file),
        lines_(body),
        line_number_(first_line) {}

  double read(Type type) {
    if (format_ == Format::ascii) return read_ascii(type);
    std::size_t n = size_of(type);
    if (pos_ + n > body_.size()) fail("the file ends in the middle of the data");
    unsigned char bytes[8];
    std::memcpy(bytes, body_.data() + pos_, n);
    bool file_little = format_ == Format::binary_little;
    if (file_little != (std::endian::native == std::endian::little))
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(bytes[i], bytes[n - 1 - i]);
    pos_ += n;
    switch (type) {
      case Type::int8: {
        std::int8_t v;
        std::memcpy(&v, bytes, 1);
        return v;
      }
      case Type::uint8: return bytes[0];
      case Type::int16: {
        std::int16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case Type::uint16: {
        std::uint16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case Type::int32: {
        std::int32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case Type::uint32: {
        std::uint32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case Type::float32: {
        float v;
        std::memcpy(&v, bytes, 4);
        if (!std::isfinite(v)) fail("a value is not a finite number");
        return v;
      }
      case Type::float64: {
        double v;
        std::memcpy(&v, bytes, 8);
        if (!std::isfinite(v) || std::abs(v) > 3.4e38) fail("a value is not a finite float");
        return v;
      }
    }
    return 0;
  }

  // Appends n face indices of `type`, each a whole number in [0, 4294967294]. 4-byte integers in
  // the machine's byte order, the common case, are copied without going through double.
  void read_indices(Type type, std::size_t n, std::vector<std::uint32_t>& out) {
    const bool native =
        format_ != Format::ascii &&
        (format_ == Format::binary_little) == (std::endian::native == std::endian::little);
    if (native && (type == Type::int32 || type == Type::uint32) && n * 4 <= bytes_left()) {
      for (std::size_t j = 0; j < n; ++j) {
        std::uint32_t v;
        std::memcpy(&v, body_.data() + pos_, 4);
        pos_ += 4;
        const double value = type == Type::int32 ? double(std::int32_t(v)) : double(v);
        if (value < 0 || value > 4294967294.0) fail_index(value);
        out.push_back(v);
      }
      return;
    }
    for (std::size_t j = 0; j < n; ++j) {
      const double v = read(type);
      if (v < 0 || v != std::floor(v) || v > 4294967294.0) fail_index(v);
      out.push_back(std::uint32_t(v));
    }
  }

  // Ascii files put each element on its own line.
  void end_element() {
    if (format_ == Format::ascii && !scanner_.at_end())
      fail("more values on the line than the header declares");
    have_line_ = false;
  }

  std::uint64_t bytes_left() const { return body_.size() - std::min(body_.size(), pos_); }

  [[noreturn]] void fail_index(double v) const {
    fail("face index " + describe_value(v) + " is not a valid index");
  }

  [[noreturn]] void fail(const std::string& reason) const {
    if (format_ == Format::ascii)
      throw ParseError(file_ + ":" + std::to_string(line_number_) + ": " + reason);
    throw ParseError(file_ + ": byte " + std::to_string(offset_ + pos_) + ": " + reason);
  }

 private:
  double read_ascii(Type type) {
    while (true) {
      if (!have_line_) {
        std::string_view line;
        if (!lines_.next(line)) fail("the file ends before all elements are read");
        ++line_number_;
        scanner_ = LineScanner(line);
        have_line_ = true;
      }
      Token t = scanner_.next();
      if (t.empty()) {
        fail("fewer values on the line than the header declares");
      }
      if (type == Type::float32 || type == Type::float64) {
        auto v = mesh_detail::parse_float(t.text);
        if (!v) fail("\"" + std::string(t.text) + "\" is not a finite number");
        return *v;
      }
      auto v = mesh_detail::parse_integer(t.text);
      if (!v) fail("\"" + std::string(t.text) + "\" is not an integer");
      return double(*v);
    }
  }

  std::string_view body_;
  std::size_t offset_, pos_ = 0;
  Format format_;
  const std::string& file_;
  LineReader lines_;
  LineScanner scanner_{""};
  bool have_line_ = false;
  std::size_t line_number_;
};

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t body_start = 0;  // the byte after end_header's line
  std::size_t lines = 0;       // the header's
  std::vector<std::string> warnings;
};

// The header, from the file's start (its first kMaxHeaderBytes are enough).
Header read_header(std::string_view text, const std::string& name) {
  Header header;
  std::size_t header_end = text.substr(0, kMaxHeaderBytes).find("end_header");
  if (header_end == std::string_view::npos)
    throw ParseError(name +
                     ": no \"end_header\" in the first 64 KiB: not a PLY file or a broken header");
  std::size_t body_start = text.find('\n', header_end);
  header.body_start = body_start == std::string_view::npos ? text.size() : body_start + 1;

  LineReader lines(text.substr(0, header.body_start));
  std::string_view line;
  std::vector<Element>& elements = header.elements;
  bool saw_magic = false, saw_format = false;
  while (lines.next(line)) {
    auto fail = [&](const Token& t, const std::string& reason) {
      throw ParseError(name + ":" + std::to_string(lines.line_number()) + ":" +
                       std::to_string(t.column) + ": " + reason);
    };
    LineScanner s(line);
    Token key = s.next();
    if (!saw_magic) {
      if (key.text != "ply") fail(key, "not a PLY file (it does not start with \"ply\")");
      saw_magic = true;
      continue;
    }
    if (key.empty() || key.text == "comment" || key.text == "obj_info") continue;
    if (key.text == "format") {
      Token f = s.next();
      if (f.text == "ascii")
        header.format = Format::ascii;
      else if (f.text == "binary_little_endian")
        header.format = Format::binary_little;
      else if (f.text == "binary_big_endian")
        header.format = Format::binary_big;
      else
        fail(f, "unknown format \"" + std::string(f.text) + "\"");
      saw_format = true;
    } else if (key.text == "element") {
      Token element_name = s.next(), count = s.next();
      auto n = mesh_detail::parse_integer(count.text);
      if (element_name.empty() || !n || *n < 0)
        fail(count, "element needs a name and a count >= 0");
      // A second vertex element would add positions without the colours or normals the first
      // declared (or the other way round), so the arrays would no longer pair up.
      if (element_name.text == "vertex" &&
          std::any_of(elements.begin(), elements.end(),
                      [](const Element& e) { return e.name == "vertex"; }))
        fail(element_name, "a second vertex element (a PLY mesh has one)");
      elements.push_back({std::string(element_name.text), std::uint64_t(*n), {}});
    } else if (key.text == "property") {
      if (elements.empty()) fail(key, "property before any element");
      Token t = s.next();
      Property p;
      if (t.text == "list") {
        Token ct = s.next(), it = s.next();
        auto count_type = parse_type(ct.text), item_type = parse_type(it.text);
        if (!count_type || !item_type) fail(ct, "unknown list types");
        if (*count_type == Type::float32 || *count_type == Type::float64)
          fail(ct, "a list count must be an integer type");
        p.is_list = true, p.count_type = *count_type, p.type = *item_type;
      } else {
        auto type = parse_type(t.text);
        if (!type) fail(t, "unknown property type \"" + std::string(t.text) + "\"");
        p.type = *type;
      }
      Token property_name = s.next();
      if (property_name.empty()) fail(property_name, "property without a name");
      p.name = std::string(property_name.text);
      elements.back().properties.push_back(p);
    } else if (key.text == "end_header") {
      break;
    } else {
      // Some exporters write free text without "comment" (Blender 2.47: "Created by ...").
      header.warnings.push_back(name + ":" + std::to_string(lines.line_number()) +
                                ": header line without a keyword, taken as a comment");
    }
  }
  if (!saw_format) throw ParseError(name + ": the header has no format line");
  header.lines = lines.line_number();
  return header;
}

// The fewest bytes an entry of e can take: binary, each value's size (a list's count alone);
// ascii, a character and a separator a value.
std::uint64_t least_bytes_of_entry(const Element& e, Format format) {
  if (format == Format::ascii) return std::max<std::size_t>(1, e.properties.size()) * 2;
  std::uint64_t bytes = 0;
  for (const Property& p : e.properties)
    bytes += p.is_list ? size_of(p.count_type) : size_of(p.type);
  return bytes;
}

// Refuses a header whose elements together cannot fit in body_bytes, or whose faces (each at
// least one triangle) are over the limit: decided from the header and the file's size alone.
void check_counts(const Header& header, std::uint64_t body_bytes, const std::string& name,
                  const MeshLimits& limits) {
  std::uint64_t bytes_left = body_bytes;
  for (const Element& e : header.elements) {
    if (e.properties.empty()) continue;  // takes no bytes, however large its count
    const std::uint64_t least = least_bytes_of_entry(e, header.format);
    if (e.count > bytes_left / least)
      throw ParseError(name + ": element \"" + e.name + "\" declares " + std::to_string(e.count) +
                       " entries, more than the " + std::to_string(bytes_left) +
                       " bytes left can hold (truncated?)");
    bytes_left -= e.count * least;
    if (e.name == "face" && e.count > limits.max_triangles)
      throw ParseError(name + ": " + std::to_string(e.count) + " faces is over the limit of " +
                       std::to_string(limits.max_triangles) +
                       " triangles (raise it with --max-triangles)");
  }
}

}  // namespace

Result<LoadedMesh> load_ply(const std::filesystem::path& path, const MeshLimits& limits) {
  if (auto refusal = refuse_model_file(path, limits.paths))
    return Error{printable(refusal->message)};
  auto start = mesh_detail::read_model_file_start(path, limits.max_file_bytes, kMaxHeaderBytes);
  if (!start) return start.error();
  try {
    const Header header = read_header(start.value().bytes, path.string());
    check_counts(header, start.value().size - header.body_start, path.string(), limits);
  } catch (const ParseError& e) {
    return Error{printable(e.what())};
  }
  auto file = mesh_detail::read_model_file(path, limits.max_file_bytes);
  if (!file) return file.error();
  return parse_ply(file.value(), path.string(), limits);
}

namespace {

Result<LoadedMesh> parse_ply_unescaped(std::string_view data, const std::string& name,
                                       const MeshLimits& limits) {
  LoadedMesh out;
  try {
    std::string_view text(data);
    Header header = read_header(text, name);
    const Format format = header.format;
    const std::vector<Element>& elements = header.elements;
    const std::size_t body_start = header.body_start;
    out.warnings = std::move(header.warnings);
    check_counts(header, text.size() - body_start, name, limits);

    BodyReader body(text.substr(body_start), body_start, format, name, header.lines);
    std::vector<Vec3> normals;
    bool has_vertex = false, has_normals = false, has_colors = false, has_uvs = false;
    // While every face is a triangle, faces go straight into the mesh's triangles. From the
    // first other polygon on, the faces' corners one after another, and their sizes as runs of
    // equal ones: no allocation per face either way.
    bool only_triangles = true;
    std::vector<std::uint32_t> corners;
    struct PolygonRun {
      std::uint32_t size = 0;
      std::uint64_t count = 0;
    };
    std::vector<PolygonRun> runs;
    std::size_t triangle_estimate = 0;
    for (const Element& e : elements) {
      bool is_vertex = e.name == "vertex", is_face = e.name == "face";
      int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, ir = -1, ig = -1, ib = -1,
          is = -1, it = -1, ilist = -1;
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const std::string& n = e.properties[k].name;
        int kk = int(k);
        if (n == "x")
          ix = kk;
        else if (n == "y")
          iy = kk;
        else if (n == "z")
          iz = kk;
        else if (n == "nx")
          inx = kk;
        else if (n == "ny")
          iny = kk;
        else if (n == "nz")
          inz = kk;
        else if (n == "red" || n == "r")
          ir = kk;
        else if (n == "green" || n == "g")
          ig = kk;
        else if (n == "blue" || n == "b")
          ib = kk;
        // Texture coordinates, by the names exporters use.
        else if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s")
          is = kk;
        else if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t")
          it = kk;
        else if ((n == "vertex_indices" || n == "vertex_index") && e.properties[k].is_list)
          ilist = kk;
      }
      if (is_vertex) {
        if (ix < 0 || iy < 0 || iz < 0)
          throw ParseError(name + ": the vertex element has no x, y, z");
        has_vertex = true;
        has_normals = inx >= 0 && iny >= 0 && inz >= 0;
        has_colors = ir >= 0 && ig >= 0 && ib >= 0;
        has_uvs = is >= 0 && it >= 0;
        out.mesh.positions.reserve(e.count);
      }
      if (is_face && ilist < 0)
        throw ParseError(name + ": the face element has no vertex_indices list");
      if (is_face) {
        // Most faces are triangles; never more than the bytes left can hold.
        const std::uint64_t item =
            format == Format::ascii ? 2 : size_of(e.properties[std::size_t(ilist)].type);
        const std::uint64_t most = std::min<std::uint64_t>(e.count * 3, body.bytes_left() / item);
        if (only_triangles)
          out.mesh.triangles.reserve(out.mesh.triangles.size() + most / 3);
        else
          corners.reserve(corners.size() + most);
      }
      // An element without properties takes no bytes: its count, however large, reads nothing
      // (looping over 10^19 empty entries would hang).
      if (e.properties.empty()) continue;
      std::vector<double> values(e.properties.size());
      for (std::uint64_t i = 0; i < e.count; ++i) {
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          if (!p.is_list) {
            values[k] = body.read(p.type);
            continue;
          }
          double count = body.read(p.count_type);
          if (count < 0 || count > double(kMaxPolygonVertices))
            body.fail("a list has " + describe_value(count) + " entries");
          bool is_indices = is_face && int(k) == ilist;
          if (is_indices)
            body.read_indices(p.type, std::size_t(count), corners);
          else
            for (std::int64_t j = 0; j < std::int64_t(count); ++j) body.read(p.type);
          if (is_indices) {
            const auto size = std::uint32_t(count);
            if (size < 3) body.fail("a face has fewer than 3 vertices");
            triangle_estimate += size - 2;
            if (triangle_estimate > limits.max_triangles)
              body.fail("more than " + std::to_string(limits.max_triangles) +
                        " triangles (raise the limit with --max-triangles)");
            if (only_triangles && size == 3) {
              out.mesh.triangles.push_back({corners[0], corners[1], corners[2]});
              corners.clear();
              continue;
            }
            if (only_triangles) {  // the first other polygon: the triangles so far become corners
              only_triangles = false;
              std::vector<std::uint32_t> earlier;
              earlier.reserve(3 * out.mesh.triangles.size() + corners.size());
              for (const auto& t : out.mesh.triangles)
                earlier.insert(earlier.end(), t.begin(), t.end());
              earlier.insert(earlier.end(), corners.begin(), corners.end());
              corners = std::move(earlier);
              if (!out.mesh.triangles.empty()) runs.push_back({3, out.mesh.triangles.size()});
              out.mesh.triangles = {};
            }
            if (runs.empty() || runs.back().size != size) runs.push_back({size, 0});
            ++runs.back().count;
          }
        }
        body.end_element();
        if (is_vertex) {
          out.mesh.positions.push_back({float(values[ix]), float(values[iy]), float(values[iz])});
          if (has_normals)
            normals.push_back({float(values[inx]), float(values[iny]), float(values[inz])});
          if (has_uvs) out.mesh.uvs.push_back({float(values[is]), float(values[it])});
          if (has_colors) {
            // Integer colours are 0..255 (or 0..65535); float colours are 0..1.
            auto channel = [&](int k) {
              Type t = e.properties[k].type;
              double scale = t == Type::uint8 || t == Type::int8     ? 255.0
                             : t == Type::uint16 || t == Type::int16 ? 65535.0
                                                                     : 1.0;
              return float(std::clamp(values[k] / scale, 0.0, 1e30));
            };
            out.mesh.colors.push_back({channel(ir), channel(ig), channel(ib)});
          }
        }
      }
    }
    if (!has_vertex) throw ParseError(name + ": no vertex element");
    if (runs.empty() && out.mesh.triangles.empty())
      throw ParseError(name + ": no faces (phong draws triangles; point clouds are not drawn)");
    const std::size_t vertex_count = out.mesh.positions.size();
    for (std::size_t f = 0; f < out.mesh.triangles.size(); ++f)  // read as they were: all triangles
      for (std::uint32_t index : out.mesh.triangles[f])
        if (index >= vertex_count)
          throw ParseError(name + ": face " + std::to_string(f) + ": vertex index " +
                           std::to_string(index) + " out of range (" +
                           std::to_string(vertex_count) + " vertices)");
    for (std::size_t c = 0; c < corners.size(); ++c)
      if (corners[c] >= vertex_count) {
        std::size_t face = 0, first_corner = 0;
        for (const PolygonRun& run : runs) {
          const std::size_t run_corners = std::size_t(run.size) * run.count;
          if (c < first_corner + run_corners) {
            face += (c - first_corner) / run.size;
            break;
          }
          face += run.count, first_corner += run_corners;
        }
        throw ParseError(name + ": face " + std::to_string(face) + ": vertex index " +
                         std::to_string(corners[c]) + " out of range (" +
                         std::to_string(vertex_count) + " vertices)");
      }
    if (!only_triangles) out.mesh.triangles.reserve(triangle_estimate);
    std::vector<std::uint32_t> polygon;
    const std::uint32_t* corner = corners.data();
    for (const PolygonRun& run : runs)
      for (std::uint64_t f = 0; f < run.count; ++f, corner += run.size) {
        if (run.size == 3) {  // what triangulate_polygon makes of a triangle, without a copy
          out.mesh.triangles.push_back({corner[0], corner[1], corner[2]});
          continue;
        }
        polygon.assign(corner, corner + run.size);
        triangulate_polygon(out.mesh.positions, polygon, out.mesh.triangles);
      }
    if (has_normals) {
      // Normalised in double (normalize_wide_or_zero): in float, the squares of components
      // near 3e38 overflow and those of 1e-30 underflow, turning such normals into zero.
      bool usable = true;
      for (Vec3& n : normals) {
        n = normalize_wide_or_zero(n);
        usable = usable && n != Vec3{};
      }
      if (usable) {
        out.mesh.normals = std::move(normals);
      } else {
        out.warnings.push_back(name + ": some normals are zero; all normals are generated");
      }
    }
  } catch (const ParseError& e) {
    return Error{e.what()};
  }
  return out;
}

}  // namespace

Result<LoadedMesh> parse_ply(std::string_view data, const std::string& name,
                             const MeshLimits& limits) {
  return mesh_detail::with_printable_messages(parse_ply_unescaped(data, name, limits));
}

}  // namespace phong
