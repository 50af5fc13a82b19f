#include "stl_weld.hpp"

#include "phong/mesh/load.hpp"
#include "vertex_welder.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace phong {
namespace {

// Corners drawn from a small set of positions, so most repeat; -0 beside 0.
std::vector<Vec3> random_corners(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<Vec3> corners;
  for (std::size_t i = 0; i < count; ++i) {
    auto coordinate = [&] {
      const float v = float(random() % 40) * 0.25f - 5;
      return v == 0 && random() % 2 ? -0.0f : v;
    };
    corners.push_back({coordinate(), coordinate(), coordinate()});
  }
  return corners;
}

TEST(StlWelder, NumbersCornersAsTheVertexWelderDoes) {
  // Sized for one vertex, the table grows several times on the way.
  const std::vector<Vec3> corners = random_corners(200000, 36);
  mesh_detail::StlWelder stl_welder(1);
  mesh_detail::VertexWelder vertex_welder(1);
  std::vector<Vec3> stl_kept, kept;
  for (const Vec3& p : corners) {
    const std::uint32_t expected = vertex_welder.find_or_add(kept, {}, p, Vec2{});
    if (expected == kept.size()) kept.push_back(p);
    stl_welder.prefetch(p);
    ASSERT_EQ(stl_welder.find_or_add(stl_kept, p), expected);
  }
  ASSERT_EQ(stl_kept.size(), kept.size());
  EXPECT_EQ(std::memcmp(stl_kept.data(), kept.data(), kept.size() * sizeof(Vec3)), 0);
  EXPECT_LT(kept.size(), corners.size() / 2);
}

TEST(StlWelder, GivesABinaryFileTheMeshOfTheSameAsciiFile) {
  // The ascii file's corners are welded by weld_identical_positions, the binary file's as they
  // are read: the same vertices, in the same order, and the same triangles.
  const std::vector<Vec3> corners = random_corners(3 * 20000, 7);
  std::string ascii = "solid random\n", binary(84, '\0');
  const std::uint32_t triangles = std::uint32_t(corners.size() / 3);
  std::memcpy(binary.data() + 80, &triangles, 4);
  for (std::size_t t = 0; t < triangles; ++t) {
    ascii += "facet normal 0 0 0\nouter loop\n";
    binary += std::string(12, '\0');
    for (std::size_t c = 0; c < 3; ++c) {
      const Vec3& p = corners[3 * t + c];
      char line[96];
      std::snprintf(line, sizeof line, "vertex %.9g %.9g %.9g\n", double(p.x), double(p.y),
                    double(p.z));
      ascii += line;
      binary.append(reinterpret_cast<const char*>(&p), sizeof p);
    }
    ascii += "endloop\nendfacet\n";
    binary += std::string(2, '\0');
  }
  ascii += "endsolid random\n";
  auto from_ascii = parse_stl(ascii, "random.stl");
  auto from_binary = parse_stl(binary, "random.stl");
  ASSERT_TRUE(from_ascii && from_binary);
  const TriangleMesh &a = from_ascii.value().mesh, &b = from_binary.value().mesh;
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vec3)),
            0);
  EXPECT_EQ(a.triangles, b.triangles);
}

}  // namespace
}  // namespace phong
