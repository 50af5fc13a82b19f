// STL, binary and ascii. Binary is recognised by its size (84 + 50 n bytes for the n triangles
// its header declares), not by the word "solid", which binary exporters also write. STL stores
// each triangle's corners separately: they are welded so normals can be smoothed.
#include "phong/mesh/load.hpp"
#include "text_scan.hpp"

#include <cstring>
#include <stdexcept>

namespace phong {

using mesh_detail::LineReader;
using mesh_detail::LineScanner;
using mesh_detail::ParseError;
using mesh_detail::Token;

namespace {

float little_float(const char* p) {
  std::uint32_t bits = std::uint32_t(std::uint8_t(p[0])) | std::uint32_t(std::uint8_t(p[1])) << 8 |
                       std::uint32_t(std::uint8_t(p[2])) << 16 |
                       std::uint32_t(std::uint8_t(p[3])) << 24;
  float v;
  std::memcpy(&v, &bits, 4);
  return v;
}

void read_binary(const std::string& name, std::string_view data, std::uint32_t count,
                 TriangleMesh& mesh) {
  mesh.positions.reserve(std::size_t(count) * 3);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = data.data() + 84 + std::size_t(t) * 50;
    for (int corner = 0; corner < 3; ++corner) {
      Vec3 p{little_float(record + 12 + corner * 12), little_float(record + 16 + corner * 12),
             little_float(record + 20 + corner * 12)};
      if (!all_finite(p))
        throw ParseError(name + ": byte " +
                         std::to_string(84 + std::size_t(t) * 50 + 12 + corner * 12) +
                         ": triangle " + std::to_string(t) + " has a non-finite vertex");
      mesh.positions.push_back(p);
    }
    std::uint32_t base = t * 3;
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
}

void read_ascii(const std::string& name, std::string_view text, TriangleMesh& mesh,
                std::size_t max_triangles) {
  LineReader lines(text);
  std::string_view line;
  int corners = 0;
  bool in_loop = false, saw_solid = false;
  while (lines.next(line)) {
    LineScanner s(line);
    Token key = s.next();
    auto fail = [&](const Token& t, const std::string& reason) {
      throw ParseError(name + ":" + std::to_string(lines.line_number()) + ":" +
                       std::to_string(t.column) + ": " + reason);
    };
    if (key.empty()) continue;
    if (key.text == "solid")
      saw_solid = true;
    else if (!saw_solid)
      fail(key, "not an STL file: expected \"solid\"");
    else if (key.text == "facet" || key.text == "endfacet" || key.text == "endsolid") {
      if (in_loop) fail(key, "\"" + std::string(key.text) + "\" inside a loop");
    } else if (key.text == "outer") {
      if (in_loop) fail(key, "nested loop");
      in_loop = true, corners = 0;
    } else if (key.text == "vertex") {
      if (!in_loop) fail(key, "vertex outside a loop");
      Vec3 p;
      for (std::size_t i = 0; i < 3; ++i) {
        Token t = s.next();
        auto v = mesh_detail::parse_float(t.text);
        if (!v) fail(t, "\"" + std::string(t.text) + "\" is not a finite number");
        p[i] = *v;
      }
      if (++corners > 3) fail(key, "a facet has more than 3 vertices");
      mesh.positions.push_back(p);
    } else if (key.text == "endloop") {
      if (!in_loop || corners != 3) fail(key, "a facet needs exactly 3 vertices");
      in_loop = false;
      std::uint32_t base = std::uint32_t(mesh.positions.size() - 3);
      mesh.triangles.push_back({base, base + 1, base + 2});
      if (mesh.triangles.size() > max_triangles)
        fail(key, "more than " + std::to_string(max_triangles) +
                      " triangles (raise the limit with --max-triangles)");
    } else {
      fail(key, "unexpected \"" + std::string(key.text) + "\"");
    }
  }
  if (in_loop) throw ParseError(name + ": the file ends inside a facet");
}

}  // namespace

Result<LoadedMesh> load_stl(const std::filesystem::path& path, const MeshLimits& limits) {
  auto file = mesh_detail::read_model_file(path, limits.max_file_bytes);
  if (!file) return file.error();
  return parse_stl(file.value(), path.string(), limits);
}

namespace {

Result<LoadedMesh> parse_stl_unescaped(std::string_view data, const std::string& name,
                                       const MeshLimits& limits) {
  LoadedMesh out;
  try {
    std::uint32_t declared = 0;
    if (data.size() >= 84) {
      declared =
          std::uint32_t(std::uint8_t(data[80])) | std::uint32_t(std::uint8_t(data[81])) << 8 |
          std::uint32_t(std::uint8_t(data[82])) << 16 | std::uint32_t(std::uint8_t(data[83])) << 24;
    }
    if (data.size() >= 84 && data.size() == 84 + 50 * std::uint64_t(declared)) {
      if (declared > limits.max_triangles)
        throw ParseError(name + ": " + std::to_string(declared) +
                         " triangles is over the limit (raise it with --max-triangles)");
      read_binary(name, data, declared, out.mesh);
    } else {
      std::size_t first = data.find_first_not_of(" \t\r\n");
      if (first == std::string_view::npos || data.compare(first, 5, "solid") != 0) {
        if (data.size() >= 84)
          throw ParseError(name + ": binary STL of " + std::to_string(data.size()) +
                           " bytes, but its header declares " + std::to_string(declared) +
                           " triangles (" + std::to_string(84 + 50 * std::uint64_t(declared)) +
                           " bytes): truncated or corrupt");
        throw ParseError(name + ": too short to be an STL file");
      }
      if (auto problem = mesh_detail::find_text_encoding_problem(data))
        throw ParseError(name + ": " + *problem);
      read_ascii(name, data, out.mesh, limits.max_triangles);
    }
  } catch (const ParseError& e) {
    return Error{e.what()};
  }
  if (out.mesh.triangles.empty()) return Error{name + ": no triangles"};
  weld_identical_positions(out.mesh);
  return out;
}

}  // namespace

Result<LoadedMesh> parse_stl(std::string_view data, const std::string& name,
                             const MeshLimits& limits) {
  return mesh_detail::with_printable_messages(parse_stl_unescaped(data, name, limits));
}

Result<LoadedMesh> load_mesh(const std::filesystem::path& path, const MeshLimits& limits) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".obj") return load_obj(path, limits);
  if (ext == ".ply") return load_ply(path, limits);
  if (ext == ".stl") return load_stl(path, limits);
  return Error{printable(path.string() + ": unknown model format \"" + ext +
                         "\" (phong reads .obj, .ply, .stl)")};
}

}  // namespace phong
