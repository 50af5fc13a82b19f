#include "phong/raster/render.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace phong {
namespace {

using namespace testing;

TEST(Render, TheSpecialisedResolveGivesTheGeneralResolvesImage) {
  // Asking for an extra image sends a frame through the general resolve; the colour image must
  // not change, at one sample and at several (where edge pixels mix triangles). 2 samples take
  // whole_pixel_ids' plain loop, 4 its four-pixel one, 8 the SSE2 one. Flat shading with
  // either source of its colour.
  TestScene s = varied_scene();
  for_each_resolve_case(s, {1, 2, 4, 8}, [&](const std::string& what) {
    const Image specialised = s.draw().color;
    s.settings.aovs.normal = true;
    const Image general = s.draw().color;
    ASSERT_EQ(std::memcmp(specialised.pixels.data(), general.pixels.data(),
                          general.pixels.size() * sizeof(Color)),
              0)
        << what;
  });
}

TEST(Render, TheSpecialisedResolveGivesTheGeneralResolvesTexturedImage) {
  // The same with a trilinear map on every material, under both rule sets and with separate
  // specular (which sends flat and Gouraud to the general resolve), in float and 8 bits; the
  // picture is a normal map too (Phong).
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      rgba.insert(rgba.end(), {std::uint8_t(8 * x), std::uint8_t(8 * y),
                               std::uint8_t((x / 4 + y / 4) % 2 ? 240 : 30), 255});
  const auto texture = std::make_shared<const Texture>(make_texture(32, 32, rgba));
  TestScene s = varied_scene();
  for (SurfaceMaterial& m : s.materials) {
    m.maps.diffuse = {texture, {}, {4, 4}, {0, 0}, "test"};
    m.maps.normal = {texture, {}, {2, 3}, {0, 0}, "test"};
    m.maps.normal_strength = 0.7f;
  }
  for (Profile profile : {Profile::notes, Profile::opengl})
    for (SpecularColor specular : {SpecularColor::single, SpecularColor::separate})
      for (ColorFormat format :
           {ColorFormat::linear_float, ColorFormat::unorm8, ColorFormat::srgb8}) {
        s.lighting = profile_options(profile);
        s.lighting.specular_color = specular;
        s.settings.color_format = format;
        for_each_resolve_case(s, {1, 4}, [&](const std::string& what) {
          const RenderOutput specialised = s.draw();
          s.settings.aovs.normal = true;
          const RenderOutput general = s.draw();
          const std::string where = what + ", profile " + std::to_string(int(profile)) +
                                    ", specular colour " + std::to_string(int(specular));
          if (format != ColorFormat::linear_float)
            ASSERT_TRUE(specialised.color8.bytes == general.color8.bytes) << where << ", 8 bits";
          else
            ASSERT_EQ(std::memcmp(specialised.color.pixels.data(), general.color.pixels.data(),
                                  general.color.pixels.size() * sizeof(Color)),
                      0)
                << where;
        });
      }
}

TEST(Render, TheSpecialisedResolveGivesTheGeneralResolvesImageWhereOneMaterialIsTextured) {
  // Textured runs between untextured ones in a row: a row's texels are taken together, and its
  // textured bytes copied to their places after the untextured runs' wider stores.
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < 16 * 16; ++i)
    rgba.insert(rgba.end(), {std::uint8_t(17 * (i % 16)), std::uint8_t(i), 200, 255});
  // sRGB-encoded: the texels decoded in the lanes (a gather from the table), and the frame in
  // both 8-bit encodings.
  const auto texture = std::make_shared<const Texture>(
      with_encoding(make_texture(16, 16, rgba), ColorEncoding::srgb));
  TestScene s = varied_scene();
  ASSERT_EQ(s.materials.size(), 2u);
  s.materials[1].maps.diffuse = {texture, {}, {3, 5}, {0, 0}, "test"};
  s.lighting = profile_options(Profile::opengl);  // the texel only multiplies: flat and Gouraud too
  for (ColorFormat format : {ColorFormat::linear_float, ColorFormat::unorm8, ColorFormat::srgb8}) {
    s.settings.color_format = format;
    for_each_resolve_case(s, {1, 4}, [&](const std::string& what) {
      s.settings.aovs.normal = false;
      const RenderOutput specialised = s.draw();
      s.settings.aovs.normal = true;
      const RenderOutput general = s.draw();
      s.settings.aovs.normal = false;
      if (format != ColorFormat::linear_float)
        ASSERT_TRUE(specialised.color8.bytes == general.color8.bytes) << what << ", 8 bits";
      else
        ASSERT_EQ(std::memcmp(specialised.color.pixels.data(), general.color.pixels.data(),
                              general.color.pixels.size() * sizeof(Color)),
                  0)
            << what;
    });
  }
}

TEST(Render, ATileNoTriangleTouchesShowsTheBackgroundAsTheGeneralResolveDraws) {
  // The specialised and drawn-colour resolves write a tile with no triangle binned to it as the
  // background at once; the general resolve (an extra image asked for) goes through coverage.
  // A wide frame leaves the model's sides uncovered: a whole column of tiles at each end.
  TestScene s = varied_scene();
  s.settings.width = 640, s.settings.height = 160;
  s.settings.background = {0.25f, 0.5f, 0.75f};
  for (ColorFormat format : {ColorFormat::linear_float, ColorFormat::unorm8, ColorFormat::srgb8}) {
    s.settings.color_format = format;
    for_each_resolve_case(s, {1, 4}, [&](const std::string& what) {
      const RenderOutput specialised = s.draw();
      s.settings.aovs.normal = true;
      const RenderOutput general = s.draw();
      if (format == ColorFormat::linear_float) {
        for (int y = 0; y < raster::kTileSize; ++y)
          for (int x = 0; x < raster::kTileSize; ++x)
            ASSERT_TRUE(general.color.at(x, y) == s.settings.background)
                << what << ": tile 0 covered";
        ASSERT_EQ(std::memcmp(specialised.color.pixels.data(), general.color.pixels.data(),
                              general.color.pixels.size() * sizeof(Color)),
                  0)
            << what;
      } else {
        EXPECT_EQ(general.color8.row(0)[0], format == ColorFormat::srgb8
                                                ? srgb8_of_linear(s.settings.background.r)
                                                : to_unorm8(s.settings.background.r))
            << what;
        EXPECT_EQ(specialised.color8.row(0)[0], general.color8.row(0)[0]) << what;
        ASSERT_TRUE(specialised.color8.bytes == general.color8.bytes) << what << ", 8 bits";
      }
    });
  }
}

}  // namespace
}  // namespace phong
