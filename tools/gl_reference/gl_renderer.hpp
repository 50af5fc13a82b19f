// The OpenGL reference: draws phong's DrawInput through Mesa's OSMesa (llvmpipe or softpipe),
// fixed-function GL_LIGHTING for flat (GL_FLAT) and Gouraud (GL_SMOOTH), and a GLSL
// per-fragment shader of the same equation for Phong. What it draws is what OpenGL computes;
// phong's `opengl` profile is meant to match it (docs/conformance.md).
#pragma once

#include "phong/image/image.hpp"
#include "phong/raster/render.hpp"

#include <memory>
#include <string>

namespace phong::gl {

class GlRenderer {
 public:
  // One off-screen context of the given size; error() says why if it could not be made. With
  // samples > 1 it draws into a multisampled framebuffer object and resolves it into OSMesa's
  // buffer (glBlitFramebuffer) at the end of each draw.
  GlRenderer(int width, int height, int samples = 1);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  // Draws and waits for the result (glFinish); image row 0 is the top, as phong's.
  Image render(const DrawInput& input);
  // Draws and waits, leaving the pixels in the context: for timing without the read-back.
  void draw(const DrawInput& input);

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::string error_;
};

}  // namespace phong::gl
