#include "phong/scene/world.hpp"

#include "phong/math/numbers.hpp"

#include <algorithm>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>

namespace phong {

namespace {

float radians(float degrees) { return degrees * std::numbers::pi_v<float> / 180; }

TextureMap read_map(const std::optional<TextureMapRef>& ref, TextureCache& textures,
                    std::vector<std::string>& warnings) {
  if (!ref) return {};
  auto texture = ref->embedded
                     ? textures.load_embedded(ref->image.string(), *ref->embedded, ref->encoding)
                     : textures.load(ref->image, ref->encoding);
  if (!texture) {
    // Once: every object of a scene material names its map again.
    const std::string warning =
        ref->where + ": texture " + texture.error().message + "; the material's own colour is used";
    if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end())
      warnings.push_back(warning);
    return {};
  }
  return {texture.value(),     ref->sampler, ref->scale,  ref->offset,
          ref->image.string(), ref->cross,   ref->uv_set, ref->reads_alpha};
}

// The maps a material names (a scene's NamedMaterial or a model file's MeshMaterial).
template <class NamingMaterial>
SurfaceMaps read_maps(const NamingMaterial& m, TextureCache& textures,
                      std::vector<std::string>& warnings) {
  SurfaceMaps maps;
  for (MapSlot slot : kMapSlots) maps[slot] = read_map(m.maps[slot], textures, warnings);
  maps.normal = read_map(m.normal_map, textures, warnings);
  if (m.normal_map) maps.normal_strength = m.normal_map->strength;
  maps.opacity = read_map(m.alpha_map, textures, warnings);
  for (PixelMap p : kPixelMaps) maps.pixel[p] = read_map(m.pixel_maps[p], textures, warnings);
  if (m.pixel_maps.occlusion) maps.pixel.occlusion_strength = m.pixel_maps.occlusion->strength;
  return maps;
}

template <class NamingMaterial>
bool names_maps(const NamingMaterial& m) {
  return m.normal_map || m.alpha_map ||
         std::any_of(std::begin(kMapSlots), std::end(kMapSlots),
                     [&](MapSlot slot) { return bool(m.maps[slot]); }) ||
         std::any_of(std::begin(kPixelMaps), std::end(kPixelMaps),
                     [&](PixelMap p) { return bool(m.pixel_maps[p]); });
}

// Whether a scene's material still says what the scene made for a model (model_scene.cpp)
// wrote for the model's material, number for number as written (tidy_number) and read back:
// then the model's metallic-roughness factors still hold; edited colours are lit as given.
bool as_written_for(const Material& model, const Material& scene) {
  const auto same = [](float written, float read) { return float(tidy_number(written)) == read; };
  const auto same_color = [&](const Color& a, const Color& b) {
    return same(a.r, b.r) && same(a.g, b.g) && same(a.b, b.b);
  };
  return same_color(model.ambient, scene.ambient) && same_color(model.diffuse, scene.diffuse) &&
         same_color(model.specular, scene.specular) && same_color(model.emissive, scene.emissive) &&
         same(model.shininess, scene.shininess);
}

Result<TriangleMesh> make_primitive(const PrimitiveSpec& p) {
  switch (p.kind) {
    case PrimitiveKind::plane: return make_plane(p.size, p.segments);
    case PrimitiveKind::cube: return make_cube(p.size);
    case PrimitiveKind::sphere: return make_sphere(p.radius, p.segments);
    case PrimitiveKind::torus: return make_torus(p.radius, p.minor_radius, p.segments);
    case PrimitiveKind::teapot: return make_teapot(PHONG_TEAPOT_PATCHES, p.size, p.segments);
  }
  return TriangleMesh{};
}

// Gouraud shades each vertex with one material, so a vertex shared by triangles of different
// materials is duplicated, once per material.
void split_vertices_by_material(TriangleMesh& mesh) {
  if (mesh.triangle_materials.empty()) return;
  std::unordered_map<std::uint64_t, std::uint32_t> index_of;
  TriangleMesh out;
  out.triangles.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::array<std::uint32_t, 3> tri;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = mesh.triangles[t][k];
      std::uint64_t key = std::uint64_t(v) << 32 | mesh.triangle_materials[t];
      auto [it, inserted] = index_of.try_emplace(key, std::uint32_t(out.positions.size()));
      if (inserted) {
        append_vertex(mesh, v, out);
      }
      tri[k] = it->second;
    }
    out.triangles.push_back(tri);
  }
  mesh.positions = std::move(out.positions);
  mesh.normals = std::move(out.normals);
  mesh.colors = std::move(out.colors);
  mesh.uvs = std::move(out.uvs);
  mesh.second_uvs = std::move(out.second_uvs);
  mesh.vertex_alphas = std::move(out.vertex_alphas);
  mesh.tangents = std::move(out.tangents);
  mesh.triangles = std::move(out.triangles);
}

// Appends an object's per-vertex values to the world's, moved when the world has none yet (the
// first object: a big model's arrays are not copied).
template <class T>
void append_values(std::vector<T>& to, std::vector<T>& from) {
  if (to.empty())
    to = std::move(from);
  else
    to.insert(to.end(), from.begin(), from.end());
}

// What a loader would refuse in a file: indices out of range, attribute counts that disagree,
// numbers that are not finite.
std::optional<std::string> find_mesh_data_problem(const TriangleMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    return std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " positions";
  if (!mesh.colors.empty() && mesh.colors.size() != n)
    return std::to_string(mesh.colors.size()) + " colors for " + std::to_string(n) + " positions";
  if (!mesh.uvs.empty() && mesh.uvs.size() != n)
    return std::to_string(mesh.uvs.size()) + " uvs for " + std::to_string(n) + " positions";
  if (!mesh.vertex_alphas.empty() && mesh.vertex_alphas.size() != n)
    return std::to_string(mesh.vertex_alphas.size()) + " vertex alphas for " + std::to_string(n) +
           " positions";
  if (!mesh.vertex_alphas.empty() && mesh.colors.empty()) return "vertex alphas without colours";
  for (std::size_t i = 0; i < mesh.vertex_alphas.size(); ++i)
    if (!(mesh.vertex_alphas[i] >= 0 && mesh.vertex_alphas[i] <= 1))
      return "vertex alpha " + std::to_string(i) + " is outside [0, 1]";
  if (!mesh.second_uvs.empty() && mesh.second_uvs.size() != n)
    return std::to_string(mesh.second_uvs.size()) + " second uvs for " + std::to_string(n) +
           " positions";
  if (!mesh.tangents.empty() && mesh.tangents.size() != n)
    return std::to_string(mesh.tangents.size()) + " tangents for " + std::to_string(n) +
           " positions";
  if (!mesh.triangle_materials.empty() || !mesh.materials.empty())
    return std::string("in-memory meshes carry no materials (give the object a \"material\")");
  for (std::size_t i = 0; i < n; ++i)
    if (!all_finite(mesh.positions[i])) return "position " + std::to_string(i) + " is not finite";
  for (std::size_t i = 0; i < mesh.normals.size(); ++i)
    if (!all_finite(mesh.normals[i])) return "normal " + std::to_string(i) + " is not finite";
  for (std::size_t i = 0; i < mesh.colors.size(); ++i)
    if (!all_finite(mesh.colors[i])) return "color " + std::to_string(i) + " is not finite";
  for (std::size_t i = 0; i < mesh.uvs.size(); ++i)
    if (!all_finite(mesh.uvs[i])) return "uv " + std::to_string(i) + " is not finite";
  for (std::size_t i = 0; i < mesh.second_uvs.size(); ++i)
    if (!all_finite(mesh.second_uvs[i])) return "second uv " + std::to_string(i) + " is not finite";
  for (std::size_t i = 0; i < mesh.tangents.size(); ++i)
    if (!all_finite(mesh.tangents[i])) return "tangent " + std::to_string(i) + " is not finite";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t])
      if (v >= n)
        return "triangle " + std::to_string(t) + ": index " + std::to_string(v) +
               " out of range (the mesh has " + std::to_string(n) + " vertices)";
  return std::nullopt;
}

std::filesystem::path key_of(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path key =
      std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return ec ? path : key;
}

// A copy of what files keeps for path, or (files null) the file read for this world alone;
// what files kept, at the path's last use in the scene when files hands over.
Result<LoadedMesh> load_model(const std::filesystem::path& path, const MeshLimits& limits,
                              MeshFiles* files, bool last_use) {
  if (!files) return load_mesh(path, limits);
  if (last_use && files->hands_over()) return files->take(path, limits);
  auto kept = files->read(path, limits);
  if (!kept) return kept.error();
  return *kept.value();
}

}  // namespace

std::size_t World::object_of_triangle(std::uint32_t triangle) const {
  auto it = std::upper_bound(object_first_triangle.begin(), object_first_triangle.end(), triangle);
  return std::size_t(it - object_first_triangle.begin()) - 1;
}

Mat4 world_from_object(const Transform& t) {
  return translation(t.translate) * rotation_z(radians(t.rotate_deg.z)) *
         rotation_y(radians(t.rotate_deg.y)) * rotation_x(radians(t.rotate_deg.x)) *
         scaling(t.scale);
}

Result<const LoadedMesh*> MeshFiles::read(const std::filesystem::path& path,
                                          const MeshLimits& limits) {
  std::filesystem::path key = key_of(path);
  // Size and time before the read: a file changed during the read then differs next time.
  std::error_code size_error, time_error;
  const std::uintmax_t size = std::filesystem::file_size(path, size_error);
  const std::filesystem::file_time_type modified =
      std::filesystem::last_write_time(path, time_error);
  const bool known = !size_error && !time_error;
  if (auto it = read_.find(key); it != read_.end()) {
    if (known && it->second.size == size && it->second.modified == modified &&
        it->second.limits == limits) {
      it->second.last_use = ++uses_;
      return &it->second.mesh;
    }
    read_.erase(it);
  }
  auto loaded = load_mesh(path, limits);
  if (!loaded) return loaded.error();
  if (!known) {  // nothing to check a copy against later: keep it only for this call
    unchecked_ = std::move(loaded).value();
    return &unchecked_;
  }
  if (most_files_ && read_.size() >= most_files_)
    read_.erase(std::min_element(read_.begin(), read_.end(), [](const auto& a, const auto& b) {
      return a.second.last_use < b.second.last_use;
    }));
  Kept& kept = read_[std::move(key)];
  kept = {std::move(loaded).value(), size, modified, limits, ++uses_};
  return &kept.mesh;
}

Result<LoadedMesh> MeshFiles::take(const std::filesystem::path& path, const MeshLimits& limits) {
  auto kept = read(path, limits);
  if (!kept) return kept.error();
  if (kept.value() == &unchecked_) return std::move(unchecked_);
  auto it = read_.find(key_of(path));
  LoadedMesh mesh = std::move(it->second.mesh);
  read_.erase(it);
  return mesh;
}

namespace {

// Whether each object is the last in the scene to name its model file (false for the others).
std::vector<bool> last_uses_of_files(const Scene& scene) {
  std::vector<bool> last(scene.objects.size(), false);
  std::set<std::filesystem::path> later;
  for (std::size_t i = scene.objects.size(); i-- > 0;)
    if (auto* file = std::get_if<MeshFileSpec>(&scene.objects[i].source))
      last[i] = later.insert(key_of(file->path)).second;
  return last;
}

}  // namespace

Result<World> build_world(const Scene& scene, const MeshLimits& limits, MeshFiles* files,
                          TextureCache* textures) {
  TextureCache own_textures;
  if (!textures) textures = &own_textures;
  World world;
  bool any_colors = false, any_uvs = false, any_second_uvs = false, any_vertex_alphas = false,
       any_tangents = false;
  std::vector<TriangleMesh> meshes;
  std::vector<std::vector<SurfaceMaterial>> object_materials;
  std::vector<std::vector<std::string>> object_material_names;
  std::vector<std::vector<std::uint32_t>> object_instances;  // each one's first triangles
  std::vector<std::vector<std::string>> object_instance_nodes;
  std::size_t total_triangles = 0;
  const std::vector<bool> last_use = last_uses_of_files(scene);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& object = scene.objects[i];
    TriangleMesh mesh;
    // The triangles the object's instances begin at, in its mesh; one instance if none.
    std::vector<std::uint32_t> instances;
    std::vector<std::string> instance_nodes;
    if (auto* file = std::get_if<MeshFileSpec>(&object.source)) {
      auto loaded = load_model(file->path, limits, files, last_use[i]);
      if (!loaded) return Error{loaded.error().message + " (scene " + object.pointer + ")"};
      for (auto& w : loaded.value().warnings) world.warnings.push_back(std::move(w));
      mesh = std::move(loaded.value().mesh);
      instances = std::move(loaded.value().instance_first_triangle);
      instance_nodes = std::move(loaded.value().instance_nodes);
    } else if (auto* data = std::get_if<MeshDataSpec>(&object.source)) {
      if (!data->mesh) return Error{scene.file.string() + " " + object.pointer + "/mesh: no mesh"};
      if (auto problem = find_mesh_data_problem(*data->mesh))
        return Error{scene.file.string() + " " + object.pointer + "/mesh (" + data->label +
                     "): " + *problem};
      mesh = *data->mesh;
    } else {
      auto made = make_primitive(std::get<PrimitiveSpec>(object.source));
      if (!made) return Error{made.error().message + " (scene " + object.pointer + ")"};
      mesh = std::move(made).value();
    }
    total_triangles += mesh.triangle_count();
    if (total_triangles > limits.max_triangles)
      return Error{scene.file.string() + " " + object.pointer + ": the scene has more than " +
                   std::to_string(limits.max_triangles) +
                   " triangles (raise the limit with --max-triangles)"};
    if (mesh.normals.empty()) generate_normals(mesh, object.crease_angle_deg);

    // Materials: the scene's override, else the file's own, else the default.
    VertexColors vc =
        mesh.colors.empty() ? VertexColors::ignored : VertexColors::ambient_and_diffuse;
    std::vector<SurfaceMaterial> materials;
    std::vector<std::string> names;
    if (object.material) {
      const NamedMaterial& named = *scene.find_material(*object.material);
      materials.push_back(
          {named.material, vc, read_maps(named, *textures, world.warnings), named.alpha});
      names.push_back(*object.material);
      mesh.triangle_materials.clear();
    } else if (!mesh.materials.empty()) {
      for (const MeshMaterial& m : mesh.materials) {
        // A scene material of the same name replaces the file's colours, and its maps if it
        // names any: the scene made for a model lists the model's materials so that --set
        // reaches them.
        const NamedMaterial* named = scene.find_material(m.name);
        const bool named_maps = named && names_maps(*named);
        SurfaceMaterial surface{named ? named->material : m.material, vc,
                                named_maps ? read_maps(*named, *textures, world.warnings)
                                           : read_maps(m, *textures, world.warnings),
                                named ? named->alpha : m.alpha};
        // A metallic-roughness map sets the reflectances per pixel from the model's factors:
        // kept while the scene's colours are the model's, left out (said) once edited.
        if (m.pbr && !named_maps) {
          if (!named || as_written_for(m.material, named->material))
            surface.pbr = m.pbr;
          else if (surface.maps.pixel.metallic_roughness)
            world.warnings.push_back("material \"" + m.name +
                                     "\": its colours were set, so its metallic-roughness map is "
                                     "not applied");
        }
        materials.push_back(std::move(surface));
        names.push_back(m.name);
      }
      if (materials.size() > 1) split_vertices_by_material(mesh);
    } else {
      materials.push_back({Material{}, vc});
      names.push_back("(default)");
      mesh.triangle_materials.clear();
    }
    Mat4 m = world_from_object(object.transform);
    if (!(std::abs(determinant(upper_left(m))) > 0))
      return Error{scene.file.string() + " " + object.pointer + "/transform: is singular"};
    transform_mesh(mesh, m);
    any_colors = any_colors || !mesh.colors.empty();
    any_uvs = any_uvs || !mesh.uvs.empty();
    any_second_uvs = any_second_uvs || !mesh.second_uvs.empty();
    any_vertex_alphas = any_vertex_alphas || !mesh.vertex_alphas.empty();
    any_tangents = any_tangents || !mesh.tangents.empty();
    meshes.push_back(std::move(mesh));
    object_materials.push_back(std::move(materials));
    object_material_names.push_back(std::move(names));
    if (!instances.empty()) instances.pop_back();  // the end: the next object's first triangle
    if (instances.empty()) instances.push_back(0);
    instance_nodes.resize(instances.size());
    object_instances.push_back(std::move(instances));
    object_instance_nodes.push_back(std::move(instance_nodes));
  }

  TriangleMesh& out = world.mesh;
  std::size_t material_count = 0;
  for (const auto& materials : object_materials) material_count += materials.size();
  const bool one_material = material_count <= 1;  // no triangle_materials (World)
  if (meshes.size() > 1) {                        // one object's triangles are moved in
    out.triangles.reserve(total_triangles);
    if (!one_material) out.triangle_materials.reserve(total_triangles);
  }
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    TriangleMesh& mesh = meshes[i];
    std::uint32_t vertex_base = std::uint32_t(out.positions.size());
    std::uint32_t material_base = std::uint32_t(world.materials.size());
    world.object_first_triangle.push_back(std::uint32_t(out.triangles.size()));
    for (std::size_t k = 0; k < object_instances[i].size(); ++k) {
      world.instance_first_triangle.push_back(std::uint32_t(out.triangles.size()) +
                                              object_instances[i][k]);
      world.instance_objects.push_back(std::uint32_t(i));
      world.instance_nodes.push_back(std::move(object_instance_nodes[i][k]));
    }
    append_values(out.positions, mesh.positions);
    append_values(out.normals, mesh.normals);
    if (any_colors && mesh.colors.empty())
      mesh.colors.assign(mesh.positions.size(), Color{1, 1, 1});
    append_values(out.colors, mesh.colors);
    // An object without uvs samples its maps (if any) at (0, 0), as OpenGL does with the
    // texture coordinate's default; one without a second set samples its first.
    if (any_uvs && mesh.uvs.empty()) mesh.uvs.assign(mesh.positions.size(), Vec2{});
    if (any_second_uvs && mesh.second_uvs.empty())
      mesh.second_uvs = mesh.uvs.empty() ? std::vector<Vec2>(mesh.positions.size()) : mesh.uvs;
    if (any_vertex_alphas && mesh.vertex_alphas.empty())
      mesh.vertex_alphas.assign(mesh.positions.size(), 1.0f);
    // w = 0: no tangent given, the frame made from the uvs (tangent_frames).
    if (any_tangents && mesh.tangents.empty()) mesh.tangents.assign(mesh.positions.size(), Vec4{});
    append_values(out.uvs, mesh.uvs);
    append_values(out.second_uvs, mesh.second_uvs);
    append_values(out.vertex_alphas, mesh.vertex_alphas);
    append_values(out.tangents, mesh.tangents);
    if (vertex_base == 0 && out.triangles.empty()) {
      out.triangles = std::move(mesh.triangles);
    } else {
      for (const auto& tri : mesh.triangles)
        out.triangles.push_back({tri[0] + vertex_base, tri[1] + vertex_base, tri[2] + vertex_base});
    }
    const std::size_t triangles = out.triangles.size() - out.triangle_materials.size();
    if (!one_material && material_base == 0 && out.triangle_materials.empty() &&
        mesh.triangle_materials.size() == triangles) {
      out.triangle_materials = std::move(mesh.triangle_materials);
    } else if (!one_material) {
      for (std::size_t t = 0; t < triangles; ++t)
        out.triangle_materials.push_back(
            material_base + (mesh.triangle_materials.empty() ? 0 : mesh.triangle_materials[t]));
    }
    mesh = {};  // given to the world: a big model is not held twice while the next is added
    world.materials.insert(world.materials.end(), object_materials[i].begin(),
                           object_materials[i].end());
    world.material_names.insert(world.material_names.end(), object_material_names[i].begin(),
                                object_material_names[i].end());
  }
  world.object_first_triangle.push_back(std::uint32_t(out.triangles.size()));
  world.instance_first_triangle.push_back(std::uint32_t(out.triangles.size()));
  if (world.materials.empty()) world.materials.push_back({Material{}, VertexColors::ignored});
  return world;
}

}  // namespace phong
