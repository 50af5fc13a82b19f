// Coverage and depth one sample at a time (coverage.hpp), for the sample counts the lane kernels
// do not take.
#include "coverage.hpp"

namespace phong::raster {

void cover_by_sample(const TriangleSetup& t, std::uint32_t index, std::uint32_t submission, int x0,
                     int y0, int x1, int y1, const CoverageBuffer& buffer,
                     const std::vector<std::array<int, 2>>& offsets) {
  const int samples = buffer.samples;
  for (int py = y0; py <= y1; ++py) {
    std::size_t k = (std::size_t(py - buffer.tile_y) * kTileSize + (x0 - buffer.tile_x)) * samples;
    for (int px = x0; px <= x1; ++px) {
      for (int s = 0; s < samples; ++s, ++k) {
        const std::int64_t X = std::int64_t(px) * kSubpixel + offsets[s][0];
        const std::int64_t Y = std::int64_t(py) * kSubpixel + offsets[s][1];
        if (!covers(t, X, Y)) continue;
        const float z = window_depth(t, X, Y);
        const bool tie_won =
            buffer.submission &&
            PHONG_SIMD_TARGET::wins_depth_tie(z, buffer.depth[k], submission, buffer.submission[k]);
        if (!(PHONG_SIMD_TARGET::depth_is_less(z, buffer.depth[k]) || tie_won)) continue;
        buffer.depth[k] = z;
        buffer.triangle[k] = index;
        if (buffer.submission) buffer.submission[k] = submission;
      }
    }
  }
}

}  // namespace phong::raster
