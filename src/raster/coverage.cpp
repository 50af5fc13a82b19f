// Coverage and depth one sample at a time (coverage.hpp), for alpha-tested triangles.
#include "coverage.hpp"
#include "texturing.hpp"

namespace phong::raster {

bool AlphaTest::passes(int px, int py) const {
  const float a = surface_alpha(frame, material, planes, float(px) + 0.5f, float(py) + 0.5f);
  return a >= material.alpha.cutoff;
}

void cover_by_sample(const TriangleSetup& t, std::uint32_t index, std::uint32_t submission, int x0,
                     int y0, int x1, int y1, const CoverageBuffer& buffer,
                     const std::vector<std::array<int, 2>>& offsets, const AlphaTest* test) {
  const int samples = buffer.samples;
  const auto sample_x = [&](int px, int s) { return sample_at(px, offsets[s][0]); };
  const auto sample_y = [&](int py, int s) { return sample_at(py, offsets[s][1]); };
  for (int py = y0; py <= y1; ++py) {
    std::size_t k = (std::size_t(py - buffer.tile_y) * kTileSize + (x0 - buffer.tile_x)) * samples;
    for (int px = x0; px <= x1; ++px, k += samples) {
      if (test) {
        // Tested only where the triangle covers a sample: the test samples textures.
        bool any = false;
        for (int s = 0; s < samples && !any; ++s) any = covers(t, sample_x(px, s), sample_y(py, s));
        if (!any || !test->passes(px, py)) continue;
      }
      for (int s = 0; s < samples; ++s) {
        const std::size_t at = k + std::size_t(s);
        const std::int64_t X = sample_x(px, s), Y = sample_y(py, s);
        if (!covers(t, X, Y)) continue;
        const float z = window_depth(t, X, Y);
        const bool tie_won =
            buffer.submission && PHONG_SIMD_TARGET::wins_depth_tie(z, buffer.depth[at], submission,
                                                                   buffer.submission[at]);
        if (!(PHONG_SIMD_TARGET::depth_is_less(z, buffer.depth[at]) || tie_won)) continue;
        buffer.depth[at] = z;
        buffer.triangle[at] = index;
        if (buffer.submission) buffer.submission[at] = submission;
      }
    }
  }
}

}  // namespace phong::raster
