#include "gl_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace phong::gl {

namespace {

// The fragment shader evaluates OpenGL 2.1's equation (section 2.14.1) per fragment from the
// fixed-function state, so the GL side of the Phong comparison uses exactly the glLight and
// glMaterial values the Gouraud side does.
constexpr const char* kVertexShader = R"(#version 120
varying vec3 p_eye;
varying vec3 n_eye;
varying vec4 vertex_color;
void main() {
  p_eye = vec3(gl_ModelViewMatrix * gl_Vertex);
  n_eye = gl_NormalMatrix * gl_Normal;
  vertex_color = gl_Color;
  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
  gl_Position = ftransform();
})";

constexpr const char* kFragmentShader = R"(#version 120
varying vec3 p_eye;
varying vec3 n_eye;
varying vec4 vertex_color;
uniform int light_count;
uniform bool local_viewer;
uniform bool two_sided;
uniform bool color_material;
// The material comes as uniforms: Mesa does not refresh gl_FrontMaterial for a shader when
// glMaterial changes between glBegin/glEnd pairs (measured: every triangle took the first).
uniform vec3 material_ambient, material_diffuse, material_specular, material_emission;
uniform float material_shininess;
// The diffuse map as GL_MODULATE applies it (separate_specular: GL_SEPARATE_SPECULAR_COLOR).
uniform bool textured, separate_specular;
uniform sampler2D diffuse_map;
// Alpha: the diffuse alpha times the texel's (GL_MODULATE), tested as glAlphaFunc(GL_GEQUAL).
uniform float material_alpha, alpha_cutoff;
uniform bool alpha_test;
void main() {
  vec3 n = normalize(n_eye);
  bool back = two_sided && !gl_FrontFacing;
  if (back) n = -n;
  vec3 v = local_viewer ? normalize(-p_eye) : vec3(0.0, 0.0, 1.0);
  vec3 ambient = material_ambient;
  vec3 diffuse = material_diffuse;
  if (color_material) { ambient = vertex_color.rgb; diffuse = vertex_color.rgb; }
  vec3 specular = material_specular;
  float shininess = material_shininess;
  vec3 c = material_emission + ambient * gl_LightModel.ambient.rgb;
  vec3 secondary = vec3(0.0);
  for (int i = 0; i < 8; ++i) {
    if (i >= light_count) break;
    vec4 position = gl_LightSource[i].position;
    vec3 l;
    float attenuation = 1.0;
    if (position.w == 0.0) {
      l = normalize(position.xyz);
    } else {
      vec3 d = position.xyz - p_eye;
      float dist = length(d);
      l = d / dist;
      attenuation = 1.0 / (gl_LightSource[i].constantAttenuation +
                           gl_LightSource[i].linearAttenuation * dist +
                           gl_LightSource[i].quadraticAttenuation * dist * dist);
    }
    float spot = 1.0;
    if (gl_LightSource[i].spotCutoff != 180.0) {
      float cos_phi = dot(-l, normalize(gl_LightSource[i].spotDirection));
      spot = cos_phi >= gl_LightSource[i].spotCosCutoff
                 ? pow(max(cos_phi, 0.0), gl_LightSource[i].spotExponent) : 0.0;
    }
    vec3 term = ambient * gl_LightSource[i].ambient.rgb;
    float n_dot_l = dot(n, l);
    if (n_dot_l > 0.0) {
      term += n_dot_l * diffuse * gl_LightSource[i].diffuse.rgb;
      float n_dot_h = max(dot(n, normalize(l + v)), 0.0);
      float power = shininess == 0.0 ? 1.0 : pow(n_dot_h, shininess);
      vec3 specular_term = power * specular * gl_LightSource[i].specular.rgb;
      if (separate_specular)
        secondary += attenuation * spot * specular_term;
      else
        term += specular_term;
    }
    c += attenuation * spot * term;
  }
  c = clamp(c, 0.0, 1.0);
  float alpha = material_alpha;
  if (textured) {
    vec4 texel = texture2D(diffuse_map, gl_TexCoord[0].st);
    c *= texel.rgb;
    alpha *= texel.a;
  }
  if (alpha_test && alpha < alpha_cutoff) discard;
  gl_FragColor = vec4(clamp(c + clamp(secondary, 0.0, 1.0), 0.0, 1.0), alpha);
})";

GLuint compile(GLenum kind, const char* source, std::string& error) {
  GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string("shader: ") + log;
  }
  return shader;
}

void set_color(GLenum face, GLenum which, const Color& c, float alpha = 1) {
  GLfloat v[4] = {c.r, c.g, c.b, alpha};
  glMaterialfv(face, which, v);
}

// A material's alpha as OpenGL's lighting carries it: the diffuse colour's fourth value (the lit
// colour's alpha), 1 where phong does not use it.
float alpha_of(const SurfaceMaterial& m) {
  return m.alpha.mode == AlphaMode::opaque ? 1.0f : m.alpha.alpha;
}

// Blended triangles in the order phong draws them (blend_order_depth, ties in mesh order).
std::vector<std::uint32_t> blended_back_to_front(const DrawInput& input) {
  const TriangleMesh& mesh = input.mesh;
  std::vector<std::pair<float, std::uint32_t>> keyed;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::uint32_t m = mesh.triangle_materials.empty() ? 0 : mesh.triangle_materials[t];
    if (input.materials[m].alpha.mode == AlphaMode::blend)
      keyed.push_back({blend_order_depth(mesh, input.camera, t), t});
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::uint32_t> order;
  for (const auto& [depth, t] : keyed) order.push_back(t);
  return order;
}

void set_light_color(GLenum light, GLenum which, const Color& c) {
  GLfloat v[4] = {c.r, c.g, c.b, 1};
  glLightfv(light, which, v);
}

GLint gl_wrap(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::repeat: return GL_REPEAT;
    case TextureWrap::clamp_to_edge: return GL_CLAMP_TO_EDGE;
    case TextureWrap::mirrored_repeat: return GL_MIRRORED_REPEAT;
  }
  return GL_REPEAT;
}

// A texture object holding phong's own mip levels (not glGenerateMipmap's), so the two sample
// the same texels.
GLuint upload(const TextureMap& map) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const Texture& t = *map.texture;
  const bool mips = map.sampler.filter == TextureFilter::trilinear;
  const std::size_t levels = mips ? t.levels.size() : 1;
  for (std::size_t l = 0; l < levels; ++l)
    glTexImage2D(GL_TEXTURE_2D, GLint(l), GL_RGBA8, t.levels[l].width, t.levels[l].height, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, t.levels[l].rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels) - 1);
  const bool nearest = map.sampler.filter == TextureFilter::nearest;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, nearest ? GL_NEAREST : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  nearest ? GL_NEAREST : (mips ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(map.sampler.wrap_s));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(map.sampler.wrap_t));
  return name;
}

}  // namespace

struct GlRenderer::State {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
  GLuint program = 0;
  GLuint multisampled = 0, color = 0, depth = 0;  // the framebuffer object when samples > 1
};

GlRenderer::GlRenderer(int width, int height, int samples) : state_(std::make_unique<State>()) {
  state_->width = width, state_->height = height;
  state_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!state_->context) {
    error_ = "OSMesaCreateContextExt failed";
    return;
  }
  state_->buffer.assign(std::size_t(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(state_->context, state_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    error_ = "OSMesaMakeCurrent failed";
    return;
  }
  GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader, error_);
  GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader, error_);
  if (!error_.empty()) return;
  state_->program = glCreateProgram();
  glAttachShader(state_->program, vs);
  glAttachShader(state_->program, fs);
  glLinkProgram(state_->program);
  GLint linked = 0;
  glGetProgramiv(state_->program, GL_LINK_STATUS, &linked);
  if (!linked) {
    error_ = "shader program failed to link";
    return;
  }
  if (samples > 1) {
    GLint most = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &most);
    if (most < samples) {
      error_ = "this OpenGL offers at most " + std::to_string(most) + " samples per pixel";
      return;
    }
    glGenRenderbuffers(1, &state_->color);
    glBindRenderbuffer(GL_RENDERBUFFER, state_->color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &state_->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, state_->depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glGenFramebuffers(1, &state_->multisampled);
    glBindFramebuffer(GL_FRAMEBUFFER, state_->multisampled);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, state_->color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, state_->depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      error_ = "the multisampled framebuffer object is incomplete";
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
}

GlRenderer::~GlRenderer() {
  if (state_->context) OSMesaDestroyContext(state_->context);
}

Image GlRenderer::render(const DrawInput& input) {
  draw(input);
  const int w = state_->width, h = state_->height;
  // OSMesa's rows run bottom to top; phong's image runs top to bottom.
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = &state_->buffer[(std::size_t(h - 1 - y) * w + x) * 4];
      image.at(x, y) = {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
    }
  return image;
}

void GlRenderer::draw(const DrawInput& input) {
  const RenderSettings& s = input.settings;
  const int w = state_->width, h = state_->height;
  if (state_->multisampled) {
    glBindFramebuffer(GL_FRAMEBUFFER, state_->multisampled);
    glEnable(GL_MULTISAMPLE);
  }
  glViewport(0, 0, w, h);
  glDisable(GL_DITHER);  // dithering would add noise to the comparison
  glClearColor(s.background.r, s.background.g, s.background.b, 1);
  glClearDepth(1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (s.cull == CullMode::none) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(s.cull == CullMode::back ? GL_BACK : GL_FRONT);
  }
  glFrontFace(GL_CCW);

  Mat4 projection = clip_from_view(input.camera, w, h);
  Mat4 view = view_from_world(input.camera);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&projection.columns[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(&view.columns[0].x);  // light positions are given in world space, under the view

  const LightingOptions& o = input.lighting;
  GLfloat global[4] = {o.global_ambient.r, o.global_ambient.g, o.global_ambient.b, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, o.viewer == ViewerModel::local);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, o.sides == Sides::two);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, o.specular_color == SpecularColor::separate
                                                  ? GL_SEPARATE_SPECULAR_COLOR
                                                  : GL_SINGLE_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const int light_count = int(std::min<std::size_t>(8, input.lights.size()));
  for (int i = 0; i < 8; ++i) glDisable(GLenum(GL_LIGHT0 + i));
  for (int i = 0; i < light_count; ++i) {
    const Light& light = input.lights[i];
    GLenum id = GLenum(GL_LIGHT0 + i);
    glEnable(id);
    set_light_color(id, GL_AMBIENT, light.ambient);
    set_light_color(id, GL_DIFFUSE, light.diffuse);
    set_light_color(id, GL_SPECULAR, light.specular);
    if (light.type == LightType::directional) {
      // A directional light is a position at infinity, w = 0, pointing towards the light.
      GLfloat p[4] = {-light.direction.x, -light.direction.y, -light.direction.z, 0};
      glLightfv(id, GL_POSITION, p);
    } else {
      GLfloat p[4] = {light.position.x, light.position.y, light.position.z, 1};
      glLightfv(id, GL_POSITION, p);
    }
    glLightf(id, GL_CONSTANT_ATTENUATION, light.attenuation.constant);
    glLightf(id, GL_LINEAR_ATTENUATION, light.attenuation.linear);
    glLightf(id, GL_QUADRATIC_ATTENUATION, light.attenuation.quadratic);
    if (light.type == LightType::spot && light.cos_cutoff > -1) {
      GLfloat d[3] = {light.direction.x, light.direction.y, light.direction.z};
      glLightfv(id, GL_SPOT_DIRECTION, d);
      glLightf(id, GL_SPOT_CUTOFF,
               float(std::acos(double(light.cos_cutoff)) * 180 / std::numbers::pi));
      glLightf(id, GL_SPOT_EXPONENT, light.spot_exponent);
    } else {
      glLightf(id, GL_SPOT_CUTOFF, 180);  // cutoff 180 is "not a spot"
    }
  }
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  glShadeModel(s.shading == ShadingMode::flat ? GL_FLAT : GL_SMOOTH);

  const bool per_pixel = s.shading == ShadingMode::phong;
  if (per_pixel) {
    glUseProgram(state_->program);
    glUniform1i(glGetUniformLocation(state_->program, "light_count"), light_count);
    glUniform1i(glGetUniformLocation(state_->program, "local_viewer"),
                o.viewer == ViewerModel::local);
    glUniform1i(glGetUniformLocation(state_->program, "two_sided"), o.sides == Sides::two);
    glUniform1i(glGetUniformLocation(state_->program, "separate_specular"),
                o.specular_color == SpecularColor::separate);
    glUniform1i(glGetUniformLocation(state_->program, "diffuse_map"), 0);
  } else {
    glUseProgram(0);
  }

  // Client-side vertex arrays, drawn in runs of triangles that share a material, in order.
  const TriangleMesh& mesh = input.mesh;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vec3), mesh.positions.data());
  glNormalPointer(GL_FLOAT, sizeof(Vec3), mesh.normals.data());
  if (!mesh.colors.empty()) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, sizeof(Color), mesh.colors.data());
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
  }
  if (!mesh.uvs.empty()) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vec2), mesh.uvs.data());
  } else {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
  }
  std::vector<GLuint> textures;
  // The triangles of one material, as GL_TRIANGLES indices.
  auto draw_run = [&](const SurfaceMaterial& sm, const std::uint32_t* indices, std::size_t count) {
    bool vertex_colors =
        sm.vertex_colors == VertexColors::ambient_and_diffuse && !mesh.colors.empty();
    if (vertex_colors) {
      glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
      glEnable(GL_COLOR_MATERIAL);
    } else {
      glDisable(GL_COLOR_MATERIAL);
    }
    const float alpha = alpha_of(sm);
    set_color(GL_FRONT_AND_BACK, GL_AMBIENT, sm.material.ambient);
    set_color(GL_FRONT_AND_BACK, GL_DIFFUSE, sm.material.diffuse, alpha);
    set_color(GL_FRONT_AND_BACK, GL_SPECULAR, sm.material.specular);
    set_color(GL_FRONT_AND_BACK, GL_EMISSION, sm.material.emissive);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, sm.material.shininess);
    const bool alpha_test = sm.alpha.mode == AlphaMode::mask;
    if (alpha_test) {
      glEnable(GL_ALPHA_TEST);
      glAlphaFunc(GL_GEQUAL, sm.alpha.cutoff);
    } else {
      glDisable(GL_ALPHA_TEST);
    }
    const TextureMap& map = sm.maps.diffuse;
    if (map) {
      textures.push_back(upload(map));
      glMatrixMode(GL_TEXTURE);  // (s, t) = uv * scale + offset
      glLoadIdentity();
      glTranslatef(map.offset.x, map.offset.y, 0);
      glScalef(map.scale.x, map.scale.y, 1);
      glMatrixMode(GL_MODELVIEW);
      if (!per_pixel) glEnable(GL_TEXTURE_2D);
    } else {
      glDisable(GL_TEXTURE_2D);
    }
    if (per_pixel) {
      glUniform1i(glGetUniformLocation(state_->program, "textured"), bool(map));
      GLuint p = state_->program;
      glUniform1i(glGetUniformLocation(p, "color_material"), vertex_colors);
      const Material& mm = sm.material;
      glUniform3f(glGetUniformLocation(p, "material_ambient"), mm.ambient.r, mm.ambient.g,
                  mm.ambient.b);
      glUniform3f(glGetUniformLocation(p, "material_diffuse"), mm.diffuse.r, mm.diffuse.g,
                  mm.diffuse.b);
      glUniform3f(glGetUniformLocation(p, "material_specular"), mm.specular.r, mm.specular.g,
                  mm.specular.b);
      glUniform3f(glGetUniformLocation(p, "material_emission"), mm.emissive.r, mm.emissive.g,
                  mm.emissive.b);
      glUniform1f(glGetUniformLocation(p, "material_shininess"), mm.shininess);
      glUniform1f(glGetUniformLocation(p, "material_alpha"), alpha);
      glUniform1i(glGetUniformLocation(p, "alpha_test"), alpha_test);
      glUniform1f(glGetUniformLocation(p, "alpha_cutoff"), sm.alpha.cutoff);
    }
    glDrawElements(GL_TRIANGLES, GLsizei(count * 3), GL_UNSIGNED_INT, indices);
  };
  auto material_of = [&](std::size_t t) {
    return mesh.triangle_materials.empty() ? 0u : mesh.triangle_materials[t];
  };
  auto blended = [&](std::size_t t) {
    return input.materials[material_of(t)].alpha.mode == AlphaMode::blend;
  };
  // The opaque and alpha-tested triangles in mesh order, in runs that share a material...
  const std::uint32_t* indices = mesh.triangles.empty() ? nullptr : mesh.triangles[0].data();
  std::size_t run_start = 0;
  while (run_start < mesh.triangles.size()) {
    if (blended(run_start)) {
      ++run_start;
      continue;
    }
    const std::uint32_t m = material_of(run_start);
    std::size_t run_end = run_start + 1;
    while (run_end < mesh.triangles.size() && material_of(run_end) == m && !blended(run_end))
      ++run_end;
    draw_run(input.materials[m], indices + run_start * 3, run_end - run_start);
    run_start = run_end;
  }
  // ...then the blended ones back to front over them, testing depth and writing none.
  const std::vector<std::uint32_t> order = blended_back_to_front(input);
  if (!order.empty()) {
    std::vector<std::uint32_t> sorted;
    for (std::uint32_t t : order)
      sorted.insert(sorted.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (std::size_t k = 0; k < order.size();) {
      const std::uint32_t m = material_of(order[k]);
      std::size_t end = k + 1;
      while (end < order.size() && material_of(order[end]) == m) ++end;
      draw_run(input.materials[m], sorted.data() + k * 3, end - k);
      k = end;
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_TEXTURE_2D);
  if (state_->multisampled) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, state_->multisampled);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  if (!textures.empty()) glDeleteTextures(GLsizei(textures.size()), textures.data());
}

}  // namespace phong::gl
