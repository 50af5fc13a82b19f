// The general resolve (resolve.hpp): any sample pattern, every term image.
#include "resolve.hpp"
#include "sample_groups.hpp"
#include "texturing.hpp"
#include "vertex_colors.hpp"

namespace phong::raster {

AddFragment::AddFragment(const ResolveContext& r, ShadeEntries& entries, bool want_terms,
                         bool uv_and_albedo)
    : r_(r),
      entries_(entries),
      want_terms_(want_terms),
      uv_and_albedo_(uv_and_albedo),
      phong_(r.frame.input.settings.shading == ShadingMode::phong),
      flat_lit_(lights_triangles(r.frame)),
      maps_(r.frame.samples_maps),
      parts_(r.frame.keeps_terms) {}

std::size_t AddFragment::operator()(std::uint32_t index, double x, double y, float weight) const {
  const TriangleSetup& t = r_.setups.triangle(index);
  const float* planes = r_.setups.planes(index);
  Fragment f = fragment_at(r_.frame, t, planes, float(x), float(y));
  std::size_t i = entries_.add(f, t.facing, weight);
  const MapTexels texels =
      maps_ ? texels_of(map_samples(r_.frame, *f.material, planes, float(x), float(y)))
            : MapTexels{};
  const bool mapped = maps_ && f.material->maps.reflectance_maps();
  if (mapped) entries_.set_texels(i, texels);
  if (uv_and_albedo_) {
    const Color rho_d = material_at(*f.material, r_.frame.input.mesh, f.vertex_color).diffuse;
    entries_.set_uv_and_albedo(i, f.uv, texels.diffuse ? rho_d * *texels.diffuse : rho_d);
  }
  if (phong_) {
    if (const auto normal = normal_map_sample(r_.frame, *f.material, planes, float(x), float(y)))
      entries_.set_normal_map(i, f.tangent, f.bitangent, normal->texel.color);
    if (r_.frame.pixel_maps)
      entries_.set_pixel_texels(
          i, texels_of(pixel_map_samples(r_.frame, *f.material, planes, float(x), float(y))));
    entries_.add_to_run(i, f.material);
    return i;
  }
  const bool with_terms = want_terms_ || (mapped && parts_);
  ShadedTerms terms{};
  Color c;
  if (flat_lit_) {
    c = r_.setups.flat_color[t.triangle];
    if (with_terms) terms = r_.setups.flat_terms[t.triangle];
  } else {
    c = shade_fragment(r_.frame, r_.vertices, t, f, with_terms ? &terms : nullptr);
  }
  if (mapped) texture_lit_color(r_.frame.input.lighting, texels, c, with_terms ? &terms : nullptr);
  entries_.set_color(i, c, want_terms_ ? &terms : nullptr);
  return i;
}

namespace {

struct Accumulated {
  Color color, emissive, ambient, diffuse, specular, uv, albedo;
  Vec3 normal;
  float depth = 0;
};

// Shades each pixel once per triangle it shows. kOneSample: the pixel centre is the only
// sample, so a pixel is its triangle's colour or the background, with no grouping or weights.
template <bool kOneSample>
void resolve_tile(const ResolveContext& r) {
  const RenderSettings& settings = r.frame.input.settings;
  const int samples = kOneSample ? 1 : int(r.offsets.size());
  const bool want_terms = settings.aovs.any_term();
  const bool phong = settings.shading == ShadingMode::phong;
  const bool uv_and_albedo = settings.aovs.uv || settings.aovs.albedo;

  static thread_local ShadeEntries entries;
  static thread_local std::vector<std::uint32_t> first_entry, entry_count;
  const int width = r.tile_x1 - r.tile_x + 1, height = r.tile_y1 - r.tile_y + 1;
  entries.reserve(std::size_t(width) * height * samples);
  first_entry.resize(std::size_t(kTileSize) * kTileSize);
  entry_count.resize(std::size_t(kTileSize) * kTileSize);

  const AddFragment add(r, entries, want_terms, uv_and_albedo);

  std::array<SampleGroup, kMaxSamples> groups;
  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    for (int px = r.tile_x; px <= r.tile_x1; ++px) {
      const std::size_t pixel = std::size_t(py - r.tile_y) * kTileSize + (px - r.tile_x);
      const std::size_t base = pixel * samples;
      first_entry[pixel] = std::uint32_t(entries.count);
      if constexpr (kOneSample) {
        std::uint32_t id = r.buffers.triangle[base];
        if (id != kNoTriangle) add(id, px + 0.5, py + 0.5, 1.0f);
      } else {
        const int group_count = group_samples(&r.buffers.triangle[base], r.offsets, groups);
        for (int g = 0; g < group_count; ++g)
          add(groups[g].triangle, groups[g].mean_x(px), groups[g].mean_y(py),
              float(groups[g].count));
      }
      entry_count[pixel] = std::uint32_t(entries.count) - first_entry[pixel];
    }
  }

  if (phong) shade_phong_entries(r.frame, entries, want_terms, NormalForm::unit);

  const ImageTargets& out = r.targets;
  for (int py = r.tile_y; py <= r.tile_y1; ++py) {
    for (int px = r.tile_x; px <= r.tile_x1; ++px) {
      const std::size_t pixel = std::size_t(py - r.tile_y) * kTileSize + (px - r.tile_x);
      const std::size_t first = first_entry[pixel], count = entry_count[pixel];
      if constexpr (kOneSample) {
        if (out.alpha) out.alpha->at(px, py) = splat<Color>(count == 0 ? 0.0f : 1.0f);
        if (count == 0) {
          r.color.at(px, py) = out.alpha ? Color{} : settings.background;
          if (out.emissive) out.emissive->at(px, py) = {};
          if (out.ambient) out.ambient->at(px, py) = {};
          if (out.diffuse) out.diffuse->at(px, py) = {};
          if (out.specular) out.specular->at(px, py) = {};
          if (out.normal) out.normal->at(px, py) = {};
          if (out.depth) out.depth->at(px, py) = {};
          if (out.uv) out.uv->at(px, py) = {};
          if (out.albedo) out.albedo->at(px, py) = {};
          continue;
        }
        r.color.at(px, py) = entries.color_of(first);
        if (out.emissive) out.emissive->at(px, py) = entries.term_of(0, first);
        if (out.ambient) out.ambient->at(px, py) = entries.term_of(1, first);
        if (out.diffuse) out.diffuse->at(px, py) = entries.term_of(2, first);
        if (out.specular) out.specular->at(px, py) = entries.term_of(3, first);
        if (out.normal)
          out.normal->at(px, py) = {entries.normal[0][first], entries.normal[1][first],
                                    entries.normal[2][first]};
        if (out.depth) out.depth->at(px, py) = splat<Color>(entries.view_depth[first]);
        if (out.uv) out.uv->at(px, py) = entries.uv_of(first);
        if (out.albedo) out.albedo->at(px, py) = entries.albedo_of(first);
        continue;
      }
      Accumulated acc;
      int covered = 0;
      for (std::size_t i = first; i < first + count; ++i) {
        float weight = entries.weight[i];
        covered += int(weight);
        acc.color += weight * entries.color_of(i);
        if (want_terms) {
          acc.emissive += weight * entries.term_of(0, i);
          acc.ambient += weight * entries.term_of(1, i);
          acc.diffuse += weight * entries.term_of(2, i);
          acc.specular += weight * entries.term_of(3, i);
        }
        acc.normal +=
            weight * Vec3{entries.normal[0][i], entries.normal[1][i], entries.normal[2][i]};
        acc.depth += weight * entries.view_depth[i];
        if (uv_and_albedo) {
          acc.uv += weight * entries.uv_of(i);
          acc.albedo += weight * entries.albedo_of(i);
        }
      }
      const float inv_samples = 1.0f / float(samples);
      if (out.alpha)
        out.alpha->at(px, py) = splat<Color>(float(covered) * inv_samples);
      else
        acc.color += float(samples - covered) * settings.background;
      r.color.at(px, py) = acc.color * inv_samples;
      if (out.emissive) out.emissive->at(px, py) = acc.emissive * inv_samples;
      if (out.ambient) out.ambient->at(px, py) = acc.ambient * inv_samples;
      if (out.diffuse) out.diffuse->at(px, py) = acc.diffuse * inv_samples;
      if (out.specular) out.specular->at(px, py) = acc.specular * inv_samples;
      // Normal and depth are averaged over the covered samples only: a half-covered edge pixel
      // has the surface's depth, not half of it.
      float inv_covered = covered ? 1.0f / float(covered) : 0.0f;
      if (out.normal) {
        Vec3 n = acc.normal * inv_covered;
        out.normal->at(px, py) = {n.x, n.y, n.z};
      }
      if (out.depth) out.depth->at(px, py) = splat<Color>(acc.depth * inv_covered);
      if (out.uv) out.uv->at(px, py) = acc.uv * inv_covered;
      if (out.albedo) out.albedo->at(px, py) = acc.albedo * inv_covered;
    }
  }
}

}  // namespace

void resolve_tile_general(const ResolveContext& r) {
  if (r.offsets.size() == 1)
    resolve_tile<true>(r);
  else
    resolve_tile<false>(r);
}

}  // namespace phong::raster
