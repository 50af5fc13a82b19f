// phong's texture sampler against OpenGL itself (Mesa's llvmpipe through OSMesa): an unlit quad,
// textured with GL_REPLACE and tilted in perspective so that one draw runs from magnification at
// its near edge to about 10x minification at its far one, for every filter and wrap mode, with
// phong's own mip levels uploaded level by level. Each covered pixel's (s, t) is computed here
// from the quad's projective mapping at the pixel centre, and its level of detail from the
// differences across its 2x2 quad as llvmpipe takes them; the sampler must give Mesa's value to
// within 1/255 on at least 99.9% of the covered pixels (docs/textures.md has the last figures).
#include "phong/texture/texture.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace phong {
namespace {

constexpr int kSize = 512;  // even: llvmpipe's 2x2 quads pair the same rows bottom-up or top-down

struct Clip {
  double x, y, w;
};

// The quad: clip position C0 + u Cu + v Cv for (u, v) in [0, 1]^2, a trapezoid whose far edge
// (v = 1) is 12 times as far away as its near one.
constexpr Clip kC0{-0.95, -0.95, 1}, kCu{1.9, 0, 0}, kCv{0, 11.75, 11};

// (s, t) = (su u + sv v + s0, tu u + tv v + t0): straight, from -0.25 to 1.25 along each side, or
// turned by 30 degrees about the quad's centre, so that the derivatives mix s and t.
struct TexCoords {
  double su, sv, s0, tu, tv, t0;
  std::array<double, 2> at(double u, double v) const {
    return {su * u + sv * v + s0, tu * u + tv * v + t0};
  }
};
constexpr TexCoords kStraight{1.5, 0, -0.25, 0, 1.5, -0.25};
constexpr TexCoords kTurned{1.299038, -0.75, 0.225481, 0.75, 1.299038, -0.524519};

Clip clip_at(double u, double v) {
  return {kC0.x + u * kCu.x + v * kCv.x, kC0.y + u * kCu.y + v * kCv.y,
          kC0.w + u * kCu.w + v * kCv.w};
}

// (u, v) at a window position, by inverting the homography (u, v, 1) -> (x, y, w).
struct Inverse {
  double m[3][3];
  Inverse() {
    const double a[3][3] = {{kCu.x, kCv.x, kC0.x}, {kCu.y, kCv.y, kC0.y}, {kCu.w, kCv.w, kC0.w}};
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
        m[i][j] = (a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]) / det;
      }
  }
  // Texture coordinates at the centre of window pixel (px, py), py counted from the bottom.
  std::array<float, 2> st(const TexCoords& coords, int px, int py) const {
    const double xn = (px + 0.5) / kSize * 2 - 1, yn = (py + 0.5) / kSize * 2 - 1;
    const double h[3] = {m[0][0] * xn + m[0][1] * yn + m[0][2],
                         m[1][0] * xn + m[1][1] * yn + m[1][2],
                         m[2][0] * xn + m[2][1] * yn + m[2][2]};
    const auto st = coords.at(h[0] / h[2], h[1] / h[2]);
    return {float(st[0]), float(st[1])};
  }
};

struct GlContext {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(std::size_t(kSize) * kSize * 4);
  std::string renderer;
  GlContext() {
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize))
      return;
    renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  }
  ~GlContext() {
    if (context) OSMesaDestroyContext(context);
  }
};

GlContext& gl() {
  static GlContext context;
  return context;
}

GLint gl_wrap(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::repeat: return GL_REPEAT;
    case TextureWrap::clamp_to_edge: return GL_CLAMP_TO_EDGE;
    case TextureWrap::mirrored_repeat: break;
  }
  return GL_MIRRORED_REPEAT;
}

void draw_quad(const TexCoords& coords) {
  const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const int order[6] = {0, 1, 2, 0, 2, 3};
  glBegin(GL_TRIANGLES);
  for (int k : order) {
    const double u = corners[k][0], v = corners[k][1];
    const Clip c = clip_at(u, v);
    const auto st = coords.at(u, v);
    glTexCoord2d(st[0], st[1]);
    glVertex4d(c.x, c.y, 0, c.w);
  }
  glEnd();
  glFinish();
}

void prepare_frame() {
  glViewport(0, 0, kSize, kSize);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
}

// The pixels the quad covers, by Mesa's own rule: the quad drawn untextured in white.
const std::vector<bool>& coverage() {
  static const std::vector<bool> covered = [] {
    prepare_frame();
    glDisable(GL_TEXTURE_2D);
    glColor4f(1, 1, 1, 1);
    draw_quad(kStraight);
    std::vector<bool> mask(std::size_t(kSize) * kSize);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = gl().buffer[i * 4] == 255;
    return mask;
  }();
  return covered;
}

void render_with_gl(const Texture& texture, const SamplerSettings& sampler,
                    const TexCoords& coords) {
  prepare_frame();
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t level = 0; level < texture.levels.size(); ++level) {
    const TextureLevel& l = texture.levels[level];
    glTexImage2D(GL_TEXTURE_2D, GLint(level), GL_RGBA8, l.width, l.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, l.rgba.data());
  }
  const GLint min = sampler.filter == TextureFilter::nearest    ? GL_NEAREST
                    : sampler.filter == TextureFilter::bilinear ? GL_LINEAR
                                                                : GL_LINEAR_MIPMAP_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                  sampler.filter == TextureFilter::nearest ? GL_NEAREST : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(sampler.wrap_s));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(sampler.wrap_t));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  draw_quad(coords);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &name);
}

Texture noise_texture(int width, int height, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4);
  for (auto& v : rgba) v = std::uint8_t(random() & 0xff);
  return make_texture(width, height, rgba);
}

struct Case {
  std::string name;
  Texture texture;
  SamplerSettings sampler;
  TexCoords coords;
};

struct Figures {
  std::size_t covered = 0, exact = 0, within_one = 0;
  int max_difference = 0;
};

struct Worst {
  int difference, px, py;
  float s, t, lod;
  std::array<int, 4> phong, mesa;
};

Figures compare(const Case& c, std::vector<Worst>& worst) {
  static const Inverse inverse;
  const std::vector<bool>& covered = coverage();  // drawn first: it uses the same buffer
  render_with_gl(c.texture, c.sampler, c.coords);
  Figures f;
  for (int py = 0; py < kSize; ++py)
    for (int px = 0; px < kSize; ++px) {
      if (!covered[std::size_t(py) * kSize + px]) continue;
      const auto [s, t] = inverse.st(c.coords, px, py);
      // llvmpipe's quads start at even rows of its top-down framebuffer, the upper row of each
      // pair here; d/dx and d/dy are taken from that quad's upper-left pixel
      // (lp_build_packed_ddx_ddy_twocoord).
      const int x0 = px & ~1, y_upper = (py & ~1) + 1;
      const auto base = inverse.st(c.coords, x0, y_upper),
                 right = inverse.st(c.coords, x0 + 1, y_upper),
                 below = inverse.st(c.coords, x0, y_upper - 1);
      const float lod = level_of_detail(c.texture, right[0] - base[0], right[1] - base[1],
                                        below[0] - base[0], below[1] - base[1]);
      const Texel texel = sample_texture(c.texture, c.sampler, s, t, lod);
      const float mine_f[4] = {texel.color.r, texel.color.g, texel.color.b, texel.alpha};
      const std::uint8_t* theirs = &gl().buffer[(std::size_t(py) * kSize + px) * 4];
      Worst w{0, px, py, s, t, lod, {}, {}};
      for (int k = 0; k < 4; ++k) {
        w.phong[k] = int(std::lround(mine_f[k] * 255));
        w.mesa[k] = theirs[k];
        w.difference = std::max(w.difference, std::abs(w.phong[k] - w.mesa[k]));
      }
      ++f.covered;
      f.exact += w.difference == 0;
      f.within_one += w.difference <= 1;
      f.max_difference = std::max(f.max_difference, w.difference);
      if (w.difference > 1 && (worst.size() < 5 || w.difference > worst.back().difference)) {
        worst.push_back(w);
        std::sort(worst.begin(), worst.end(),
                  [](const Worst& a, const Worst& b) { return a.difference > b.difference; });
        if (worst.size() > 5) worst.pop_back();
      }
    }
  return f;
}

std::vector<Case> make_cases() {
  std::vector<Case> all;
  const std::pair<const char*, Texture> textures[] = {{"noise256", noise_texture(256, 256, 11)},
                                                      {"noise37x29", noise_texture(37, 29, 12)}};
  const std::pair<const char*, TextureFilter> filters[] = {{"nearest", TextureFilter::nearest},
                                                           {"bilinear", TextureFilter::bilinear},
                                                           {"trilinear", TextureFilter::trilinear}};
  const std::tuple<const char*, TextureWrap, TextureWrap> wraps[] = {
      {"repeat", TextureWrap::repeat, TextureWrap::repeat},
      {"clamp", TextureWrap::clamp_to_edge, TextureWrap::clamp_to_edge},
      {"mirrored", TextureWrap::mirrored_repeat, TextureWrap::mirrored_repeat},
      {"repeat_s_mirrored_t", TextureWrap::repeat, TextureWrap::mirrored_repeat}};
  const std::pair<const char*, TexCoords> mappings[] = {{"", kStraight}, {"_turned", kTurned}};
  for (const auto& [mapping_name, coords] : mappings)
    for (const auto& [texture_name, texture] : textures)
      for (const auto& [filter_name, filter] : filters)
        for (const auto& [wrap_name, wrap_s, wrap_t] : wraps)
          all.push_back(
              {std::string(texture_name) + "_" + filter_name + "_" + wrap_name + mapping_name,
               texture,
               {.wrap_s = wrap_s, .wrap_t = wrap_t, .filter = filter},
               coords});
  return all;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = make_cases();
  return all;
}

class TextureConformance : public ::testing::TestWithParam<std::size_t> {};

TEST_P(TextureConformance, MatchesMesaWithinOneStepOnAlmostEveryPixel) {
  ASSERT_NE(gl().context, nullptr) << "no OSMesa context";
  ASSERT_NE(gl().renderer.find("llvmpipe"), std::string::npos)
      << "the reference is llvmpipe; this Mesa renders with " << gl().renderer;
  const Case& c = cases()[GetParam()];
  std::vector<Worst> worst;
  const Figures f = compare(c, worst);
  ASSERT_GT(f.covered, std::size_t(kSize) * kSize / 4);
  const double within = 100.0 * double(f.within_one) / double(f.covered);
  std::printf("%-36s covered %6zu  exact %7.3f%%  within 1/255 %7.3f%%  max %d/255\n",
              c.name.c_str(), f.covered, 100.0 * double(f.exact) / double(f.covered), within,
              f.max_difference);
  // The coordinates in texels of level 0 show the usual cause: a pixel centre on a texel
  // border (nearest) to within the rounding of llvmpipe's interpolation.
  const TextureLevel& base = c.texture.levels[0];
  for (const Worst& w : worst)
    std::printf(
        "  pixel (%d, %d) s*w %.5f t*h %.5f lod %.4f: phong %d %d %d %d, Mesa %d %d %d %d "
        "(%d off)\n",
        w.px, w.py, double(w.s) * base.width, double(w.t) * base.height, double(w.lod), w.phong[0],
        w.phong[1], w.phong[2], w.phong[3], w.mesa[0], w.mesa[1], w.mesa[2], w.mesa[3],
        w.difference);
  EXPECT_GE(within, 99.9);
}

std::string case_name(const ::testing::TestParamInfo<std::size_t>& info) {
  return cases()[info.param].name;
}

INSTANTIATE_TEST_SUITE_P(Samplers, TextureConformance,
                         ::testing::Range(std::size_t(0), cases().size()), case_name);

}  // namespace
}  // namespace phong
