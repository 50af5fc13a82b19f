#include "pipeline.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using namespace testing;

TEST(Clip, KeepsATriangleInsideUnchangedAndCutsOneThroughTheNearPlane) {
  raster::ClipPolygon polygon;
  std::array<raster::ClipVertex, 3> inside{raster::ClipVertex{{0, 0, 0, 1}, {1, 0, 0}},
                                           raster::ClipVertex{{0.5f, 0, 0, 1}, {0, 1, 0}},
                                           raster::ClipVertex{{0, 0.5f, 0, 1}, {0, 0, 1}}};
  raster::clip_triangle(inside, polygon);
  EXPECT_EQ(polygon.count, 3);
  // One vertex behind the eye (w < 0): the near plane z >= -w cuts it off.
  std::array<raster::ClipVertex, 3> through{raster::ClipVertex{{0, 0, 0.5f, 1}, {1, 0, 0}},
                                            raster::ClipVertex{{0.2f, 0, 0.5f, 1}, {0, 1, 0}},
                                            raster::ClipVertex{{0, 0, 2, -2}, {0, 0, 1}}};
  raster::clip_triangle(through, polygon);
  ASSERT_EQ(polygon.count, 4);
  for (int i = 0; i < polygon.count; ++i) {
    const auto& v = polygon.vertices[i];
    EXPECT_GE(v.clip.z + v.clip.w, -1e-6f);
    EXPECT_GT(v.clip.w, 0);
    EXPECT_NEAR(v.weights[0] + v.weights[1] + v.weights[2], 1.0f, 1e-6f);
  }
}

}  // namespace
}  // namespace phong
