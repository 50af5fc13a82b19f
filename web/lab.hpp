// The Phong lab's session: one scene made ready to draw, the last frame rendered and its views
// as RGBA bytes for a canvas. Everything the page shows is computed here by the library; the
// bindings (bindings.cpp) only pass text and bytes to JavaScript.
#pragma once

#include "dropped_images.hpp"
#include "phong/frontend/prepared_scene.hpp"
#include "phong/frontend/render_overrides.hpp"
#include "phong/raster/render.hpp"
#include "phong/report/report.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phong::web {

// What the canvas can show. The terms and the normal are the renderer's AOVs; the difference is
// |Gouraud - Phong| of the colour images, scaled so Gouraud's error is visible.
enum class View { image, emissive, ambient, diffuse, specular, normal, gouraud, phong, difference };
std::optional<View> parse_view(std::string_view name);

// Drawn over the view's bytes: the triangles' edges where they are in front (wireframe.hpp).
enum class Overlay { none, wireframe };

struct RenderRequest {
  RenderOverrides overrides;  // size, shading, samples: the scene's where not given
  View view = View::image;
  float difference_scale = 8;  // only for View::difference
  Overlay overlay = Overlay::none;
};

// The page's limits: the command line's, with fewer pixels a frame, so that a frame, its views
// and their bytes fit in the module's 2 GiB (nothing on the page raises it).
inline const SceneLimits kPageSceneLimits = [] {
  SceneLimits limits;
  limits.max_pixels = 4096LL * 4096LL;
  limits.max_pixels_option = {};
  return limits;
}();

class Lab {
 public:
  Lab();

  // A scene in the scene-file format; models it names are read relative to model_dir. On an
  // error the previous scene stays. The world is rebuilt only when objects or materials changed,
  // so moving the camera or a light costs no tessellation. Returns the loader's warnings and the
  // world's (which hold while it is drawn).
  // `name` is what messages call the text ("scene.json", the opened file's name).
  Result<std::vector<std::string>> set_scene(const std::string& scene_json,
                                             const std::string& name);
  // After a model file is (re)written: the next set_scene rebuilds the world.
  void forget_world() { world_key_.clear(); }

  // Images for the texture maps of the models and scenes set next, by file name (the world is
  // rebuilt at the next set_scene): dropped_images.hpp.
  std::optional<Error> add_image(const std::string& file_name, int width, int height,
                                 std::span<const std::uint8_t> rgba_top_first);
  void clear_images();
  std::size_t image_count() const { return images_.size(); }

  // The check render() makes of its overrides, against the current scene: the library's
  // (apply_render_overrides) with kPageSceneLimits.
  std::optional<Error> check(const RenderOverrides& overrides) const;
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
  // `phong explain`'s text form of the same pixel (report::explain_text).
  Result<std::string> explain_text(int x, int y, std::optional<ShadingMode> shading = std::nullopt);
  // The curves of each light's factors at the pixel with the probe's values marked
  // (lighting_curves.hpp): a JSON array per light of the last render's scene, in its order.
  Result<std::string> curves(int x, int y, std::optional<ShadingMode> shading = std::nullopt);

  // Where world points land on the last render's image, in pixels (x right, y down, pixel
  // (i, j) covers [i, i + 1) x [j, j + 1)), with the scene's camera; a point behind the eye
  // has no place (nullopt).
  std::vector<std::optional<std::array<double, 2>>> project(std::span<const Vec3> points) const;

  // Scene-file text for a model file of model_dir(): the command line's framing (three-quarter
  // view, its light rig, the model's materials) for an image of width x height.
  Result<std::string> scene_for_model(const std::string& file_name, int width, int height) const;

  static const char* model_dir() { return "/models"; }

 private:
  // What a frame with these overrides draws: the scene's image and shading, overridden.
  struct Drawn {
    ImageSettings image;
    ShadingMode shading;
  };
  Result<Drawn> drawn_with(const RenderOverrides& overrides) const;
  Result<report::PixelExplanation> explanation(int x, int y, std::optional<ShadingMode> shading);
  const RenderOutput& draw(const ImageSettings& image, ShadingMode shading, AovSelection aovs,
                           ColorFormat color_format);

  std::optional<PreparedScene> frame_;
  DroppedImages images_;
  std::string world_key_;  // the objects and materials the world was built from
  Renderer renderer_;
  RenderStats stats_;
  std::vector<std::uint8_t> view_rgba_, color_rgba_;
};

}  // namespace phong::web
