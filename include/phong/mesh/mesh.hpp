// Indexed triangle meshes as every loader and primitive produces them and the renderer reads
// them: arrays of vertex attributes (structure of arrays) and index triples. Counter-clockwise
// triangles face the viewer (OpenGL's default front face). Normals are unit, per vertex.
#pragma once

#include "phong/lighting/light.hpp"
#include "phong/math/mat.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phong {

// A texture map as a model file names it, before its image is read: the image's path (resolved
// against the naming file's folder), the sampling and uv transform its options give, and where
// it is named ("spider.mtl:10"), for messages. An image inside the model file (a .glb's buffer
// view, a data: URI) comes with its encoded bytes, and image is then its name for the texture
// cache and messages ("Box.glb#/images/0").
struct TextureMapRef {
  std::filesystem::path image;
  std::shared_ptr<const std::vector<std::uint8_t>> embedded = nullptr;
  SamplerSettings sampler;
  Vec2 scale{1, 1}, offset{0, 0};
  Vec2 cross{0, 0};          // a rotation's cross terms, as TextureMap's
  float strength = 1;        // a normal map's: its tilt (x and y) scaled, MTL's -bm
  int uv_set = 0;            // 0: the mesh's uvs, 1: its second_uvs (glTF texCoord)
  bool reads_alpha = false;  // as TextureMap's (glTF specularTexture)
  // How the picture's RGB values are read: srgb for glTF's base colour and emissive textures,
  // linear (as stored) for MTL maps, data textures and scene maps unless they say otherwise.
  ColorEncoding encoding = ColorEncoding::linear;
  std::string where;
};

struct MeshMaterial {
  std::string name;
  Material material;
  PerMapSlot<std::optional<TextureMapRef>> maps{};         // MTL map_Kd, map_Ka, map_Ks, map_Ke
  std::optional<TextureMapRef> normal_map = std::nullopt;  // MTL norm, bump, map_Bump
  Sides sides = Sides::one;  // two: the file asks for both faces lit (glTF doubleSided)
  SurfaceAlpha alpha{};      // MTL d, Tr; glTF alphaMode, alphaCutoff, baseColorFactor's alpha
  std::optional<TextureMapRef> alpha_map = std::nullopt;  // MTL map_d
  // MTL map_Ns; glTF metallicRoughnessTexture, specular textures, occlusionTexture (its
  // strength: the ref's)
  PerPixelMap<std::optional<TextureMapRef>> pixel_maps{};
  std::optional<PbrMaterial> pbr =
      std::nullopt;  // glTF: the factors, with a metallic-roughness map
};

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // empty (to be generated) or one per position
  std::vector<Color> colors;  // empty or one per position: per-vertex diffuse and ambient
  // Empty or one per position, with colors: their alpha (glTF COLOR_0 of four components), in
  // [0, 1], which multiplies the surface's alpha where the material takes vertex colours.
  std::vector<float> vertex_alphas;
  // Empty or one per position: texture coordinates (s, t), as OpenGL's: (0, 0) is the picture's
  // bottom-left corner and 1 spans it once (OBJ vt, PLY u v).
  std::vector<Vec2> uvs;
  // Empty or one per position: a second set of texture coordinates (glTF TEXCOORD_1), as uvs,
  // for the maps that name it (TextureMapRef::uv_set).
  std::vector<Vec2> second_uvs;
  // Empty or one per position: a file's tangents (glTF TANGENT) for a normal map, xyz the
  // direction of increasing s and w the bitangent's sign (b = w n x t); w = 0 at a vertex the
  // file gave none, whose frame tangent_frames makes from the uvs.
  std::vector<Vec4> tangents;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_materials;  // empty or one per triangle, into materials
  std::vector<MeshMaterial> materials;            // the file's own (MTL), if any

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
};

// Appends vertex v of `from` to `to`: its position and each per-vertex attribute `from` has
// (normal, colour, uv), so a loader or a pass that splits vertices carries all of them.
void append_vertex(const TriangleMesh& from, std::uint32_t v, TriangleMesh& to);

struct Bounds {
  Vec3 min{}, max{};
  bool empty = true;
  void add(const Vec3& p);
};

Bounds bounds_of(const TriangleMesh& mesh);

// Angle-weighted vertex normals. Faces meeting at a vertex at more than crease_angle_deg are not
// smoothed together: that vertex is split, one copy per smooth group. Vertices at the same
// position (split for their uvs or colours: a texture seam) are smoothed as one. Degenerate
// triangles contribute nothing; a vertex with no usable face gets (0, 0, 0), which the lighting
// treats as "no orientation".
void generate_normals(TriangleMesh& mesh, float crease_angle_deg);

// The tangent frame of each vertex for a tangent-space normal map (MikkTSpace's idea, not its
// code): each triangle's directions of increasing s and t, from its edges and uvs, summed at its
// corners weighted by the triangle's area in uv; at each vertex the s direction is made
// orthogonal to the normal (Gram-Schmidt) and unit, and the t direction is n x tangent, negated
// where the uvs are mirrored. A vertex without usable uvs gets a tangent perpendicular to its
// normal. A vertex with a file's tangent (TriangleMesh::tangents, w not 0) takes it instead, made
// orthogonal to the normal and unit, with b = w n x t, as glTF defines it. Needs normals and uvs
// (one per position); tangents and bitangents get one per position.
void tangent_frames(const TriangleMesh& mesh, std::vector<Vec3>& tangents,
                    std::vector<Vec3>& bitangents);

// Merges vertices with bit-identical positions (STL stores each triangle's corners separately)
// and uvs: a uv seam stays split.
void weld_identical_positions(TriangleMesh& mesh);

// Applies a world_from_object transform to positions and normals (normals re-normalised, and
// triangle winding reversed if the transform mirrors, so fronts stay fronts).
void transform_mesh(TriangleMesh& mesh, const Mat4& world_from_object);

// Built-in primitives, centred on the origin.
TriangleMesh make_plane(float size, int segments);     // in y = 0, facing +y
TriangleMesh make_cube(float size);                    // flat faces
TriangleMesh make_sphere(float radius, int segments);  // segments around, segments/2 rings
TriangleMesh make_torus(float radius, float minor_radius, int segments);  // around +y

}  // namespace phong
