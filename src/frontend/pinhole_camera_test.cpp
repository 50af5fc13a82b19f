#include "phong/frontend/pinhole_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace phong {
namespace {

Camera some_camera() {
  Camera c;
  c.eye = {1, 2, 5};
  c.target = {0, 0.5f, 0};
  c.up = {0, 1, 0};
  c.fov_y_deg = 35;
  return c;
}

TEST(PinholeOf, HasTheFocalLengthOfTheFieldOfView) {
  Camera c = some_camera();
  c.fov_y_deg = 90;  // tan(45 deg) = 1: f is half the height
  PinholeCamera p = pinhole_of(c, 640, 360);
  EXPECT_NEAR(p.fy, 180, 1e-3);
  EXPECT_EQ(p.fx, p.fy);
  EXPECT_EQ(p.cx, 319.5f);
  EXPECT_EQ(p.cy, 179.5f);
}

TEST(PinholeOf, OpenCvLooksAlongPlusZAndOpenGlAlongMinusZ) {
  Camera c = some_camera();
  Vec3 forward = normalize_or_zero(c.target - c.eye);
  PinholeCamera cv = pinhole_of(c, 64, 48, CameraAxes::opencv);
  PinholeCamera gl = pinhole_of(c, 64, 48, CameraAxes::opengl);
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(cv.world_from_camera(r, 2), forward[std::size_t(r)], 1e-6);
    EXPECT_NEAR(gl.world_from_camera(r, 2), -forward[std::size_t(r)], 1e-6);
    EXPECT_NEAR(cv.world_from_camera(r, 1), -gl.world_from_camera(r, 1), 1e-6);
    EXPECT_EQ(cv.world_from_camera(r, 3), c.eye[std::size_t(r)]);
  }
  EXPECT_LT(cv.world_from_camera(1, 1), 0);  // OpenCV's y is down: against the world's up
}

TEST(CameraOf, ReadsBackTheCameraItCameFrom) {
  Camera c = some_camera();
  for (CameraAxes axes : {CameraAxes::opencv, CameraAxes::opengl}) {
    auto back = camera_of(pinhole_of(c, 200, 100, axes), 200, 100, c);
    ASSERT_TRUE(back) << back.error().message;
    Vec3 forward = normalize_or_zero(back.value().target - back.value().eye);
    Vec3 expected = normalize_or_zero(c.target - c.eye);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(back.value().eye[k], c.eye[k], 1e-6);
      EXPECT_NEAR(forward[k], expected[k], 1e-6);
    }
    EXPECT_NEAR(back.value().fov_y_deg, c.fov_y_deg, 1e-4);
  }
}

TEST(PinholeOf, GivesAnOrthographicCameraItsPixelsPerWorldUnit) {
  Camera c = some_camera();
  c.projection = Projection::orthographic;
  c.ortho_height = 4;
  PinholeCamera p = pinhole_of(c, 640, 360);
  EXPECT_EQ(p.projection, Projection::orthographic);
  EXPECT_EQ(p.fy, 90);  // 360 pixels over 4 units
  EXPECT_EQ(p.fx, p.fy);
  auto back = camera_of(p, 640, 360, Camera{});
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back.value().projection, Projection::orthographic);
  EXPECT_EQ(back.value().ortho_height, 4);
  EXPECT_EQ(back.value().fov_y_deg, Camera{}.fov_y_deg);  // the other projection's, kept
}

TEST(CameraOf, RefusesWhatTheProjectionCannotDraw) {
  PinholeCamera p = pinhole_of(some_camera(), 200, 100);
  PinholeCamera off = p;
  off.cx = 120;
  auto e = camera_of(off, 200, 100);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("is not the image centre 99.5, 49.5"), std::string::npos)
      << e.error().message;
  PinholeCamera skewed = p;
  skewed.fy = p.fx * 1.1f;
  EXPECT_FALSE(camera_of(skewed, 200, 100));
  PinholeCamera scaled = p;
  scaled.world_from_camera(0, 0) *= 2;
  EXPECT_FALSE(camera_of(scaled, 200, 100));
  PinholeCamera mirrored = p;
  for (int r = 0; r < 3; ++r) mirrored.world_from_camera(r, 0) *= -1;
  EXPECT_FALSE(camera_of(mirrored, 200, 100));
}

}  // namespace
}  // namespace phong
