// The one check of the size, shading and samples overrides that the command line, Python and
// the browser page all make (their own tests check that they say what this says).
#include "phong/frontend/render_overrides.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

std::string message_of(const RenderOverrides& o, const SceneLimits& limits = {}) {
  auto e = check_render_overrides(o, limits);
  return e ? e->message : "";
}

RenderOverrides size(std::int64_t w, std::int64_t h) {
  RenderOverrides o;
  o.width = w;
  o.height = h;
  return o;
}

TEST(RenderOverrides, EachSideIsOneToTheLimitOfTheRasterizer) {
  EXPECT_EQ(message_of(size(1, 1)), "");
  EXPECT_EQ(message_of(size(kMaxImageSide, 1)), "");
  EXPECT_EQ(message_of(size(0, 10)), "width: 0 is outside [1, 65536]");
  EXPECT_EQ(message_of(size(10, kMaxImageSide + 1)), "height: 65537 is outside [1, 65536]");
  EXPECT_EQ(message_of(size(-3, 10)), "width: -3 is outside [1, 65536]");
  // Too large for an int, and still named with its own value.
  EXPECT_EQ(message_of(size(std::int64_t(1) << 40, 1)),
            "width: 1099511627776 is outside [1, 65536]");
  // The message quotes the constant, whatever it is.
  EXPECT_NE(message_of(size(0, 1)).find("[1, " + std::to_string(kMaxImageSide) + "]"),
            std::string::npos);
}

TEST(RenderOverrides, SamplesAndShadingAreTheSceneFilesRules) {
  RenderOverrides o;
  o.samples = 0;
  EXPECT_EQ(message_of(o), "samples: 0 is outside [1, 64]");
  o.samples = SceneLimits{}.max_samples;
  EXPECT_EQ(message_of(o), "");
  o.samples = 65;
  EXPECT_EQ(message_of(o), "samples: 65 is outside [1, 64]");
  o = {};
  o.shading = "toon";
  EXPECT_EQ(message_of(o), "shading: \"toon\" is not one of flat, gouraud, phong");
  for (const char* name : {"flat", "gouraud", "phong"}) {
    o.shading = name;
    EXPECT_EQ(message_of(o), "") << name;
  }
  EXPECT_EQ(message_of({}), "");
}

TEST(RenderOverrides, ApplyingSetsTheSceneAndChecksItsPixels) {
  Scene scene;
  RenderOverrides o;
  o.width = 320;
  o.shading = "gouraud";
  o.samples = 4;
  ASSERT_FALSE(apply_render_overrides(o, scene).has_value());
  EXPECT_EQ(scene.image.width, 320);
  EXPECT_EQ(scene.image.height, ImageSettings{}.height);  // not overridden: the scene's
  EXPECT_EQ(scene.shading, ShadingMode::gouraud);
  EXPECT_EQ(scene.image.samples, 4);

  // The pixel limit counts the scene's own side where the overrides leave it.
  Scene big;
  big.image.height = 10000;
  auto e = apply_render_overrides(size(10000, 10000), big);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message,
            "10000x10000 is more than the limit of 67108864 pixels (raise it with --max-pixels)");
  RenderOverrides wide;
  wide.width = 10000;
  e = apply_render_overrides(wide, big);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message.rfind("10000x10000 is more than", 0), 0u) << e->message;
  EXPECT_EQ(big.image.width, ImageSettings{}.width) << "nothing changes on an error";

  SceneLimits page;
  page.max_pixels = 100;
  page.max_pixels_option = {};
  e = apply_render_overrides(size(20, 20), scene, page);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "20x20 is more than the limit of 100 pixels");
}

TEST(RenderOverrides, TheSceneFileSaysTheSameOfItsImage) {
  // The scene reader and the overrides share the side limit and the pixel message.
  auto r = parse_scene(R"({"image": {"width": 0}})", "scene.json", ".");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "scene.json /image/width: 0 is outside [1, 65536]");
  EXPECT_EQ(message_of(size(0, 1)), "width: 0 is outside [1, 65536]");
  r = parse_scene(R"({"image": {"width": 10000, "height": 10000}})", "scene.json", ".");
  ASSERT_FALSE(r);
  Scene scene;
  auto e = apply_render_overrides(size(10000, 10000), scene);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(r.error().message, "scene.json /image: " + e->message);
  r = parse_scene(R"({"shading": "toon"})", "scene.json", ".");
  ASSERT_FALSE(r);
  RenderOverrides toon;
  toon.shading = "toon";
  EXPECT_EQ(r.error().message, "scene.json /" + message_of(toon));
}

TEST(RenderOverrides, SizeTextIsDigitsAnXAndDigits) {
  EXPECT_EQ(parse_size_text("1920x1080"), std::pair(std::int64_t(1920), std::int64_t(1080)));
  EXPECT_EQ(parse_size_text("0x0"),
            std::pair(std::int64_t(0), std::int64_t(0)));  // the check's to refuse
  for (const char* bad : {"", "x", "10", "10x", "x10", "10by10", "10x10x10", "-1x10", "+1x10",
                          " 1x1", "1x1 ", "1.5x2", "99999999999999999999x1"})
    EXPECT_FALSE(parse_size_text(bad).has_value()) << bad;
}

}  // namespace
}  // namespace phong
