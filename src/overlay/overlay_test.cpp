#include "phong/overlay/overlay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace phong {
namespace {

constexpr int kWidth = 200, kHeight = 100;

// The default CameraView looks down -z from (0, 0, 5) with y up.
std::vector<std::uint8_t> black(int channels) {
  return std::vector<std::uint8_t>(std::size_t(kWidth) * kHeight * std::size_t(channels), 0);
}

const std::uint8_t* at(const std::vector<std::uint8_t>& bytes, int x, int y, int channels) {
  return bytes.data() + std::size_t(channels) * (std::size_t(y) * kWidth + std::size_t(x));
}

TEST(Axes, PointAlongTheWorldsAxesAsTheCameraSeesThem) {
  std::vector<std::uint8_t> rgb = black(3);
  draw_axes(CameraView{}, {rgb.data(), kWidth, kHeight, 3});
  // The gizmo's origin: 8 + length from the left and bottom, length = a tenth of 100 -> 12.
  const int x0 = 8 + 12, y0 = kHeight - 8 - 12;
  const std::uint8_t* right = at(rgb, x0 + 10, y0, 3);  // +x: right, red
  EXPECT_GT(right[0], 200);
  EXPECT_LT(right[1], 100);
  const std::uint8_t* above = at(rgb, x0, y0 - 10, 3);  // +y: up the image, green
  EXPECT_GT(above[1], 150);
  EXPECT_LT(above[0], 100);
  const std::uint8_t* origin = at(rgb, x0, y0, 3);  // +z points at the eye: drawn last, blue
  EXPECT_GT(origin[2], 200);
  // Nothing to the left of the origin (no axis points there) or outside the corner.
  const std::uint8_t* left = at(rgb, x0 - 6, y0 - 3, 3);
  EXPECT_EQ(left[0] + left[1] + left[2], 0);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 2 * 8 + 2 * 12 + 2; x < kWidth; ++x)
      ASSERT_EQ(at(rgb, x, y, 3)[0], 0) << x << "," << y;
}

TEST(Axes, TurnWithTheCamera) {
  // Seen from +x (y up), the world's z axis points to the left and x at the eye.
  CameraView side;
  side.eye = {5, 0, 0};
  std::vector<std::uint8_t> rgb = black(3);
  draw_axes(side, {rgb.data(), kWidth, kHeight, 3});
  const std::uint8_t* left = at(rgb, 8 + 12 - 10, kHeight - 8 - 12, 3);
  EXPECT_GT(left[2], 200);
  EXPECT_LT(left[0], 100);
  const std::uint8_t* right = at(rgb, 8 + 12 + 6, kHeight - 8 - 12, 3);
  EXPECT_EQ(right[0] + right[1] + right[2], 0);
}

TriangleMesh one_triangle() {
  TriangleMesh mesh;
  mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}

// Pixels of the RGBA image whose colour the overlay changed; the alpha bytes must stay.
int changed(const std::vector<std::uint8_t>& rgba) {
  int n = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    EXPECT_EQ(rgba[i + 3], 0);
    n += rgba[i] + rgba[i + 1] + rgba[i + 2] > 0;
  }
  return n;
}

TEST(Wireframe, DrawsTheEdgesWhereTheFramesDepthShowsThemInFront) {
  const TriangleMesh mesh = one_triangle();
  // The triangle lies 5 in front of the eye: a frame whose depth is 5 everywhere shows it.
  const Image on_surface(kWidth, kHeight, {5, 5, 5});
  std::vector<std::uint8_t> rgba = black(4);
  draw_wireframe(mesh, CameraView{}, on_surface, {rgba.data(), kWidth, kHeight, 4});
  const int drawn = changed(rgba);
  EXPECT_GT(drawn, 100);  // three edges of tens of pixels each
  // The bottom edge runs along y = -1 at depth 5: through the image's lower middle.
  const float half_height = 5 * std::tan(45.0f * 3.14159265f / 360);  // of the view at depth 5
  const int row = int((1 + 1 / half_height) * 0.5f * kHeight);
  int on_row = 0;
  for (int dy = -1; dy <= 1; ++dy) on_row += at(rgba, kWidth / 2, row + dy, 4)[0] > 0;
  EXPECT_GT(on_row, 0);
  // A surface nearer the eye everywhere (depth 2) hides every edge; no surface (0) shows none.
  for (float depth : {2.0f, 0.0f}) {
    std::vector<std::uint8_t> hidden = black(4);
    draw_wireframe(mesh, CameraView{}, Image(kWidth, kHeight, {depth, depth, depth}),
                   {hidden.data(), kWidth, kHeight, 4});
    EXPECT_EQ(changed(hidden), 0) << depth;
  }
}

}  // namespace
}  // namespace phong
