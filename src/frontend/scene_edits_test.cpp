#include "phong/frontend/scene_edits.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

constexpr std::string_view kScene = R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "materials": {"red": {"diffuse": [0.8, 0.1, 0.1], "shininess": 8}},
  "lights": [{"type": "point", "position": [1, 2, 3]}, {"type": "directional", "direction": [0, -1, 0]}],
  "objects": [{"primitive": "sphere", "material": "red"}]
})";

SceneEdit edit(std::string_view text) {
  auto e = parse_scene_edit(text, "--set");
  EXPECT_TRUE(e) << e.error().message;
  return e.value();
}

Result<Scene> edited(std::vector<SceneEdit> edits) {
  return parse_scene_with_edits(kScene, "s.json", ".", edits);
}

std::string error_of(std::vector<SceneEdit> edits) {
  auto s = edited(std::move(edits));
  return s ? std::string("(no error)") : s.error().message;
}

TEST(SceneEdits, ChangeANumberAndAColour) {
  auto s = edited({edit("/materials/red/shininess=64"), edit("/lights/0/diffuse=[1,0,0]")});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s.value().find_material("red")->material.shininess, 64);
  EXPECT_EQ(s.value().lights[0].diffuse.r, 1);
  EXPECT_EQ(s.value().lights[0].diffuse.g, 0);
}

TEST(SceneEdits, ReachALightByItsName) {
  constexpr std::string_view named = R"({
    "lights": [{"name": "key", "type": "point", "position": [1, 2, 3]},
               {"name": "rim", "type": "directional", "direction": [0, -1, 0]},
               {"name": "twin", "type": "directional"}, {"name": "twin", "type": "directional"},
               {"name": "light 4", "type": "directional"}],
    "objects": [{"primitive": "sphere"}]
  })";
  auto s = parse_scene_with_edits(named, "s.json", ".", {edit("/lights/rim/diffuse=[0,1,0]")});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s.value().lights[1].diffuse, (Color{0, 1, 0}));
  EXPECT_EQ(s.value().light_names[0], "key");
  // A name with a digit in it (a glTF light the file left unnamed is "light N").
  auto numbered =
      parse_scene_with_edits(named, "s.json", ".", {edit("/lights/light 4/diffuse=[0,0,1]")});
  ASSERT_TRUE(numbered) << numbered.error().message;
  EXPECT_EQ(numbered.value().lights[4].diffuse, (Color{0, 0, 1}));
  auto unknown = parse_scene_with_edits(named, "s.json", ".", {edit("/lights/fill/diffuse=1")});
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("/lights/fill names nothing: /lights has no element "
                                         "named \"fill\""),
            std::string::npos)
      << unknown.error().message;
  auto twice = parse_scene_with_edits(named, "s.json", ".", {edit("/lights/twin/diffuse=1")});
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().message.find("2 elements named \"twin\""), std::string::npos)
      << twice.error().message;
}

TEST(SceneEdits, AddAKeyTheFileLeftOut) {
  auto s = edited({edit("/image/width=320"), edit("/camera/fov_y_deg=20")});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s.value().image.width, 320);
  EXPECT_EQ(s.value().camera.fov_y_deg, 20);
}

TEST(SceneEdits, AppendALight) {
  auto s = edited({edit(R"(/lights/-={"type":"point","position":[0,5,0]})")});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s.value().lights.size(), 3u);
}

TEST(SceneEdits, LaterEditsWin) {
  auto s = edited({edit("/materials/red/shininess=2"), edit("/materials/red/shininess=3")});
  ASSERT_TRUE(s);
  EXPECT_EQ(s.value().find_material("red")->material.shininess, 3);
}

TEST(SceneEdits, RefuseAnIndexPastTheEnd) {
  EXPECT_EQ(error_of({edit("/lights/7/diffuse=[1,0,0]")}),
            "--set /lights/7/diffuse=[1,0,0]: /lights/7 names nothing: /lights is an array of 2 "
            "(indices 0 to 1)");
}

TEST(SceneEdits, RefuseAMaterialThatIsNotThere) {
  EXPECT_NE(error_of({edit("/materials/blue/shininess=3")})
                .find("names nothing: the scene has no material \"blue\""),
            std::string::npos);
}

TEST(SceneEdits, RefuseAnUnknownKey) {
  EXPECT_EQ(error_of({edit("/camera/fovy=30")}),
            "--set /camera/fovy=30: s.json /camera/fovy: unknown key (the scene format has no such "
            "value)");
  EXPECT_NE(error_of({edit("/camerra/fov_y_deg=30")}).find("s.json /camerra: unknown key"),
            std::string::npos);
}

TEST(SceneEdits, RefuseAValueTheSceneIgnores) {
  EXPECT_NE(error_of({edit("/lights/1/position=[0,1,0]")})
                .find("--set /lights/1/position=[0,1,0]: s.json /lights/1/position: ignored"),
            std::string::npos);
}

TEST(SceneEdits, ReportAWrongTypeWithTheReadersMessage) {
  std::string e = error_of({edit(R"(/materials/red/shininess="shiny")")});
  EXPECT_EQ(
      e.rfind("--set /materials/red/shininess=\"shiny\": s.json /materials/red/shininess:", 0), 0u)
      << e;
  EXPECT_NE(error_of({edit("/materials/red/shininess=-1")}).find("is outside"), std::string::npos);
}

TEST(SceneEdits, RefuseDescendingIntoANumber) {
  EXPECT_EQ(error_of({edit("/materials/red/shininess/x=1")}),
            "--set /materials/red/shininess/x=1: /materials/red/shininess/x names nothing: "
            "/materials/red/shininess is a number");
}

TEST(SceneEditParsing, RefusesTextThatIsNotAnAssignment) {
  EXPECT_FALSE(parse_scene_edit("shininess", "--set"));
  EXPECT_FALSE(parse_scene_edit("materials/red=1", "--set"));  // not a pointer
  EXPECT_FALSE(parse_scene_edit("/shading=flat", "--set"));    // not JSON: needs quotes
  auto e = parse_scene_edit("/shading=\"flat\"", "--set");
  ASSERT_TRUE(e);
  EXPECT_EQ(e.value().pointer, "/shading");
  EXPECT_EQ(e.value().value_json, "\"flat\"");
  EXPECT_NE(parse_scene_edit("/x=[1,", "--set")
                .error()
                .message.find("--set /x=[1,: the value \"[1,\" is not JSON"),
            std::string::npos);
}

}  // namespace
}  // namespace phong
