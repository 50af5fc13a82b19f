#include "phong/raster/render.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

TEST(Render, Smoke) {
  TriangleMesh mesh = make_sphere(1, 16);
  SurfaceMaterial m{};
  Light light;
  light.position = {2, 2, 2};
  DrawInput input{mesh, std::span(&m, 1), std::span(&light, 1), profile_options(Profile::notes),
                  CameraView{}, RenderSettings{}};
  RenderOutput out = render(input);
  EXPECT_EQ(out.color.width, 640);
}

}  // namespace
}  // namespace phong
