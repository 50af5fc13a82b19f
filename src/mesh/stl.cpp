// STL, binary and ascii. Binary is recognised by its size (84 + 50 n bytes for the n triangles
// its header declares), not by the word "solid", which binary exporters also write. STL stores
// each triangle's corners separately: they are welded so normals can be smoothed.
#include "phong/mesh/load.hpp"
#include "phong/mesh/model_paths.hpp"
#include "stl_weld.hpp"
#include "text_scan.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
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

// Binary triangle records (50 bytes: a normal, three corners, an attribute word), a run at a
// time, so that a file is read in pieces and never held whole. Welds as it reads
// (weld_identical_positions' rule, through StlWelder): the corners are never all held unwelded
// either.
class BinaryReader {
 public:
  static constexpr std::size_t kRecordBytes = 50;

  BinaryReader(const std::string& name, std::uint32_t count, TriangleMesh& mesh)
      : name_(name), mesh_(mesh), welder_(count / 2) {
    // A closed mesh has about half as many vertices as triangles.
    mesh.triangles.reserve(count);
    mesh.positions.reserve(count / 2);
  }

  // Whole records, the ones after those read so far.
  void read(std::string_view records) {
    // The welder's slots for the corners 32 triangles ahead are fetched while this one is
    // welded: far enough for the fetch to arrive, near enough to stay in the cache.
    constexpr std::size_t kAhead = 32 * kRecordBytes;
    for (std::size_t at = 0; at + kRecordBytes <= records.size(); at += kRecordBytes, ++next_) {
      if (at + kAhead + kRecordBytes <= records.size())
        for (int corner = 0; corner < 3; ++corner) {
          const char* ahead = records.data() + at + kAhead + 12 + corner * 12;
          welder_.prefetch({little_float(ahead), little_float(ahead + 4), little_float(ahead + 8)});
        }
      const char* record = records.data() + at;
      std::array<std::uint32_t, 3> triangle;
      for (int corner = 0; corner < 3; ++corner) {
        Vec3 p{little_float(record + 12 + corner * 12), little_float(record + 16 + corner * 12),
               little_float(record + 20 + corner * 12)};
        if (!all_finite(p))
          throw ParseError(name_ + ": byte " +
                           std::to_string(84 + std::size_t(next_) * 50 + 12 + corner * 12) +
                           ": triangle " + std::to_string(next_) + " has a non-finite vertex");
        triangle[corner] = welder_.find_or_add(mesh_.positions, p);
      }
      mesh_.triangles.push_back(triangle);
    }
  }

 private:
  const std::string& name_;
  TriangleMesh& mesh_;
  mesh_detail::StlWelder welder_;
  std::uint32_t next_ = 0;
};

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

// How many bytes of a file's start decide what it is: the binary header (80 bytes and the
// count), or the text's "solid" after any blank space and the encoding probe.
constexpr std::size_t kStartBytes = std::max<std::size_t>(84, mesh_detail::kEncodingProbeBytes);

struct StlKind {
  bool binary = false;
  std::uint32_t declared = 0;  // the binary header's triangle count
};

// What a file of `size` bytes starting with `start` (its first kStartBytes, or all of it) is;
// a file that is neither, or a binary one over the triangle limit, is refused here, before the
// rest is read.
StlKind kind_of(std::string_view start, std::uint64_t size, const std::string& name,
                const MeshLimits& limits) {
  std::uint32_t declared = 0;
  if (size >= 84)
    declared =
        std::uint32_t(std::uint8_t(start[80])) | std::uint32_t(std::uint8_t(start[81])) << 8 |
        std::uint32_t(std::uint8_t(start[82])) << 16 | std::uint32_t(std::uint8_t(start[83])) << 24;
  if (size >= 84 && size == 84 + 50 * std::uint64_t(declared)) {
    if (declared > limits.max_triangles)
      throw ParseError(name + ": " + std::to_string(declared) +
                       " triangles is over the limit (raise it with --max-triangles)");
    return {true, declared};
  }
  std::size_t first = start.find_first_not_of(" \t\r\n");
  // A start that is all blank space (only possible in a text file) is decided by the rest.
  const bool blank_start = first == std::string_view::npos && start.size() < size;
  if (!blank_start && (first == std::string_view::npos || start.compare(first, 5, "solid") != 0)) {
    if (size >= 84)
      throw ParseError(name + ": binary STL of " + std::to_string(size) +
                       " bytes, but its header declares " + std::to_string(declared) +
                       " triangles (" + std::to_string(84 + 50 * std::uint64_t(declared)) +
                       " bytes): truncated or corrupt");
    throw ParseError(name + ": too short to be an STL file");
  }
  if (auto problem = mesh_detail::find_text_encoding_problem(start))
    throw ParseError(name + ": " + *problem);
  return {false, declared};
}

}  // namespace

Result<LoadedMesh> load_stl(const std::filesystem::path& path, const MeshLimits& limits) {
  if (auto refusal = refuse_model_file(path, limits.paths))
    return Error{printable(refusal->message)};
  auto start = mesh_detail::read_model_file_start(path, limits.max_file_bytes, kStartBytes);
  if (!start) return start.error();
  const std::string name = path.string();
  LoadedMesh out;
  try {
    const StlKind kind = kind_of(start.value().bytes, start.value().size, name, limits);
    if (!kind.binary) {
      auto file = mesh_detail::read_model_file(path, limits.max_file_bytes);
      if (!file) return file.error();
      return parse_stl(file.value(), name, limits);
    }
    // A binary file in pieces of 64Ki records (3.2 MB).
    std::ifstream in(path, std::ios::binary);
    in.seekg(84);
    BinaryReader reader(name, kind.declared, out.mesh);
    std::string piece;
    for (std::uint64_t left = kind.declared; left > 0;) {
      const std::size_t records = std::size_t(std::min<std::uint64_t>(left, 1 << 16));
      piece.resize(records * BinaryReader::kRecordBytes);
      in.read(piece.data(), std::streamsize(piece.size()));
      if (!in) throw ParseError(name + ": cannot read the whole file");
      reader.read(piece);
      left -= records;
    }
  } catch (const ParseError& e) {
    return Error{printable(e.what())};
  }
  if (out.mesh.triangles.empty()) return Error{printable(name + ": no triangles")};
  return out;
}

namespace {

Result<LoadedMesh> parse_stl_unescaped(std::string_view data, const std::string& name,
                                       const MeshLimits& limits) {
  LoadedMesh out;
  try {
    const StlKind kind = kind_of(data.substr(0, kStartBytes), data.size(), name, limits);
    if (kind.binary) {
      BinaryReader(name, kind.declared, out.mesh).read(data.substr(84));
    } else {
      read_ascii(name, data, out.mesh, limits.max_triangles);
      weld_identical_positions(out.mesh);
    }
  } catch (const ParseError& e) {
    return Error{e.what()};
  }
  if (out.mesh.triangles.empty()) return Error{name + ": no triangles"};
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
  if (ext == ".gltf" || ext == ".glb") return load_gltf(path, limits);
  return Error{printable(path.string() + ": unknown model format \"" + ext +
                         "\" (phong reads .obj, .ply, .stl, .gltf, .glb)")};
}

}  // namespace phong
