// The Utah teapot (Newell 1975), tessellated from its 32 bicubic Bezier patches. The patch data
// is not part of phong: it is read from the copy Debian's povray-examples package installs
// (teapot.inc, Creative Commons Attribution 3.0, adapted by Alexander Enzmann).
#include "phong/mesh/load.hpp"
#include "text_scan.hpp"

#include <array>
#include <cmath>

namespace phong {

namespace {

using Patch = std::array<Vec3, 16>;  // row-major 4 x 4 control points

// Reads every "bicubic_patch { ... <x, y, z> x 16 ... }" of a POV-Ray include file.
Result<std::vector<Patch>> read_patches(const std::filesystem::path& path) {
  auto file = mesh_detail::read_model_file(path, 1 << 20);
  if (!file)
    return Error{file.error().message +
                 " (the teapot primitive reads its patches from "
                 "Debian's povray-examples package)"};
  const std::string& text = file.value();
  std::vector<Patch> patches;
  std::size_t at = 0;
  while ((at = text.find("bicubic_patch", at)) != std::string::npos) {
    Patch patch;
    std::size_t end = text.find('}', text.find('{', at));  // the patch's first closing brace
    for (Vec3& point : patch) {
      std::size_t open = text.find('<', at), close = text.find('>', open);
      if (open == std::string::npos || close == std::string::npos || close > end)
        return Error{path.string() + ": patch " + std::to_string(patches.size()) +
                     " has fewer than 16 control points"};
      std::string_view triple(text.data() + open + 1, close - open - 1);
      std::size_t c1 = triple.find(','), c2 = triple.find(',', c1 + 1);
      auto trim = [](std::string_view s) {
        while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
        while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
        return s;
      };
      auto x = mesh_detail::parse_float(trim(triple.substr(0, c1)));
      auto y = c1 == std::string_view::npos
                   ? std::nullopt
                   : mesh_detail::parse_float(trim(triple.substr(c1 + 1, c2 - c1 - 1)));
      auto z = c2 == std::string_view::npos ? std::nullopt
                                            : mesh_detail::parse_float(trim(triple.substr(c2 + 1)));
      if (!x || !y || !z)
        return Error{path.string() + ": patch " + std::to_string(patches.size()) + ": \"<" +
                     std::string(triple) + ">\" is not a point"};
      point = {*x, *y, *z};
      at = close + 1;
    }
    patches.push_back(patch);
    at = end;
  }
  if (patches.size() != 32)
    return Error{path.string() + ": " + std::to_string(patches.size()) +
                 " Bezier patches; the Utah teapot has 32"};
  return patches;
}

Vec3 bezier(const Patch& p, float u, float v) {
  auto basis = [](float t) {
    float s = 1 - t;
    return std::array<float, 4>{s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
  };
  std::array<float, 4> bu = basis(u), bv = basis(v);
  Vec3 out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out += (bu[i] * bv[j]) * p[std::size_t(i * 4 + j)];
  return out;
}

}  // namespace

Result<TriangleMesh> make_teapot(const std::filesystem::path& patches_file, float height,
                                 int segments) {
  auto patches = read_patches(patches_file);
  if (!patches) return patches.error();
  // The data is z-up and 3.15 units high; phong's primitives are y-up. (x, y, z) -> (x, z, -y)
  // is a rotation, so windings keep their sense. Positions snap to 1e-5 so that the edges of
  // neighbouring patches weld.
  constexpr float kDataHeight = 3.15f;
  const float scale = height / kDataHeight;
  auto place = [&](const Vec3& p) {
    Vec3 q{p.x, p.z, -p.y};
    for (std::size_t k = 0; k < 3; ++k) q[k] = std::round(q[k] * scale * 1e5f) / 1e5f;
    return q;
  };
  const int n = std::max(2, segments / 4);
  TriangleMesh mesh;
  for (const Patch& patch : patches.value()) {
    std::uint32_t base = std::uint32_t(mesh.positions.size());
    // Each patch carries the whole picture, upright: s around the body, t up it (as
    // glutSolidTeapot's texture coordinates do, patch by patch), so the body wraps it four
    // times. The seams between patches split their vertices (weld keeps differing uvs apart).
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const float u = float(i) / float(n), v = float(j) / float(n);
        mesh.positions.push_back(place(bezier(patch, u, v)));
        mesh.uvs.push_back({v, 1 - u});
      }
    auto at = [&](int i, int j) { return base + std::uint32_t(i * (n + 1) + j); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        // The patches run u down the body and v around it clockwise seen from outside, so the
        // counter-clockwise (front) order is (i, j), (i + 1, j + 1), (i + 1, j).
        mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      }
  }
  weld_identical_positions(mesh);
  // Patches that meet at the lid's knob and the bottom's centre collapse rows to a point (whose
  // vertices stay apart by their uvs).
  const auto& at = mesh.positions;
  std::erase_if(mesh.triangles, [&](const auto& t) {
    return at[t[0]] == at[t[1]] || at[t[1]] == at[t[2]] || at[t[0]] == at[t[2]];
  });
  return mesh;
}

}  // namespace phong
