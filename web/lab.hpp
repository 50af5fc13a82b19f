// The Phong lab's session: one scene made ready to draw, the last frame rendered and its views
// as RGBA bytes for a canvas. Everything the page shows is computed here by the library; the
// bindings (bindings.cpp) only pass text and bytes to JavaScript.
#pragma once

#include "phong/frontend/frame.hpp"
#include "phong/raster/render.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phong::web {

// What the canvas can show. The terms and the normal are the renderer's AOVs; the difference is
// |Gouraud - Phong| of the colour images, scaled so Gouraud's error is visible.
enum class View { image, emissive, ambient, diffuse, specular, normal, gouraud, phong, difference };
std::optional<View> parse_view(std::string_view name);

struct RenderRequest {
  int width = 640, height = 360;
  ShadingMode shading = ShadingMode::phong;
  View view = View::image;
  float difference_scale = 8;  // only for View::difference
  int samples = 0;             // 0: the scene's
};

class Lab {
 public:
  Lab();

  // A scene in the scene-file format; models it names are read relative to model_dir. On an
  // error the previous scene stays. The world is rebuilt only when objects or materials changed,
  // so moving the camera or a light costs no tessellation. Returns the loader's warnings.
  // `name` is what messages call the text ("scene.json", the opened file's name).
  Result<std::vector<std::string>> set_scene(const std::string& scene_json, const std::string& name);
  // After a model file is (re)written: the next set_scene rebuilds the world.
  void forget_world() { world_key_.clear(); }

  // Renders and returns the view's RGBA bytes, top row first (valid until the next render).
  Result<const std::vector<std::uint8_t>*> render(const RenderRequest& request);
  // The colour image's bytes of the last render (for View::difference, of the Phong half).
  const std::vector<std::uint8_t>& color_rgba() const { return color_rgba_; }
  const RenderStats& stats() const { return stats_; }

  // The lighting rules in force (the profile's with the scene's own over them), as `phong
  // shade --json` prints them under "options".
  std::string rules_json() const;

  // `phong explain --json` of a pixel of the last render, under its shading or the one given
  // (the comparison views show both).
  Result<std::string> explain(int x, int y, std::optional<ShadingMode> shading = std::nullopt);

  // Scene-file text for a model file of model_dir(): the command line's framing (three-quarter
  // view, its light rig, the model's materials) for an image of width x height.
  Result<std::string> scene_for_model(const std::string& file_name, int width, int height) const;

  static const char* model_dir() { return "/models"; }

 private:
  const RenderOutput& draw(int width, int height, ShadingMode shading, int samples, AovSelection aovs);

  std::optional<Frame> frame_;
  std::string world_key_;  // the objects and materials the world was built from
  Renderer renderer_;
  RenderStats stats_;
  std::vector<std::uint8_t> view_rgba_, color_rgba_;
};

}  // namespace phong::web
