// The colours drawn with coverage, into the image (resolve.hpp).
#include "resolve.hpp"

namespace phong::raster {

void resolve_drawn_colors(const ResolveContext& r, const ColorPlanes& colors) {
  const Color background = r.frame.input.settings.background;
  const int width = r.tile_x1 - r.tile_x + 1;
  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    const std::size_t first = std::size_t(py - r.tile_y) * kTileSize;
    if (Image8* image = r.targets.color8) {
      r.frame.lanes->drawn_row_to_unorm8(r.buffers.depth.data(), colors, first, kClearDepth,
                                         background, width,
                                         image->row(py) + 3 * std::size_t(r.tile_x));
      continue;
    }
    const float* depth = r.buffers.depth.data() + first;
    const float *red = colors.channel[0] + first, *green = colors.channel[1] + first,
                *blue = colors.channel[2] + first;
    Color* row = &r.color.at(r.tile_x, py);
    for (int i = 0; i < width; ++i)
      row[i] = depth[i] < kClearDepth ? Color{red[i], green[i], blue[i]} : background;
  }
}

}  // namespace phong::raster
