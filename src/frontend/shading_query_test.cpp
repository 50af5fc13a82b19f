#include "phong/frontend/shading_query.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

Scene scene_with_materials() {
  Scene s;
  s.materials.push_back({"red", Material{.diffuse = {1, 0, 0}}});
  s.materials.push_back({"blue", Material{.diffuse = {0, 0, 1}}});
  return s;
}

TEST(ChooseMaterial, TakesTheScenesFirstWhenNoNameIsGiven) {
  auto m = choose_material(scene_with_materials(), "");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().name, "red");
  EXPECT_EQ(m.value().material.diffuse, (Color{1, 0, 0}));
}

TEST(ChooseMaterial, IsOpenGLsDefaultInASceneWithoutMaterials) {
  auto m = choose_material(Scene{}, "");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().name, "(default material)");
  EXPECT_EQ(m.value().material.diffuse, Material{}.diffuse);
}

TEST(ChooseMaterial, ListsTheScenesMaterialsForAnUnknownName) {
  auto m = choose_material(scene_with_materials(), "gold");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "no material named \"gold\" (the scene has: red, blue)");
  EXPECT_EQ(choose_material(Scene{}, "gold").error().message,
            "no material named \"gold\" (the scene has: none)");
}

TEST(SurfacePointSeenFrom, IsABackFaceWhenTheEyeIsBehindTheNormal) {
  EXPECT_EQ(surface_point_seen_from({0, 0, 0}, {0, 1, 0}, {0, 2, 0}).facing, Facing::front);
  EXPECT_EQ(surface_point_seen_from({0, 0, 0}, {0, 1, 0}, {0, -2, 0}).facing, Facing::back);
}

TEST(EyeAt, LooksFromTheGivenEyeTowardsTheCameraTarget) {
  Camera camera;
  camera.target = {0, 0, 0};
  Eye e = eye_at(camera, {0, 0, 5});
  EXPECT_EQ(e.position, (Vec3{0, 0, 5}));
  EXPECT_NEAR(e.towards_viewer.z, 1, 1e-6);
  EXPECT_NEAR(e.towards_viewer.x, 0, 1e-6);
}

}  // namespace
}  // namespace phong
