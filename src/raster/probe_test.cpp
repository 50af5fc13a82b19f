#include "phong/raster/render.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using namespace testing;

TEST(Probe, AgreesWithTheRenderedPixelInEveryModeOnEveryPixel) {
  // What `phong explain` shows (probe_pixel, then explain_lighting for Phong) is the pixel the
  // renderer drew, bit for bit, at the covered pixels of a varied scene (every other pixel:
  // each probe runs the frame's geometry stages again).
  TestScene s = varied_scene();
  s.settings.width = 64, s.settings.height = 40;
  s.camera.ortho_height = 3.4f;  // about what the perspective view spans at the target
  for (Projection projection : {Projection::perspective, Projection::orthographic})
    for (Profile profile : {Profile::notes, Profile::opengl})
      for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        s.camera.projection = projection;
        s.lighting = profile_options(profile);
        s.settings.shading = mode;
        const Image image = s.draw().color;
        const DrawInput input = s.input();
        int covered = 0;
        for (int y = 0; y < s.settings.height; y += 2)
          for (int x = y % 4 / 2; x < s.settings.width; x += 2) {
            PixelProbe probe = probe_pixel(input, x, y);
            if (!probe.covered) {
              ASSERT_EQ(image.at(x, y), s.settings.background);
              continue;
            }
            ++covered;
            Color expected = probe.flat;
            if (mode == ShadingMode::gouraud) expected = probe.gouraud;
            if (mode == ShadingMode::phong) {
              expected = explain_lighting(surface_point_of(probe), eye_of(s.camera),
                                          probe.material.material, s.lights, s.lighting)
                             .color;
            }
            ASSERT_EQ(image.at(x, y), expected) << "pixel " << x << "," << y << " mode "
                                                << int(mode) << " projection " << int(projection);
          }
        EXPECT_GT(covered, s.settings.width * s.settings.height / 12);
      }
}

}  // namespace
}  // namespace phong
