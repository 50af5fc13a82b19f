#include "phong/mesh/mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phong {
namespace {

// Every triangle winds counter-clockwise seen from outside: its geometric normal agrees with
// the vertex normals.
void expect_outward_winding(const TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles) {
    Vec3 face = cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                      mesh.positions[t[2]] - mesh.positions[t[0]]);
    Vec3 average = mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]];
    ASSERT_GT(dot(face, average), 0);
  }
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * double(length(cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                      mesh.positions[t[2]] - mesh.positions[t[0]])));
  return area;
}

TEST(Primitives, AllWindCounterClockwiseFromOutside) {
  expect_outward_winding(make_plane(2, 4));
  expect_outward_winding(make_cube(1));
  expect_outward_winding(make_sphere(1, 16));
  expect_outward_winding(make_torus(1, 0.3f, 16));
}

TEST(Primitives, SphereAreaApproachesFourPiRSquared) {
  double area = surface_area(make_sphere(2, 128));
  EXPECT_NEAR(area, 4 * std::numbers::pi * 4, 0.01 * 4 * std::numbers::pi * 4);
}

TEST(Primitives, CubeHasTwelveTrianglesAndAreaSixSSquared) {
  TriangleMesh cube = make_cube(2);
  EXPECT_EQ(cube.triangle_count(), 12u);
  EXPECT_NEAR(surface_area(cube), 24, 1e-4);
}

TEST(Primitives, SphereHasNoDegenerateTriangles) {
  TriangleMesh s = make_sphere(1, 8);
  for (const auto& t : s.triangles)
    EXPECT_GT(
        length(cross(s.positions[t[1]] - s.positions[t[0]], s.positions[t[2]] - s.positions[t[0]])),
        0);
}

TEST(TangentFrames, FollowTheUvsAndTurnWhereTheyAreMirrored) {
  // The plane faces +y with s along +x and t along -z: tangent +x, bitangent -z (= n x t).
  TriangleMesh plane = make_plane(2, 2);
  std::vector<Vec3> tangents, bitangents;
  tangent_frames(plane, tangents, bitangents);
  ASSERT_EQ(tangents.size(), plane.positions.size());
  for (std::size_t v = 0; v < tangents.size(); ++v) {
    EXPECT_NEAR(tangents[v].x, 1, 1e-6f);
    EXPECT_NEAR(bitangents[v].z, -1, 1e-6f);
  }
  // Mirrored in s: the tangent turns to -x, and the bitangent, negated n x t, stays -z.
  for (Vec2& uv : plane.uvs) uv.x = 1 - uv.x;
  tangent_frames(plane, tangents, bitangents);
  for (std::size_t v = 0; v < tangents.size(); ++v) {
    EXPECT_NEAR(tangents[v].x, -1, 1e-6f);
    EXPECT_NEAR(bitangents[v].z, -1, 1e-6f);
  }
  // A sphere's tangents lie across its normals and are unit.
  const TriangleMesh sphere = make_sphere(1, 16);
  tangent_frames(sphere, tangents, bitangents);
  for (std::size_t v = 0; v < tangents.size(); ++v) {
    EXPECT_NEAR(length(tangents[v]), 1, 1e-5f) << v;
    EXPECT_NEAR(dot(tangents[v], sphere.normals[v]), 0, 1e-5f) << v;
  }
}

TEST(TangentFrames, TakeAFilesTangentsWithTheirSignAndTurnThemWithAMirroringTransform) {
  // The plane's uvs give tangent +x; the file says +z (tilted off the surface a little, made
  // orthogonal to n = +y) with w = -1 at half the vertices and none (w = 0) at the others.
  TriangleMesh plane = make_plane(2, 2);
  plane.tangents.assign(plane.positions.size(), Vec4{0, 0.1f, 1, -1});
  for (std::size_t v = 0; v < plane.tangents.size(); v += 2) plane.tangents[v] = {};
  std::vector<Vec3> tangents, bitangents;
  tangent_frames(plane, tangents, bitangents);
  for (std::size_t v = 0; v < tangents.size(); ++v)
    if (v % 2 == 0) {
      EXPECT_NEAR(tangents[v].x, 1, 1e-6f) << v;  // from the uvs
    } else {
      EXPECT_NEAR(tangents[v].z, 1, 1e-6f) << v;
      EXPECT_NEAR(tangents[v].y, 0, 1e-6f) << v;
      EXPECT_NEAR(bitangents[v].x, -1, 1e-6f) << v;  // -(n x t) = -(+y x +z) = -x
    }
  // Mirrored in x: the tangent (along z) and n (+y) are kept and w turns, so the bitangent, -x
  // before, is +x: the mirror image of the frame, as of the surface.
  transform_mesh(plane, scaling({-1, 1, 1}));
  tangent_frames(plane, tangents, bitangents);
  EXPECT_NEAR(tangents[1].z, 1, 1e-6f);
  EXPECT_NEAR(bitangents[1].x, 1, 1e-6f);
}

TEST(GenerateNormals, SmoothsASphereToItsRadialDirection) {
  TriangleMesh s = make_sphere(1, 32);
  s.normals.clear();
  weld_identical_positions(s);
  generate_normals(s, 60);
  for (std::size_t v = 0; v < s.positions.size(); ++v)
    EXPECT_GT(dot(s.normals[v], normalize_or_zero(s.positions[v])), 0.99f);
}

TEST(GenerateNormals, KeepsTheCubesEdgesSharpBelowTheCreaseAngle) {
  TriangleMesh cube = make_cube(1);
  cube.uvs.clear();  // its faces' uvs differ at every corner: welded, they would stay split
  weld_identical_positions(cube);
  EXPECT_EQ(cube.vertex_count(), 8u);
  generate_normals(cube, 60);
  // Each corner splits into three vertices, one per face direction.
  EXPECT_EQ(cube.vertex_count(), 24u);
  expect_outward_winding(cube);
  for (const Vec3& n : cube.normals)
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-5f);
}

TEST(GenerateNormals, SmoothsTheCubeAboveTheCreaseAngle) {
  TriangleMesh cube = make_cube(1);
  cube.uvs.clear();  // its faces' uvs differ at every corner: welded, they would stay split
  weld_identical_positions(cube);
  generate_normals(cube, 100);
  EXPECT_EQ(cube.vertex_count(), 8u);
  for (std::size_t v = 0; v < 8; ++v)
    EXPECT_GT(dot(cube.normals[v], normalize_or_zero(cube.positions[v])), 0.99f);
}

TEST(GenerateNormals, GivesEachCornerTheFacesWithinTheCreaseAngleOfItsOwn) {
  // Three pages of a book on the z axis, their normals 40 degrees apart (90, 130, 170 degrees
  // about z). At a 60 degree crease the middle page's corners take all three faces, the outer
  // pages' corners only their own and the middle one: three normals at each spine vertex.
  TriangleMesh book;
  book.positions = {{0, 0, 0}, {0, 0, 1}};
  for (int page = 0; page < 3; ++page) {
    const float theta = float(page) * 40 * std::numbers::pi_v<float> / 180;
    book.positions.push_back({std::cos(theta), std::sin(theta), 0});
    book.triangles.push_back({0, 1, std::uint32_t(2 + page)});
  }
  generate_normals(book, 60);
  const float expected_deg[3] = {110, 130, 150};  // each corner's normal, about z
  for (int page = 0; page < 3; ++page)
    for (int corner = 0; corner < 2; ++corner) {
      const Vec3 n = book.normals[book.triangles[std::size_t(page)][std::size_t(corner)]];
      const float at = expected_deg[page] * std::numbers::pi_v<float> / 180;
      EXPECT_NEAR(n.x, std::cos(at), 1e-5f) << "page " << page << ", corner " << corner;
      EXPECT_NEAR(n.y, std::sin(at), 1e-5f) << "page " << page << ", corner " << corner;
      EXPECT_NEAR(n.z, 0, 1e-5f);
    }
  EXPECT_EQ(book.vertex_count(), 2u * 3u + 3u);
}

TEST(GenerateNormals, WeightsByAngleSoSplittingAFaceChangesNothing) {
  // A vertex with one face split into two triangles and one whole: angle weighting gives the
  // same normal as if the split face were one triangle.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5f, 0.5f, 0}, {0, 0, 1}};
  m.triangles = {
      {0, 1, 3}, {0, 3, 2}, {0, 4, 1}};  // z = 0 face (+z) split at 3, y = 0 face (+y) whole
  generate_normals(m, 180);
  Vec3 n0 = m.normals[0];
  Vec3 expected = normalize_or_zero(Vec3{0, 0, 1} * (std::numbers::pi_v<float> / 2) +
                                    Vec3{0, 1, 0} * (std::numbers::pi_v<float> / 2));
  EXPECT_NEAR(n0.y, expected.y, 1e-5f);
  EXPECT_NEAR(n0.z, expected.z, 1e-5f);
}

TEST(TransformMesh, KeepsFrontsFrontUnderAMirror) {
  TriangleMesh s = make_sphere(1, 8);
  transform_mesh(s, scaling({-1, 1, 1}));
  expect_outward_winding(s);
}

}  // namespace
}  // namespace phong

namespace phong {
namespace {

TEST(Primitives, CarryTextureCoordinatesInTheUnitSquare) {
  for (const TriangleMesh& mesh :
       {make_plane(2, 4), make_cube(1), make_sphere(1, 16), make_torus(1, 0.25f, 16)}) {
    ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
    float lowest = 1, highest = 0;
    for (const Vec2& uv : mesh.uvs)
      lowest = std::min({lowest, uv.x, uv.y}), highest = std::max({highest, uv.x, uv.y});
    EXPECT_EQ(lowest, 0.0f);
    EXPECT_EQ(highest, 1.0f);
  }
}

TEST(Primitives, PlaneShowsThePictureUprightToACameraLookingAlongMinusZ) {
  // The picture's top (t = 1) is the far edge (-z), its left (s = 0) is -x.
  TriangleMesh plane = make_plane(2, 1);
  for (std::size_t v = 0; v < plane.positions.size(); ++v) {
    EXPECT_EQ(plane.uvs[v].x, (plane.positions[v].x + 1) / 2);
    EXPECT_EQ(plane.uvs[v].y, (1 - plane.positions[v].z) / 2);
  }
}

TEST(GenerateNormals, CarriesTheUvsOfTheVerticesItSplits) {
  TriangleMesh cube = make_cube(1);
  cube.normals.clear();
  generate_normals(cube, 30);
  ASSERT_EQ(cube.uvs.size(), cube.positions.size());
  TriangleMesh fresh = make_cube(1);
  for (std::size_t t = 0; t < cube.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(cube.uvs[cube.triangles[t][k]].x, fresh.uvs[fresh.triangles[t][k]].x);
      EXPECT_EQ(cube.uvs[cube.triangles[t][k]].y, fresh.uvs[fresh.triangles[t][k]].y);
    }
}

TEST(GenerateNormals, SmoothsAcrossAUvSeam) {
  // The sphere's seam (s = 0 and s = 1) has two vertices at each position: both get one normal,
  // the whole ring's, not each the normal of its own side's faces.
  TriangleMesh sphere = make_sphere(1, 12);
  sphere.normals.clear();
  generate_normals(sphere, 60);
  ASSERT_EQ(sphere.uvs.size(), sphere.positions.size());
  int twins = 0;
  for (std::size_t a = 0; a < sphere.positions.size(); ++a)
    for (std::size_t b = a + 1; b < sphere.positions.size(); ++b) {
      if (!(sphere.positions[a] == sphere.positions[b]) || std::abs(sphere.positions[a].y) == 1)
        continue;
      ++twins;
      EXPECT_EQ(sphere.normals[a], sphere.normals[b]) << a << " and " << b;
      EXPECT_GT(dot(sphere.normals[a], normalize_or_zero(sphere.positions[a])), 0.96f);
    }
  EXPECT_EQ(twins, 5);  // the seam's vertices between the poles
}

TEST(WeldIdenticalPositions, KeepsAUvSeamSplit) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  mesh.uvs = {{0, 0}, {1, 0}, {0, 1}, {0, 0}, {0.5f, 1}, {1, 1}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  weld_identical_positions(mesh);
  EXPECT_EQ(mesh.positions.size(), 5u);  // vertex 3 joins vertex 0; 4 differs from 2 in uv
  EXPECT_EQ(mesh.triangles[1][0], 0u);
  ASSERT_EQ(mesh.uvs.size(), 5u);
  EXPECT_EQ(mesh.uvs[mesh.triangles[1][1]].x, 0.5f);
}

}  // namespace
}  // namespace phong
