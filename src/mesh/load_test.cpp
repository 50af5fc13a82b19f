#include "phong/mesh/load.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include <sys/resource.h>

namespace phong {
namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& content) {
  auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

std::string error_of(const std::string& name, const std::string& content) {
  auto r = load_mesh(write_temp(name, content));
  return r ? "(no error)" : r.error().message;
}

TEST(Obj, ReadsAQuadAsTwoTriangles) {
  auto r = load_mesh(write_temp("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.triangle_count(), 2u);
  EXPECT_TRUE(r.value().mesh.normals.empty());
}

TEST(Obj, ResolvesNegativeIndicesAndSlashForms) {
  auto r = load_mesh(write_temp(
      "neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf -3/1/1 -2/1/1 -1/1/1\n"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  ASSERT_EQ(r.value().mesh.normals.size(), 3u);
}

TEST(Obj, RejectsTheTalosNegativeIndexOverflow) {
  // TALOS-2020-1212: "f -1 -2 -9" with 3 vertices. tinyobjloader 2.0.0rc10 yields index -6.
  EXPECT_EQ(error_of("talos.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -9\n"),
            (std::filesystem::path(::testing::TempDir()) / "talos.obj").string() +
                ":4:9: vertex index -9 out of range (3 vertices so far)");
}

TEST(Obj, RejectsAnOutOfRangeIndexWithLineAndColumn) {
  std::string e = error_of("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 913\n");
  EXPECT_NE(e.find("range.obj:4:7: vertex index 913 out of range"), std::string::npos) << e;
}

TEST(Obj, RejectsNaNInsteadOfReadingZero) {
  std::string e = error_of("nan.obj", "v 0 nan 0\n");
  EXPECT_NE(e.find("nan.obj:1:5: \"nan\" is not a finite number"), std::string::npos) << e;
}

TEST(Obj, ReadsVertexColours) {
  auto r =
      load_mesh(write_temp("colour.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n"));
  ASSERT_TRUE(r);
  ASSERT_EQ(r.value().mesh.colors.size(), 3u);
  EXPECT_EQ(r.value().mesh.colors[1], (Color{0, 1, 0}));
}

TEST(Obj, ReadsTextureCoordinatesAndSplitsAVertexAtAUvSeam) {
  // Two triangles share vertices 1 and 3, but vertex 3 has another uv in the second: a seam.
  auto r = load_mesh(write_temp("uv.obj",
                                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.25 0.7\nvn 0 0 1\n"
                                "f 1/1/1 2/2/1 3/3/1\nf 1/1 3/5 4/4\n"));
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& mesh = r.value().mesh;
  ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
  EXPECT_EQ(mesh.positions.size(), 5u);  // 4 positions, vertex 3 twice
  const auto& second = mesh.triangles[1];
  EXPECT_EQ(mesh.uvs[second[1]].x, 0.5f);
  EXPECT_EQ(mesh.uvs[second[1]].y, 0.25f);  // the w of "vt u v w" is not used
  EXPECT_EQ(mesh.positions[second[1]], (Vec3{1, 1, 0}));
  EXPECT_EQ(mesh.uvs[mesh.triangles[0][2]].x, 1.0f);
}

TEST(Obj, GivesCornersWithoutATextureCoordinateZeroAndSaysSo) {
  auto r = load_mesh(write_temp("some_uv.obj",
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                "vt 0.5\nf 1/1 2/1 3/1\nf 2 4 3\n"));
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& mesh = r.value().mesh;
  ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
  EXPECT_EQ(mesh.uvs[mesh.triangles[0][0]].x, 0.5f);  // "vt u": v is 0
  EXPECT_EQ(mesh.uvs[mesh.triangles[0][0]].y, 0.0f);
  EXPECT_EQ(mesh.uvs[mesh.triangles[1][1]].x, 0.0f);
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_NE(r.value().warnings[0].find("3 face corners have no texture coordinate"),
            std::string::npos)
      << r.value().warnings[0];
}

TEST(Obj, RejectsATextureCoordinateIndexOutOfRangeWithLineAndColumn) {
  std::string e = error_of("vt_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/2\n");
  EXPECT_NE(e.find("vt_range.obj:5:11: texture coordinate index 2 out of range (1 texture "
                   "coordinate so far)"),
            std::string::npos)
      << e;
}

TEST(Mtl, ReadsNsZeroWithASpecularColourAsNoHighlightAndSaysSo) {
  // 3ds Max's exports (assimp's regr01.mtl) say Ns 0 with Ks 0.9: (h.n)^0 = 1 would light every
  // lit point with the whole Ks, drawing the model white.
  auto r = parse_mtl(
      "newmtl base\nKs 0.9 0.9 0.9\nNs 0\nnewmtl matte\nNs 0\n"
      "newmtl shiny\nNs 0\nKs 0.5\nNs 20\n",
      "max.mtl");
  ASSERT_TRUE(r) << r.error().message;
  const auto& m = r.value().materials;
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].material.specular, Color{});
  EXPECT_EQ(m[1].material.specular, Color{});             // nothing to change: no warning
  EXPECT_EQ(m[2].material.specular, splat<Color>(0.5f));  // its Ns is 20 in the end
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_EQ(r.value().warnings[0],
            "max.mtl:1: material \"base\" has Ns 0 with a specular colour: read as no highlight "
            "(Ks 0)");
}

TEST(Mtl, ReadsDissolveAndTransparencyAsAlphaAndBlendsSeeThroughMaterials) {
  auto r = parse_mtl(
      "newmtl solid\nd 1.0\nnewmtl glass\nd 0.25\nnewmtl tr\nTr 0.75\n"
      "newmtl halo\nd -halo 0.5\nnewmtl leaves\nmap_d leaves_alpha.png\n",
      "alpha.mtl");
  ASSERT_TRUE(r) << r.error().message;
  const auto& m = r.value().materials;
  ASSERT_EQ(m.size(), 5u);
  EXPECT_EQ(m[0].alpha.mode, AlphaMode::opaque);
  EXPECT_EQ(m[1].alpha.mode, AlphaMode::blend);
  EXPECT_FLOAT_EQ(m[1].alpha.alpha, 0.25f);
  EXPECT_EQ(m[2].alpha.mode, AlphaMode::blend);
  EXPECT_FLOAT_EQ(m[2].alpha.alpha, 0.25f);
  EXPECT_FLOAT_EQ(m[3].alpha.alpha, 0.5f);
  EXPECT_EQ(m[4].alpha.mode, AlphaMode::blend);
  EXPECT_FLOAT_EQ(m[4].alpha.alpha, 1.0f);
  ASSERT_TRUE(m[4].alpha_map);
  EXPECT_EQ(m[4].alpha_map->image.filename(), "leaves_alpha.png");
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_EQ(r.value().warnings[0], "alpha.mtl:8: d -halo is not applied (read as d)");
}

TEST(Mtl, ReadsMapNsAsAShininessMapWithItsOptions) {
  auto r =
      parse_mtl("newmtl rough\nNs 96.078431\nmap_Ns -s 2 2 1 -imfchan l gloss.png\n", "ns.mtl");
  ASSERT_TRUE(r) << r.error().message;
  const MeshMaterial& m = r.value().materials.at(0);
  ASSERT_TRUE(m.pixel_maps.shininess);
  EXPECT_EQ(m.pixel_maps.shininess->image.filename(), "gloss.png");
  EXPECT_EQ(m.pixel_maps.shininess->scale, (Vec2{2, 2}));
  EXPECT_FLOAT_EQ(m.material.shininess, 96.078431f);
  // The option phong does not apply is warned about; map_Ns itself no longer is.
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_NE(r.value().warnings[0].find("-imfchan"), std::string::npos) << r.value().warnings[0];
}

TEST(Mtl, RefusesADissolveOutsideZeroToOne) {
  auto r = parse_mtl("newmtl m\nd 1.5\n", "d.mtl");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("d.mtl:2:3: d must be 0 to 1"), std::string::npos)
      << r.error().message;
}

TEST(Obj, ReadsAGreyMtlColourFromOneValue) {
  write_temp("grey.mtl", "newmtl g\nKd 0.5\nKs 0.25 0.5 1\nNs 20\n");
  auto r = load_mesh(
      write_temp("grey.obj", "mtllib grey.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl g\nf 1 2 3\n"));
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r.value().mesh.materials.size(), 1u);
  EXPECT_EQ(r.value().mesh.materials[0].material.diffuse, (Color{0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(r.value().mesh.materials[0].material.specular, (Color{0.25f, 0.5f, 1}));
  EXPECT_EQ(r.value().mesh.materials[0].material.shininess, 20);
}

// Each triangle's signed area seen from +z, summed, and whether all wind the same way.
struct Winding {
  double area = 0;
  bool all_counter_clockwise = true;
};
Winding winding_of(const TriangleMesh& m) {
  Winding w;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    const double z = (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (c.x - a.x);
    w.area += z / 2;
    if (z < 0) w.all_counter_clockwise = false;
  }
  return w;
}

TEST(Obj, TriangulatesAPolygonWithAHoleJoinedByABridgeAsARing) {
  // A 4 x 4 square, a bridge from its corner 1 to the 2 x 2 hole's corner 5, the hole walked
  // clockwise, and back over the bridge: 12 units of area, every triangle counter-clockwise.
  auto r = load_mesh(write_temp("keyhole.obj",
                                "v -2 -2 0\nv 2 -2 0\nv 2 2 0\nv -2 2 0\n"
                                "v -1 -1 0\nv -1 1 0\nv 1 1 0\nv 1 -1 0\n"
                                "f 1 2 3 4 1 5 6 7 8 5\n"));
  ASSERT_TRUE(r) << r.error().message;
  const Winding w = winding_of(r.value().mesh);
  EXPECT_DOUBLE_EQ(w.area, 12);
  EXPECT_TRUE(w.all_counter_clockwise);
  EXPECT_EQ(r.value().mesh.triangle_count(), 8u);  // 10 corners
}

TEST(Obj, TriangulatesAssimpsRingPolygonWithOneWinding) {
  // concave_polygon.obj: one 66-corner face, a ring whose bridge repeats two corners. Drawn as
  // a fan it was a solid disc of mixed windings.
  auto r = load_mesh(std::string(PHONG_ASSIMP_MODELS) + "/OBJ/concave_polygon.obj");
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& mesh = r.value().mesh;
  Vec3 first{};
  int agreeing = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 n = cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                         mesh.positions[t[2]] - mesh.positions[t[0]]);
    if (length(n) == 0) continue;
    if (first == Vec3{}) first = n;
    agreeing += dot(n, first) > 0 ? 1 : -1;
  }
  EXPECT_EQ(std::size_t(agreeing), mesh.triangle_count());
}

TEST(Obj, TriangulatesAConcavePolygonInsideItsOutline) {
  // An L shape: a fan from vertex 1 would put a triangle across the notch.
  auto r = load_mesh(write_temp(
      "ell.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n"));
  ASSERT_TRUE(r);
  const TriangleMesh& m = r.value().mesh;
  ASSERT_EQ(m.triangle_count(), 4u);
  double area = 0;
  for (const auto& t : m.triangles) {
    Vec3 c = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    EXPECT_GT(c.z, 0);  // same winding as the polygon
    area += 0.5 * c.z;
  }
  EXPECT_NEAR(area, 3.0, 1e-6);  // an L of three unit squares: no overlap, no notch
}

// A comb: teeth of height 1 along x, closed by a bar below; corners counter-clockwise.
std::vector<Vec3> comb(int teeth_corners) {
  std::vector<Vec3> p;
  for (int i = 0; i < teeth_corners; ++i) p.push_back({float(i), i % 2 == 0 ? 0.0f : 1.0f, 0});
  p.push_back({float(teeth_corners), -5, 0});
  p.push_back({-1, -5, 0});
  std::reverse(p.begin(), p.end());
  return p;
}

TEST(Triangulate, ClipsASmallConcaveCombExactly) {
  const std::vector<Vec3> p = comb(61);  // 63 corners: within the work budget
  std::vector<std::uint32_t> polygon(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) polygon[i] = std::uint32_t(i);
  std::vector<std::array<std::uint32_t, 3>> out;
  triangulate_polygon(p, polygon, out);
  ASSERT_EQ(out.size(), p.size() - 2);
  double area = 0;
  for (const auto& t : out) {
    Vec3 c = cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
    EXPECT_GT(c.z, 0);  // no triangle across a notch
    area += 0.5 * c.z;
  }
  // Shoelace area of the polygon itself.
  double expected = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    expected += 0.5 * (double(a.x) * b.y - double(b.x) * a.y);
  }
  EXPECT_NEAR(area, expected, 1e-3);
}

TEST(Triangulate, FinishesAHugeConcaveCombWithEveryCornerUsed) {
  // 20002 corners took 12 s of CPU before ear clipping got a work budget; now it is bounded
  // (the remainder is fanned), and the result is still n - 2 triangles over the polygon's corners.
  const std::vector<Vec3> p = comb(20000);
  std::vector<std::uint32_t> polygon(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) polygon[i] = std::uint32_t(i);
  std::vector<std::array<std::uint32_t, 3>> out;
  triangulate_polygon(p, polygon, out);
  ASSERT_EQ(out.size(), p.size() - 2);
  for (const auto& t : out)
    for (std::uint32_t i : t) EXPECT_LT(i, p.size());
}

TEST(Obj, RejectsUtf16) {
  std::string e = error_of("utf16.obj", std::string("\xff\xfev\0 \0", 6));
  EXPECT_NE(e.find("UTF-16"), std::string::npos) << e;
}

TEST(Obj, RejectsAFileWithNoFaces) {
  EXPECT_NE(error_of("points.obj", "v 0 0 0\nv 1 1 1\np 1 2\n").find("no faces"),
            std::string::npos);
}

TEST(Ply, ReadsAsciiWithColours) {
  auto r = load_mesh(write_temp("tri.ply",
                                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nproperty uchar red\n"
                                "property uchar green\nproperty uchar blue\nelement face 1\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.triangle_count(), 1u);
  EXPECT_EQ(r.value().mesh.colors[0], (Color{1, 0, 0}));
}

TEST(Ply, ReadsTextureCoordinatesByEachNameExportersUse) {
  for (auto [u, v] : {std::pair{"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}}) {
    auto r = load_mesh(write_temp(
        "uv.ply", std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                              "property float y\nproperty float z\nproperty float ") +
                      u + "\nproperty float " + v +
                      "\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0.25 0.75\n3 0 1 2\n"));
    ASSERT_TRUE(r) << r.error().message;
    const TriangleMesh& mesh = r.value().mesh;
    ASSERT_EQ(mesh.uvs.size(), 3u) << u;
    EXPECT_EQ(mesh.uvs[2].x, 0.25f);
    EXPECT_EQ(mesh.uvs[2].y, 0.75f);
  }
}

TEST(Ply, RejectsAHeaderWithoutEndHeaderInsteadOfHanging) {
  std::string e = error_of("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_NE(e.find("no \"end_header\""), std::string::npos) << e;
}

TEST(Ply, RejectsACountTheFileCannotHold) {
  std::string e = error_of("huge.ply",
                           "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                           "property float x\nproperty float y\nproperty float z\nend_header\n");
  EXPECT_NE(e.find("bytes left can hold (truncated?)"), std::string::npos) << e;
}

TEST(Ply, RejectsASecondVertexElement) {
  // Found by the binary PLY fuzzers: a second vertex element without the first one's colours
  // left fewer colours than positions.
  std::string e = error_of("twice.ply",
                           "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nproperty uchar red\n"
                           "property uchar green\nproperty uchar blue\nelement vertex 1\n"
                           "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                           "property list uchar int vertex_indices\nend_header\n"
                           "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n2 2 2\n3 0 1 3\n");
  EXPECT_NE(e.find("twice.ply:10:9: a second vertex element"), std::string::npos) << e;
}

TEST(Ply, RejectsAnOutOfRangeFaceIndex) {
  std::string e = error_of("badindex.ply",
                           "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 1\n"
                           "property list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  EXPECT_NE(e.find("vertex index 7 out of range (3 vertices)"), std::string::npos) << e;
}

TEST(Ply, NamesAFaceIndexThatIsNoIndexAsTheFileWroteIt) {
  // Found by the ascii PLY fuzzer: 1e19 was converted to int64 for the message, which is
  // undefined (it printed -9223372036854775808). Whole numbers are named exactly, others as floats.
  auto error_for_index = [](const std::string& type, const std::string& index) {
    return error_of("index.ply",
                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list uchar " +
                        type +
                        " vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n0 1 0\n3 0 1 " +
                        index + "\n");
  };
  struct Case {
    const char *type, *index, *shown;
  };
  for (Case c : {Case{"float", "1e19", "1e+19"}, Case{"double", "-1e19", "-1e+19"},
                 Case{"float", "1.5", "1.5"}, Case{"uint", "4294967295", "4294967295"},
                 Case{"int", "-3", "-3"}}) {
    std::string e = error_for_index(c.type, c.index);
    EXPECT_NE(e.find(std::string("index.ply:13: face index ") + c.shown + " is not a valid index"),
              std::string::npos)
        << c.index << ": " << e;
  }
}

TEST(Stl, ReadsAsciiAndWeldsCorners) {
  auto r = load_mesh(
      write_temp("two.stl",
                 "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                 "vertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\n"
                 "vertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.triangle_count(), 2u);
  EXPECT_EQ(r.value().mesh.vertex_count(), 4u);
}

TEST(Stl, TellsBinaryFromAsciiBySizeNotBySolid) {
  // A binary file whose 80-byte header starts with "solid", as some exporters write.
  std::string data(84 + 50, '\0');
  std::memcpy(data.data(), "solid binary", 12);
  data[80] = 1;
  float coords[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(data.data() + 84 + 12, coords, sizeof coords);
  auto r = load_mesh(write_temp("binary.stl", data));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.triangle_count(), 1u);
}

TEST(Stl, RejectsATruncatedBinaryFile) {
  std::string data(84 + 30, '\0');
  data[80] = 2;
  EXPECT_NE(error_of("short.stl", data).find("truncated or corrupt"), std::string::npos);
}

// A file of `size` bytes that starts with `start` and is zeros after it, written sparse (the
// zeros take no disk), for refusals that must come before the file is read whole.
std::filesystem::path write_sparse(const std::string& name, const std::string& start,
                                   std::uintmax_t size) {
  auto path = write_temp(name, start);
  std::filesystem::resize_file(path, size);
  return path;
}

std::uint64_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return std::uint64_t(usage.ru_maxrss) * 1024;
}

constexpr std::uintmax_t kGiB = std::uintmax_t(1) << 30;

// Each refusal is made from the file's start and size: reading the gigabyte first would raise
// the process's peak resident memory by about that much.
TEST(LoadMesh, RefusesAGigabyteFileFromItsStartInEveryFormat) {
  std::string stl_header(84, ' ');
  stl_header.replace(80, 4, std::string("\x07\0\0\0", 4));  // 7 triangles: 434 bytes
  const std::string ply_header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 200000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";  // 2.4 GB of vertices
  struct Case {
    std::string name, start, message;
  };
  const Case cases[] = {
      {"garbage.stl", stl_header,
       "garbage.stl: binary STL of 1073741824 bytes, but its header declares 7 triangles (434 "
       "bytes): truncated or corrupt"},
      {"garbage.ply", ply_header,
       "garbage.ply: element \"vertex\" declares 200000000 entries, more than the"},
      {"garbage.obj", "", "garbage.obj: the file contains NUL bytes"},
      {"no_header.ply", "plywood\n", "no_header.ply: no \"end_header\" in the first 64 KiB"},
  };
  for (const Case& c : cases) {
    auto path = write_sparse(c.name, c.start, kGiB);
    const std::uint64_t peak_before = peak_resident_bytes();
    auto r = load_mesh(path);
    const std::uint64_t growth = peak_resident_bytes() - peak_before;
    std::filesystem::remove(path);
    ASSERT_FALSE(r) << c.name;
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << r.error().message;
    EXPECT_LT(growth, kGiB / 16) << c.name << " was read before it was refused";
  }
}

TEST(Ply, RefusesMoreFacesThanTheTriangleLimitFromTheHeader) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 5\n"
      "property list uchar int vertex_indices\nend_header\n";
  auto r = load_mesh(write_temp("five_faces.ply", header + std::string(36 + 5 * 13, '\0')),
                     MeshLimits{.max_triangles = 4});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("five_faces.ply: 5 faces is over the limit of 4 triangles"),
            std::string::npos)
      << r.error().message;
}

TEST(Ply, ReadsMixedPolygonsInFileOrder) {
  // A triangle, a quad, then a triangle: 4 triangles, the quad's two between the others.
  auto r = load_mesh(write_temp("mixed.ply",
                                "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 3\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 2 0\n"
                                "3 0 1 2\n4 0 1 2 3\n3 2 1 4\n"));
  ASSERT_TRUE(r) << r.error().message;
  const auto& t = r.value().mesh.triangles;
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(t[3], (std::array<std::uint32_t, 3>{2, 1, 4}));
  for (int k : {1, 2})
    for (std::uint32_t v : t[k]) EXPECT_LE(v, 3u);
}

TEST(Ply, NamesTheFaceOfAnOutOfRangeIndexPastPolygonsOfOtherSizes) {
  std::string e = error_of("far.ply",
                           "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 3\n"
                           "property list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 1 2\n3 0 9 2\n");
  EXPECT_NE(e.find("far.ply: face 2: vertex index 9 out of range (4 vertices)"), std::string::npos)
      << e;
}

TEST(Stl, WeldsABinaryFilesCornersAsAnAsciiFilesZeroAndMinusZeroAsOne) {
  // Two triangles sharing an edge; the second writes one shared corner's x as -0.
  std::string data(84 + 100, '\0');
  data[80] = 2;
  const float first[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, second[9] = {1, 0, 0, 1, 1, 0, -0.0f, 1, 0};
  std::memcpy(data.data() + 84 + 12, first, sizeof first);
  std::memcpy(data.data() + 84 + 50 + 12, second, sizeof second);
  auto r = load_mesh(write_temp("shared.stl", data));
  ASSERT_TRUE(r) << r.error().message;
  const TriangleMesh& m = r.value().mesh;
  EXPECT_EQ(m.vertex_count(), 4u);
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{1, 3, 2}));
}

TEST(LoadMesh, RejectsAnUnknownExtension) {
  EXPECT_NE(error_of("model.fbx", "x").find("phong reads .obj, .ply, .stl"), std::string::npos);
}

TEST(LoadMesh, RefusesMoreTrianglesThanTheLimitInEveryFormat) {
  const MeshLimits limits{.max_triangles = 1};
  const std::string quad_obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  const std::string quad_ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  std::string two_stl(84 + 100, '\0');
  two_stl[80] = 2;
  for (auto [name, content] :
       {std::pair{"limit.obj", quad_obj}, {"limit.ply", quad_ply}, {"limit.stl", two_stl}}) {
    auto r = load_mesh(write_temp(name, content), limits);
    ASSERT_FALSE(r) << name;
    EXPECT_NE(r.error().message.find("--max-triangles"), std::string::npos) << r.error().message;
  }
}

TEST(LoadMesh, RefusesAFileOverTheByteLimitBeforeReadingIt) {
  auto r =
      load_mesh(write_temp("big.obj", std::string(100, '#')), MeshLimits{.max_file_bytes = 99});
  ASSERT_FALSE(r);
  EXPECT_NE(
      r.error().message.find("100 bytes is over the limit of 99 (raise it with --max-file-bytes)"),
      std::string::npos)
      << r.error().message;
}

TEST(ParseMesh, ReadsFromMemoryWithTheGivenNameInMessages) {
  auto r = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "memory.obj", std::nullopt);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.triangle_count(), 1u);
  auto bad = parse_ply("ply\nformat ascii 1.0\n", "memory.ply");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message,
            "memory.ply: no \"end_header\" in the first 64 KiB: not a PLY file or a broken header");
  auto materials = parse_mtl("newmtl a\nKd 1 0 0\nnewmtl b\n", "memory.mtl");
  ASSERT_TRUE(materials) << materials.error().message;
  ASSERT_EQ(materials.value().materials.size(), 2u);
  EXPECT_EQ(materials.value().materials[0].material.diffuse, (Color{1, 0, 0}));
}

TEST(Obj, RefusesNegativeColoursInVerticesAndMaterialsNamingTheComponent) {
  EXPECT_NE(error_of("negative.obj", "v 0 0 0 1 -0.5 0\n")
                .find("negative.obj:1:11: negative colour component -0.5"),
            std::string::npos);
  auto grey = parse_mtl("newmtl m\nKs -50\n", "grey.mtl");
  ASSERT_FALSE(grey);
  EXPECT_EQ(grey.error().message, "grey.mtl:2:4: negative colour component -50");
}

TEST(Ply, ReadsNothingForAnElementWithoutPropertiesHoweverLargeItsCount) {
  // Found by fuzzing: this count made the binary reader loop 10^19 times over nothing.
  std::string header =
      "ply\nformat binary_little_endian 1.0\nelement extra 9000000000000000000\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string body(reinterpret_cast<const char*>(xyz), sizeof xyz);
  body += '\3';
  std::int32_t indices[3] = {0, 1, 2};
  body.append(reinterpret_cast<const char*>(indices), sizeof indices);
  auto r = parse_ply(header + body, "extra.ply");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.triangle_count(), 1u);
}

TEST(Obj, EscapesControlCharactersInMessagesAndWarnings) {
  // An escape sequence in a statement or material name would otherwise reach the terminal.
  auto warned = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\n\x1b[2J 1\nusemtl red\x07\nf 1 2 3\n",
                          "esc.obj", std::nullopt);
  ASSERT_TRUE(warned) << warned.error().message;
  const auto& warnings = warned.value().warnings;
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "esc.obj:4: unknown statement \"\\x1b[2J\" ignored");
  EXPECT_EQ(warnings[1],
            "esc.obj:5: material \"red\\x07\" is not in any material library; using the default");
  auto failed = parse_obj("v 0 0 0\nf 1 1 \x1b]0;x\x07\n", "esc.obj", std::nullopt);
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().message, "esc.obj:2:7: \"\\x1b]0;x\\x07\" is not a vertex index");
  auto material = parse_mtl("newmtl a\n\x1b[31mKd 1\n", "esc.mtl");
  ASSERT_TRUE(material);
  ASSERT_EQ(material.value().warnings.size(), 1u);
  EXPECT_EQ(material.value().warnings[0],
            "esc.mtl:2: unknown MTL statement \"\\x1b[31mKd\" ignored");
  auto ply = parse_ply("ply\nformat \x1b[31m 1.0\nend_header\n", "esc.ply");
  ASSERT_FALSE(ply);
  EXPECT_EQ(ply.error().message, "esc.ply:2:8: unknown format \"\\x1b[31m\"");
  auto stl = parse_stl("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 \x1b[1m 0\n", "esc.stl");
  ASSERT_FALSE(stl);
  EXPECT_EQ(stl.error().message, "esc.stl:4:10: \"\\x1b[1m\" is not a finite number");
}

TEST(Obj, NormalisesFileNormalsOfAnyFiniteLength) {
  // In float, the squares of 3e38 overflow and those of 1e-30 underflow: both became zero
  // normals ("no orientation") or made phong drop the file's normals.
  auto r = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 3e38 3e38 0\nvn 0 0 1e-30\nvn 0 -2 0\n"
      "f 1//1 2//2 3//3\n",
      "normals.obj", std::nullopt);
  ASSERT_TRUE(r) << r.error().message;
  const auto& normals = r.value().mesh.normals;
  ASSERT_EQ(normals.size(), 3u);
  const float h = std::sqrt(0.5f);
  EXPECT_NEAR(normals[0].x, h, 1e-6f);
  EXPECT_NEAR(normals[0].y, h, 1e-6f);
  EXPECT_EQ(normals[0].z, 0.0f);
  EXPECT_EQ(normals[1], (Vec3{0, 0, 1}));
  EXPECT_EQ(normals[2], (Vec3{0, -1, 0}));
  EXPECT_TRUE(r.value().warnings.empty());
}

TEST(Ply, NormalisesFileNormalsOfAnyFiniteLength) {
  auto r = parse_ply(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 3e38 0 3e38\n1 0 0 1e-30 0 0\n0 1 0 0 0 5\n3 0 1 2\n",
      "normals.ply");
  ASSERT_TRUE(r) << r.error().message;
  const auto& normals = r.value().mesh.normals;
  ASSERT_EQ(normals.size(), 3u);
  const float h = std::sqrt(0.5f);
  EXPECT_NEAR(normals[0].x, h, 1e-6f);
  EXPECT_NEAR(normals[0].z, h, 1e-6f);
  EXPECT_EQ(normals[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(normals[2], (Vec3{0, 0, 1}));
}

}  // namespace
}  // namespace phong
