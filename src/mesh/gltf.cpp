// glTF 2.0 assets as one world-space mesh: the scene's node tree walked from its roots (a
// matrix or TRS per node, one mesh drawn once per node that names it), each primitive's
// triangles (lists, strips, fans) with their attributes, the materials mapped to the Phong model
// (gltf_material.cpp), and the cameras and KHR_lights_punctual lights the nodes place.
#include "gltf_document.hpp"
#include "gltf_material.hpp"
#include "phong/mesh/load.hpp"
#include "phong/mesh/model_paths.hpp"
#include "text_scan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phong {

namespace {

using gltf_detail::Document;
using gltf_detail::index_of;
using gltf_detail::InputError;
using gltf_detail::Json;
using gltf_detail::member;
using gltf_detail::number_of;
using gltf_detail::numbers_of;
using gltf_detail::string_of;
using json_detail::child_pointer;

// glTF 2.0 section 3.7.2.1: primitive modes.
enum Mode : std::uint64_t {
  kPoints = 0,
  kLines = 1,
  kLineLoop = 2,
  kLineStrip = 3,
  kTriangles = 4,
  kTriangleStrip = 5,
  kTriangleFan = 6
};

// A node's local transform: its matrix (column-major, as Mat4), or T * R * S.
Mat4 local_transform(const Document& doc, const Json& node, const std::string& pointer) {
  if (node.contains("matrix")) {
    std::vector<double> m = numbers_of(doc, node, pointer, "matrix", 16, {});
    Mat4 out;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) out(r, c) = float(m[std::size_t(c * 4 + r)]);
    return out;
  }
  std::vector<double> t = numbers_of(doc, node, pointer, "translation", 3, {0, 0, 0});
  std::vector<double> q = numbers_of(doc, node, pointer, "rotation", 4, {0, 0, 0, 1});
  std::vector<double> s = numbers_of(doc, node, pointer, "scale", 3, {1, 1, 1});
  const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(length > 0)) doc.fail(child_pointer(pointer, "rotation"), "is not a rotation (length 0)");
  const double x = q[0] / length, y = q[1] / length, z = q[2] / length, w = q[3] / length;
  Mat4 rotation;
  rotation(0, 0) = float(1 - 2 * (y * y + z * z));
  rotation(0, 1) = float(2 * (x * y - z * w));
  rotation(0, 2) = float(2 * (x * z + y * w));
  rotation(1, 0) = float(2 * (x * y + z * w));
  rotation(1, 1) = float(1 - 2 * (x * x + z * z));
  rotation(1, 2) = float(2 * (y * z - x * w));
  rotation(2, 0) = float(2 * (x * z - y * w));
  rotation(2, 1) = float(2 * (y * z + x * w));
  rotation(2, 2) = float(1 - 2 * (x * x + y * y));
  return translation({float(t[0]), float(t[1]), float(t[2])}) * rotation *
         scaling({float(s[0]), float(s[1]), float(s[2])});
}

Vec3 point_of(const Mat4& m, const Vec3& p) {
  Vec4 q = transform_point(m, p);
  return {q.x, q.y, q.z};
}

Vec3 direction_of(const Mat4& m, const Vec3& d) {
  Vec4 q = m * Vec4{d.x, d.y, d.z, 0};
  return normalize_or_zero(Vec3{q.x, q.y, q.z});
}

// One primitive in object space; attributes it lacks are empty.
struct Piece {
  TriangleMesh mesh;                    // its own triangles, material not yet assigned
  std::optional<std::size_t> material;  // the file's material index
};

class AssetReader {
 public:
  AssetReader(const Document& doc, const MeshLimits& limits, LoadedMesh& out)
      : doc_(doc), limits_(limits), out_(out), materials_(doc, limits) {}

  void read() {
    warn_extensions();
    const std::vector<std::optional<std::size_t>> parents = node_parents();
    check_tree(parents);
    std::vector<std::size_t> roots = scene_roots(parents);
    walk(roots);
    finish_mesh();
    if (out_.mesh.triangles.empty())
      throw InputError(doc_.name + ": its scene has no triangles to draw" +
                       (out_.warnings.empty() ? std::string() : " (" + out_.warnings[0] + ")"));
  }

 private:
  const Document& doc_;
  const MeshLimits& limits_;
  LoadedMesh& out_;
  gltf_detail::MaterialMapper materials_;
  std::vector<std::optional<std::vector<Piece>>> meshes_;  // each mesh read once, on first use
  struct Instance {
    Piece* piece;
    Mat4 world_from_mesh;
    std::string pointer;    // the node's
    std::size_t placement;  // the node's place among those naming a mesh, in the walk
  };
  std::vector<Instance> instances_;  // one per primitive of each placement
  std::size_t placements_ = 0;
  std::size_t triangles_ = 0, vertices_ = 0;
  bool warned_colors_under_map_ = false;

  std::size_t max_vertices() const { return limits_.max_triangles * 3; }

  void warn_extensions() {
    static const char* const kRead[] = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                        "KHR_materials_specular", "KHR_materials_unlit",
                                        "KHR_texture_transform"};
    auto is_read = [](const std::string& name) {
      return std::find(std::begin(kRead), std::end(kRead), name) != std::end(kRead);
    };
    for (const char* key : {"extensionsRequired", "extensionsUsed"}) {
      const Json& list = member(doc_.root, key);
      if (list.is_null()) continue;
      if (!list.is_array()) doc_.fail(std::string("/") + key, "expected an array of names");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string pointer = child_pointer(std::string("/") + key, i);
        if (!list[i].is_string()) doc_.fail(pointer, "expected an extension's name");
        const std::string name = list[i].get<std::string>();
        if (is_read(name)) continue;
        if (std::string_view(key) == "extensionsRequired")
          doc_.fail(pointer, "the asset requires " + name + ", which phong does not read");
        doc_.warn(pointer, name + " is not read; the asset is drawn without it");
      }
    }
  }

  std::vector<std::size_t> scene_roots(const std::vector<std::optional<std::size_t>>& parents) {
    const std::size_t scenes = gltf_detail::count_of(doc_, "scenes");
    std::optional<std::size_t> scene;
    if (doc_.root.contains("scene"))
      scene = index_of(doc_, "scenes", doc_.root["scene"], "/scene");
    else if (scenes > 0)
      scene = 0;
    std::vector<std::size_t> roots;
    if (!scene) {
      // No scene at all: the spec leaves it to the viewer; draw every node no other names.
      for (std::size_t i = 0; i < parents.size(); ++i)
        if (!parents[i]) roots.push_back(i);
      if (!roots.empty()) doc_.warn("", "the asset has no scene: every root node is drawn");
      return roots;
    }
    const std::string pointer = child_pointer("/scenes", *scene);
    const Json& s = doc_.root["scenes"][*scene];
    const Json& nodes = member(s, "nodes");
    if (nodes.is_null()) return roots;
    if (!nodes.is_array()) doc_.fail(child_pointer(pointer, "nodes"), "expected an array");
    for (std::size_t i = 0; i < nodes.size(); ++i)
      roots.push_back(
          index_of(doc_, "nodes", nodes[i], child_pointer(child_pointer(pointer, "nodes"), i)));
    return roots;
  }

  // Each node's parent, checked: every child an index of /nodes, no node a child twice.
  std::vector<std::optional<std::size_t>> node_parents() {
    const std::size_t n = gltf_detail::count_of(doc_, "nodes");
    std::vector<std::optional<std::size_t>> parent(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string pointer = child_pointer("/nodes", i);
      const Json& node = doc_.root["nodes"][i];
      if (!node.is_object()) doc_.fail(pointer, "expected an object");
      const Json& children = member(node, "children");
      if (children.is_null()) continue;
      if (!children.is_array()) doc_.fail(child_pointer(pointer, "children"), "expected an array");
      for (std::size_t k = 0; k < children.size(); ++k) {
        const std::string at = child_pointer(child_pointer(pointer, "children"), k);
        const std::size_t child = index_of(doc_, "nodes", children[k], at);
        if (parent[child])
          doc_.fail(at, "node " + std::to_string(child) +
                            " is a child twice (a node has at most one parent)");
        parent[child] = i;
      }
    }
    return parent;
  }

  // Each node has at most one parent (node_parents), so the graph is a forest unless a chain
  // of parents loops. Each node's chain is followed until it meets a root or a node already
  // known to reach one; meeting the chain itself is a cycle. Every node is on one chain only
  // once: linear in the nodes, however deep the tree.
  void check_tree(const std::vector<std::optional<std::size_t>>& parent) {
    const std::size_t n = parent.size();
    enum class Mark : std::uint8_t { unknown, on_chain, reaches_root };
    std::vector<Mark> mark(n, Mark::unknown);
    std::vector<std::size_t> chain;
    for (std::size_t i = 0; i < n; ++i) {
      chain.clear();
      std::optional<std::size_t> at = i;
      while (at && mark[*at] == Mark::unknown) {
        mark[*at] = Mark::on_chain;
        chain.push_back(*at);
        at = parent[*at];
      }
      if (at && mark[*at] == Mark::on_chain)
        doc_.fail(child_pointer("/nodes", *at), "is its own ancestor (the node tree has a cycle)");
      for (std::size_t c : chain) mark[c] = Mark::reaches_root;
    }
  }

  void walk(const std::vector<std::size_t>& roots) {
    std::vector<std::pair<std::size_t, Mat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, Mat4{});
    std::vector<bool> done(gltf_detail::count_of(doc_, "nodes"), false);
    while (!stack.empty()) {
      auto [index, parent] = stack.back();
      stack.pop_back();
      const std::string pointer = child_pointer("/nodes", index);
      if (done[index]) doc_.fail(pointer, "is reached twice from the scene's roots");
      done[index] = true;
      const Json& node = doc_.root["nodes"][index];
      const Mat4 world = parent * local_transform(doc_, node, pointer);
      if (node.contains("mesh")) add_mesh_instance(node, pointer, world);
      if (node.contains("camera")) add_camera(node, pointer, world);
      const Json& extensions = member(node, "extensions");
      if (extensions.is_object() && extensions.contains("KHR_lights_punctual"))
        add_light(extensions["KHR_lights_punctual"],
                  child_pointer(child_pointer(pointer, "extensions"), "KHR_lights_punctual"),
                  world);
      if (node.contains("skin"))
        doc_.warn(child_pointer(pointer, "skin"), "skins are drawn at rest (the bind pose)");
      const Json& children = member(node, "children");
      for (std::size_t k = children.size(); k-- > 0;)
        stack.emplace_back(children[k].get<std::size_t>(), world);
    }
  }

  void add_mesh_instance(const Json& node, const std::string& pointer, const Mat4& world) {
    const std::size_t mesh = index_of(doc_, "meshes", node["mesh"], child_pointer(pointer, "mesh"));
    if (meshes_.empty()) meshes_.resize(gltf_detail::count_of(doc_, "meshes"));
    if (!meshes_[mesh]) meshes_[mesh] = read_mesh(mesh);
    for (Piece& piece : *meshes_[mesh]) {
      triangles_ += piece.mesh.triangle_count();
      vertices_ += piece.mesh.vertex_count();
      if (triangles_ > limits_.max_triangles || vertices_ > max_vertices())
        doc_.fail(pointer, "the scene's instances have more than the limit of " +
                               std::to_string(limits_.max_triangles) + " triangles");
      instances_.push_back({&piece, world, pointer, placements_});
    }
    ++placements_;
  }

  std::vector<Piece> read_mesh(std::size_t mesh) {
    const std::string pointer = child_pointer("/meshes", mesh);
    const Json& m = doc_.root["meshes"][mesh];
    const Json& primitives = member(m, "primitives");
    if (!primitives.is_array() || primitives.empty())
      doc_.fail(child_pointer(pointer, "primitives"), "expected a non-empty array");
    std::vector<Piece> pieces;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      const std::string at = child_pointer(child_pointer(pointer, "primitives"), p);
      if (!primitives[p].is_object()) doc_.fail(at, "expected an object");
      std::optional<Piece> piece = read_primitive(primitives[p], at);
      if (piece) pieces.push_back(std::move(*piece));
    }
    if (m.contains("weights") || std::any_of(primitives.begin(), primitives.end(),
                                             [](const Json& p) { return p.contains("targets"); }))
      doc_.warn(pointer, "morph targets are drawn at rest (weights 0)");
    return pieces;
  }

  gltf_detail::FloatAccessor attribute(const Json& attributes, const std::string& pointer,
                                       std::string_view name, std::initializer_list<int> components,
                                       std::optional<std::size_t> count) {
    const std::string at = child_pointer(pointer, name);
    const std::size_t accessor = index_of(doc_, "accessors", attributes[std::string(name)], at);
    gltf_detail::FloatAccessor a = gltf_detail::read_floats(doc_, accessor, max_vertices());
    if (std::find(components.begin(), components.end(), a.components) == components.end())
      doc_.fail(at, "accessor " + std::to_string(accessor) + " has " +
                        std::to_string(a.components) + " components a element, which " +
                        std::string(name) + " cannot have");
    if (count && a.count != *count)
      doc_.fail(at, "accessor " + std::to_string(accessor) + " has " + std::to_string(a.count) +
                        " elements, POSITION " + std::to_string(*count));
    return a;
  }

  std::optional<Piece> read_primitive(const Json& primitive, const std::string& pointer) {
    const std::uint64_t mode =
        gltf_detail::unsigned_of(doc_, primitive, pointer, "mode", kTriangles, 6);
    if (mode < kTriangles) {
      doc_.warn(child_pointer(pointer, "mode"), "points and lines are not drawn");
      return std::nullopt;
    }
    const Json& attributes = member(primitive, "attributes");
    const std::string attributes_pointer = child_pointer(pointer, "attributes");
    if (!attributes.is_object()) doc_.fail(attributes_pointer, "expected an object");
    if (!attributes.contains("POSITION")) {
      doc_.warn(attributes_pointer, "a primitive without POSITION is not drawn");
      return std::nullopt;
    }
    const Json& extensions = member(primitive, "extensions");
    if (extensions.is_object() && extensions.contains("KHR_draco_mesh_compression"))
      doc_.fail(child_pointer(pointer, "extensions"),
                "Draco-compressed meshes are not read by phong");
    gltf_detail::FloatAccessor positions =
        attribute(attributes, attributes_pointer, "POSITION", {3}, std::nullopt);
    const std::size_t n = positions.count;

    std::vector<std::uint32_t> indices;
    const std::string indices_pointer = child_pointer(pointer, "indices");
    if (primitive.contains("indices")) {
      const std::size_t accessor =
          index_of(doc_, "accessors", primitive["indices"], indices_pointer);
      indices = gltf_detail::read_indices(doc_, accessor, max_vertices());
      for (std::size_t i = 0; i < indices.size(); ++i)
        if (indices[i] >= n)
          doc_.fail(indices_pointer, "index " + std::to_string(indices[i]) + " (element " +
                                         std::to_string(i) + " of accessor " +
                                         std::to_string(accessor) + ") is out of range (" +
                                         std::to_string(n) + " vertices)");
    } else {
      indices.resize(n);
      for (std::size_t i = 0; i < n; ++i) indices[i] = std::uint32_t(i);
    }

    Piece piece;
    TriangleMesh& mesh = piece.mesh;
    triangles_from(mode, indices, pointer, mesh.triangles);
    mesh.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      mesh.positions[i] = {positions.values[3 * i], positions.values[3 * i + 1],
                           positions.values[3 * i + 2]};
    if (attributes.contains("NORMAL")) {
      auto normals = attribute(attributes, attributes_pointer, "NORMAL", {3}, n);
      mesh.normals.resize(n);
      for (std::size_t i = 0; i < n && !mesh.normals.empty(); ++i) {
        const Vec3 v{normals.values[3 * i], normals.values[3 * i + 1], normals.values[3 * i + 2]};
        mesh.normals[i] = normalize_or_zero(v);
        if (!(length(mesh.normals[i]) > 0.5f)) {
          // A normal of no direction (or one whose square overflows): the primitive is drawn
          // as if it had none, flat, rather than with one vertex unlit.
          doc_.warn(child_pointer(attributes_pointer, "NORMAL"),
                    "element " + std::to_string(i) +
                        " has no direction; the primitive is drawn with flat normals");
          mesh.normals.clear();
        }
      }
    }
    // glTF's (0, 0) is the image's top-left corner, OpenGL's its bottom-left.
    auto read_uvs = [&](const char* name, std::vector<Vec2>& out) {
      if (!attributes.contains(name)) return;
      auto uvs = attribute(attributes, attributes_pointer, name, {2}, n);
      out.resize(n);
      for (std::size_t i = 0; i < n; ++i) out[i] = {uvs.values[2 * i], 1 - uvs.values[2 * i + 1]};
    };
    read_uvs("TEXCOORD_0", mesh.uvs);
    read_uvs("TEXCOORD_1", mesh.second_uvs);
    if (attributes.contains("COLOR_0")) {
      auto colors = attribute(attributes, attributes_pointer, "COLOR_0", {3, 4}, n);
      mesh.colors.resize(n);
      const std::size_t k = std::size_t(colors.components);
      if (k == 4) mesh.vertex_alphas.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        mesh.colors[i] = {colors.values[k * i], colors.values[k * i + 1], colors.values[k * i + 2]};
        if (k == 4) {
          // Multiplies the base colour's alpha (3.9.2); refused outside [0, 1] as a colour is.
          mesh.vertex_alphas[i] = colors.values[k * i + 3];
          if (!(mesh.vertex_alphas[i] >= 0 && mesh.vertex_alphas[i] <= 1))
            doc_.fail(child_pointer(attributes_pointer, "COLOR_0"),
                      "element " + std::to_string(i) + " has an alpha outside [0, 1]");
        }
        if (mesh.colors[i].r < 0 || mesh.colors[i].g < 0 || mesh.colors[i].b < 0)
          doc_.fail(child_pointer(attributes_pointer, "COLOR_0"),
                    "element " + std::to_string(i) + " has a negative channel");
      }
    }
    if (attributes.contains("TANGENT")) {
      // A normal map's tangent frame: xyz along increasing u, w the bitangent's sign (3.7.2.1).
      auto tangents = attribute(attributes, attributes_pointer, "TANGENT", {4}, n);
      mesh.tangents.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const float* t = &tangents.values[4 * i];
        mesh.tangents[i] = {t[0], t[1], t[2], t[3]};
        if (!all_finite(mesh.tangents[i]))
          doc_.fail(child_pointer(attributes_pointer, "TANGENT"),
                    "element " + std::to_string(i) + " is not finite");
      }
    }
    if (primitive.contains("material"))
      piece.material =
          index_of(doc_, "materials", primitive["material"], child_pointer(pointer, "material"));
    if (mesh.normals.empty()) {
      make_flat(mesh);
      mesh.tangents.clear();  // the spec: without normals, the file's tangents are ignored
    }
    return piece;
  }

  // Section 3.7.2.1: lists take three indices a triangle; strips make triangle i of
  // {i, i + 1 + i % 2, i + 2 - i % 2} (every second one reversed, so all face one way); fans
  // {i + 1, i + 2, 0}.
  void triangles_from(std::uint64_t mode, const std::vector<std::uint32_t>& v,
                      const std::string& pointer, std::vector<std::array<std::uint32_t, 3>>& out) {
    const std::size_t n = v.size();
    if (mode == kTriangles) {
      if (n % 3 != 0)
        doc_.fail(pointer,
                  std::to_string(n) + " vertices for a triangle list: not a multiple of 3");
      for (std::size_t i = 0; i + 2 < n; i += 3) out.push_back({v[i], v[i + 1], v[i + 2]});
      return;
    }
    if (n < 3) doc_.fail(pointer, std::to_string(n) + " vertices: a strip or fan needs 3");
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (mode == kTriangleStrip)
        out.push_back({v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
      else
        out.push_back({v[i + 1], v[i + 2], v[0]});
    }
  }

  // Section 3.7.2.1: without normals, a primitive is flat-shaded: each triangle gets its own
  // corners with its face normal. A triangle of no area (no normal) covers nothing and is left
  // out.
  static void make_flat(TriangleMesh& mesh) {
    TriangleMesh flat;
    flat.positions.reserve(mesh.triangles.size() * 3);
    for (const auto& tri : mesh.triangles) {
      const Vec3 n = normalize_or_zero(cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                             mesh.positions[tri[2]] - mesh.positions[tri[0]]));
      if (!(length(n) > 0.5f)) continue;
      const std::uint32_t first = std::uint32_t(flat.positions.size());
      for (std::uint32_t v : tri) {
        append_vertex(mesh, v, flat);
        flat.normals.push_back(n);
      }
      flat.triangles.push_back({first, first + 1, first + 2});
    }
    mesh = std::move(flat);
  }

  void add_camera(const Json& node, const std::string& pointer, const Mat4& world) {
    const std::string at = child_pointer(pointer, "camera");
    const std::size_t index = index_of(doc_, "cameras", node["camera"], at);
    const std::string cp = child_pointer("/cameras", index);
    const Json& c = doc_.root["cameras"][index];
    ModelCamera camera;
    camera.pointer = cp;
    camera.name = gltf_detail::name_of(c, "camera " + std::to_string(index));
    camera.world_from_camera = world;
    const std::optional<std::string> type = string_of(doc_, c, cp, "type");
    auto positive = [&](const Json& o, const std::string& p, std::string_view key,
                        std::optional<double> fallback) -> float {
      if (!o.contains(key)) {
        if (!fallback) doc_.fail(p, "has no " + std::string(key));
        return float(*fallback);
      }
      double x = number_of(doc_, o, p, key, 0);
      if (!(x > 0)) doc_.fail(child_pointer(p, key), "must be more than 0");
      return float(x);
    };
    if (type == "perspective") {
      const std::string pp = child_pointer(cp, "perspective");
      const Json& p = member(c, "perspective");
      if (!p.is_object()) doc_.fail(pp, "is missing");
      const float yfov = positive(p, pp, "yfov", std::nullopt);
      if (!(yfov < std::numbers::pi_v<float>))
        doc_.fail(child_pointer(pp, "yfov"), "must be less than pi");
      camera.fov_y_deg = yfov * 180 / std::numbers::pi_v<float>;
      if (p.contains("aspectRatio")) camera.aspect = positive(p, pp, "aspectRatio", std::nullopt);
      camera.near = positive(p, pp, "znear", std::nullopt);
      if (p.contains("zfar")) camera.far = positive(p, pp, "zfar", std::nullopt);
    } else if (type == "orthographic") {
      const std::string op = child_pointer(cp, "orthographic");
      const Json& o = member(c, "orthographic");
      if (!o.is_object()) doc_.fail(op, "is missing");
      camera.projection = Projection::orthographic;
      camera.half_width = positive(o, op, "xmag", std::nullopt);
      camera.half_height = positive(o, op, "ymag", std::nullopt);
      camera.far = positive(o, op, "zfar", std::nullopt);
      camera.near = float(number_of(doc_, o, op, "znear", 0));
      if (camera.near < 0) doc_.fail(child_pointer(op, "znear"), "must be at least 0");
    } else {
      doc_.fail(child_pointer(cp, "type"), "expected \"perspective\" or \"orthographic\"");
    }
    if (camera.far && !(*camera.far > camera.near)) doc_.fail(cp, "zfar must be more than znear");
    out_.cameras.push_back(std::move(camera));
  }

  void add_light(const Json& reference, const std::string& pointer, const Mat4& world) {
    if (!reference.is_object()) doc_.fail(pointer, "expected an object");
    const Json& extension = member(member(doc_.root, "extensions"), "KHR_lights_punctual");
    const std::string list_pointer = "/extensions/KHR_lights_punctual/lights";
    const Json& lights = member(extension, "lights");
    if (!lights.is_array()) doc_.fail(list_pointer, "is missing (a node names a light)");
    const Json& index = member(reference, "light");
    const std::string at = child_pointer(pointer, "light");
    if (!index.is_number_unsigned() || index.get<std::uint64_t>() >= lights.size())
      doc_.fail(at, "expected an index of " + list_pointer + " (" + std::to_string(lights.size()) +
                        " lights)");
    const std::size_t i = index.get<std::size_t>();
    const std::string lp = child_pointer(list_pointer, i);
    if (!lights[i].is_object()) doc_.fail(lp, "expected an object");
    ModelLight light = gltf_detail::read_punctual_light(doc_, lights[i], lp);
    light.light.position = point_of(world, {0, 0, 0});
    light.light.direction = direction_of(world, {0, 0, -1});
    if (light.light.type != LightType::point && light.light.direction == Vec3{})
      doc_.fail(pointer, "the node's transform gives the light no direction");
    if (light.name.empty()) light.name = "light " + std::to_string(i);
    out_.lights.push_back(std::move(light));
  }

  void finish_mesh() {
    TriangleMesh& mesh = out_.mesh;
    // Whether any piece has an attribute: then every vertex of the mesh gets one.
    const auto any_piece_has = [&](auto attribute) {
      return std::any_of(instances_.begin(), instances_.end(),
                         [&](const Instance& i) { return !(i.piece->mesh.*attribute).empty(); });
    };
    const bool any_uvs = any_piece_has(&TriangleMesh::uvs);
    const bool any_colors = any_piece_has(&TriangleMesh::colors);
    const bool any_vertex_alphas = any_piece_has(&TriangleMesh::vertex_alphas);
    const bool any_second_uvs = any_piece_has(&TriangleMesh::second_uvs);
    const bool any_tangents = any_piece_has(&TriangleMesh::tangents);
    mesh.positions.reserve(vertices_);
    mesh.normals.reserve(vertices_);
    mesh.triangles.reserve(triangles_);
    // Each placement's first triangle (one not drawn owns none), then the end.
    std::vector<std::uint32_t>& first_triangle = out_.instance_first_triangle;
    auto begin_placements_to = [&](std::size_t placement) {
      while (first_triangle.size() <= placement)
        first_triangle.push_back(std::uint32_t(mesh.triangles.size()));
    };
    out_.instance_nodes.resize(placements_);
    for (auto& [piece, world, pointer, placement] : instances_) {
      begin_placements_to(placement);
      out_.instance_nodes[placement] = pointer;
      const float volume = determinant(upper_left(world));
      if (!(std::abs(volume) > 0) || !std::isfinite(volume)) {
        doc_.warn(pointer, "its transform flattens or breaks its mesh, which is not drawn");
        continue;
      }
      TriangleMesh placed = piece->mesh;
      transform_mesh(placed, world);
      for (const Vec3& p : placed.positions)
        if (!all_finite(p)) doc_.fail(pointer, "its transform takes a vertex to infinity");
      for (const Vec3& n : placed.normals)
        if (!all_finite(n) || !(length(n) > 0.5f))
          doc_.fail(pointer, "its transform leaves a normal with no direction");
      const std::uint32_t material = materials_.slot_of(piece->material, out_.mesh.materials);
      const Color base = out_.mesh.materials[material].material.diffuse;
      if (!placed.colors.empty() && out_.mesh.materials[material].pbr &&
          !warned_colors_under_map_) {
        doc_.warn(pointer,
                  "COLOR_0 is not applied under Phong shading, where its material's "
                  "metallic-roughness or specular textures set the reflectances at each pixel");
        warned_colors_under_map_ = true;
      }
      const std::uint32_t first = std::uint32_t(mesh.positions.size());
      for (std::size_t v = 0; v < placed.positions.size(); ++v) {
        mesh.positions.push_back(placed.positions[v]);
        mesh.normals.push_back(placed.normals[v]);
        if (any_uvs) mesh.uvs.push_back(placed.uvs.empty() ? Vec2{0, 0} : placed.uvs[v]);
        if (any_vertex_alphas)
          mesh.vertex_alphas.push_back(placed.vertex_alphas.empty() ? 1.0f
                                                                    : placed.vertex_alphas[v]);
        if (any_second_uvs)
          mesh.second_uvs.push_back(placed.second_uvs.empty() ? Vec2{0, 0} : placed.second_uvs[v]);
        // A piece without them has w = 0: its frames come from its uvs.
        if (any_tangents)
          mesh.tangents.push_back(placed.tangents.empty() ? Vec4{} : placed.tangents[v]);
        // COLOR_0 multiplies the base colour (section 3.9.2); the mesh's colours replace rho_a
        // and rho_d, which the mapping makes equal, so the product is what they carry.
        if (any_colors)
          mesh.colors.push_back(placed.colors.empty() ? base : base * placed.colors[v]);
      }
      for (const auto& tri : placed.triangles) {
        mesh.triangles.push_back({tri[0] + first, tri[1] + first, tri[2] + first});
        mesh.triangle_materials.push_back(material);
      }
    }
    begin_placements_to(placements_);
  }
};

}  // namespace

Result<LoadedMesh> parse_gltf(std::string_view data, const std::string& name,
                              const std::optional<std::filesystem::path>& folder,
                              const MeshLimits& limits) {
  LoadedMesh out;
  try {
    Document doc = gltf_detail::read_document(data, name, folder, limits, out.warnings);
    AssetReader(doc, limits, out).read();
  } catch (const InputError& e) {
    return Error{printable(e.what())};
  } catch (const Json::exception& e) {
    return Error{printable(name + ": " + e.what())};
  }
  for (std::string& warning : out.warnings) warning = printable(warning);
  return out;
}

Result<LoadedMesh> load_gltf(const std::filesystem::path& path, const MeshLimits& limits) {
  if (auto refusal = refuse_model_file(path, limits.paths))
    return Error{printable(refusal->message)};
  auto file = mesh_detail::read_model_file(path, limits.max_file_bytes);
  if (!file) return file.error();
  return parse_gltf(file.value(), path.string(), path.parent_path(), limits);
}

}  // namespace phong
