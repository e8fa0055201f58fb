#include "render/renderer.h"

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "render/gl/gl.h"
#include "render/gl/shaders.h"

namespace flyer {

const char* anti_aliasing_name(AntiAliasing aa) {
  return enum_name(kAntiAliasingNames, aa);
}

AntiAliasing anti_aliasing_from_name(const std::string& name) {
  return enum_from_name(kAntiAliasingNames, "--aa", name);
}

namespace {

constexpr int kMsaaSamples = 4;
constexpr int kSlices = 16, kStacks = 5;

// The unit capsule: (dir.xyz, end) per vertex, as triangles.
std::vector<float> capsule_template() {
  struct V {
    float x, y, z, end;
  };
  auto ring = [](int stack, bool top) {
    std::vector<V> r;
    const double phi = 0.5 * kPi * stack / kStacks;  // 0 at the equator
    for (int j = 0; j <= kSlices; ++j) {
      const double th = 2.0 * kPi * j / kSlices;
      const double c = std::cos(phi);
      r.push_back({float(c * std::cos(th)), float(c * std::sin(th)),
                   float((top ? 1 : -1) * std::sin(phi)), top ? 1.0f : 0.0f});
    }
    return r;
  };
  std::vector<float> out;
  auto quad = [&](const V& a, const V& b, const V& c, const V& d) {
    for (const V* v : {&a, &b, &c, &a, &c, &d}) out.insert(out.end(), {v->x, v->y, v->z, v->end});
  };
  for (bool top : {true, false}) {
    for (int i = 0; i < kStacks; ++i) {
      const auto r0 = ring(i, top), r1 = ring(i + 1, top);
      for (int j = 0; j < kSlices; ++j) quad(r0[j], r0[j + 1], r1[j + 1], r1[j]);
    }
  }
  const auto bottom = ring(0, false), top = ring(0, true);
  for (int j = 0; j < kSlices; ++j) quad(bottom[j], bottom[j + 1], top[j + 1], top[j]);
  return out;
}

}  // namespace

struct Renderer::Gl {
  GLuint sky, ground, capsule, triangle, line, text, fxaa, copy;
  GLuint empty_vao, quad_vao, quad_vbo;
  GLuint capsule_vao, capsule_vbo, instance_vbo;
  GLsizei capsule_vertices = 0;
  GLuint triangle_vao, triangle_vbo, line_vao, line_vbo, text_vao, text_vbo;
  GLuint scene_fbo, scene_color = 0, scene_color_rb = 0, scene_depth;
  GLuint final_fbo = 0, final_color = 0;  // MSAA resolves here
  GLuint fxaa_source = 0;                 // the creature's box, copied out for FXAA to read
  GLuint output_fbo = 0;                  // where text is drawn and pixels are read
  std::map<int, GLuint> font_textures;
  std::vector<std::uint8_t> readback;
};

namespace {

GLint loc(GLuint program, const char* name) {
  return glGetUniformLocation(program, name);
}

void set_matrix(GLuint program, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(loc(program, name), 1, GL_FALSE, m.data());
}

GLuint texture_rgba(int w, int h) {
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

void check_fbo(const char* which) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string("OpenGL: the ") + which + " framebuffer is incomplete");
  }
}

}  // namespace

Renderer::Renderer(int width, int height, AntiAliasing aa, const std::string& font_path)
    : width_(width), height_(height), aa_(aa), font_path_(font_path), gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  using namespace shaders;
  g.sky = gl::make_program("sky", kSkyVertex, kSkyFragment);
  g.ground = gl::make_program("ground", kGroundVertex, kGroundFragment);
  g.capsule = gl::make_program("capsule", kCapsuleVertex, kLitFragment);
  g.triangle = gl::make_program("membrane", kTriangleVertex, kLitFragment);
  g.line = gl::make_program("line", kLineVertex, kLineFragment);
  g.text = gl::make_program("text", kTextVertex, kTextFragment);
  g.fxaa = gl::make_program("fxaa", kFullscreenVertex, kFxaaFragment);
  g.copy = gl::make_program("copy", kFullscreenVertex, kCopyFragment);

  glGenVertexArrays(1, &g.empty_vao);
  // A unit quad (two triangles over [-1, 1]^2) for the ground.
  const float quad[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glGenVertexArrays(1, &g.quad_vao);
  glBindVertexArray(g.quad_vao);
  glGenBuffers(1, &g.quad_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.quad_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);

  const std::vector<float> cap = capsule_template();
  g.capsule_vertices = static_cast<GLsizei>(cap.size() / 4);
  glGenVertexArrays(1, &g.capsule_vao);
  glBindVertexArray(g.capsule_vao);
  glGenBuffers(1, &g.capsule_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.capsule_vbo);
  glBufferData(GL_ARRAY_BUFFER, cap.size() * sizeof(float), cap.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 16, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(12));
  glGenBuffers(1, &g.instance_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo);
  const GLsizei stride = 11 * sizeof(float);
  const int sizes[] = {3, 3, 1, 4};
  std::size_t offset = 0;
  for (int i = 0; i < 4; ++i) {
    glEnableVertexAttribArray(2 + i);
    glVertexAttribPointer(2 + i, sizes[i], GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offset));
    glVertexAttribDivisor(2 + i, 1);
    offset += sizes[i] * sizeof(float);
  }

  auto stream_vao = [](GLuint& vao, GLuint& vbo, std::initializer_list<int> attribute_sizes) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    int total = 0;
    for (int s : attribute_sizes) total += s;
    int index = 0, at = 0;
    for (int s : attribute_sizes) {
      glEnableVertexAttribArray(index);
      glVertexAttribPointer(index, s, GL_FLOAT, GL_FALSE, total * sizeof(float),
                            reinterpret_cast<void*>(at * sizeof(float)));
      ++index;
      at += s;
    }
  };
  stream_vao(g.triangle_vao, g.triangle_vbo, {3, 3, 4});
  stream_vao(g.line_vao, g.line_vbo, {4, 4, 2});
  stream_vao(g.text_vao, g.text_vbo, {2, 2, 4});
  glBindVertexArray(0);

  // The scene framebuffer: multisampled renderbuffers for MSAA, else a texture to post-process.
  glGenFramebuffers(1, &g.scene_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.scene_fbo);
  glGenRenderbuffers(1, &g.scene_depth);
  if (aa_ == AntiAliasing::kMsaa) {
    glGenRenderbuffers(1, &g.scene_color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, g.scene_color_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kMsaaSamples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              g.scene_color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, g.scene_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kMsaaSamples, GL_DEPTH24_STENCIL8, width,
                                     height);
  } else {
    g.scene_color = texture_rgba(width, height);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.scene_color, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, g.scene_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  }
  // The stencil lets each shadow pixel darken once, however many parts overlap there.
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            g.scene_depth);
  check_fbo("scene");
  if (aa_ == AntiAliasing::kMsaa) {
    glGenFramebuffers(1, &g.final_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g.final_fbo);
    g.final_color = texture_rgba(width, height);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.final_color, 0);
    check_fbo("resolve");
    g.output_fbo = g.final_fbo;
  } else {
    g.output_fbo = g.scene_fbo;
  }
  if (aa_ == AntiAliasing::kFxaa) g.fxaa_source = texture_rgba(width, height);
  gl::check("renderer set-up");
}

Renderer::~Renderer() = default;  // the context owns the GL objects and goes with them

const FontAtlas& Renderer::font(float size) {
  const int key = static_cast<int>(std::lround(size));
  auto& slot = fonts_[key];
  if (!slot) {
    slot = std::make_unique<FontAtlas>(font_path_, static_cast<float>(key));
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, slot->atlas_size(), slot->atlas_size(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, slot->atlas().data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_->font_textures[key] = t;
  }
  return *slot;
}

void Renderer::draw_world(const Scene& s, const Eigen::Matrix4f& view,
                          const Eigen::Matrix4f& proj) {
  Gl& g = *gl_;
  const Eigen::Matrix4f vp = proj * view;
  const Eigen::Vector3f eye = s.camera.eye.cast<float>();

  // Ground.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(g.ground);
  set_matrix(g.ground, "view_proj", vp);
  glUniform2f(loc(g.ground, "centre"), eye.x(), eye.y());
  glUniform1f(loc(g.ground, "extent"), static_cast<float>(0.9 * s.far));
  glUniform3fv(loc(g.ground, "eye"), 1, eye.data());
  glUniform1f(loc(g.ground, "spacing"), static_cast<float>(s.grid_spacing));
  glUniform1f(loc(g.ground, "fog_distance"), static_cast<float>(60.0 * s.grid_spacing));
  glBindVertexArray(g.quad_vao);
  glDrawArrays(GL_TRIANGLES, 0, 6);

  // Sky, at the far plane after the ground: shaded only where the ground is not.
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glUseProgram(g.sky);
  const Eigen::Matrix3f camera_to_world = view.block<3, 3>(0, 0).transpose();
  glUniformMatrix3fv(loc(g.sky, "camera_to_world"), 1, GL_FALSE, camera_to_world.data());
  const float ty = 1.0f / proj(1, 1), tx = 1.0f / proj(0, 0);
  glUniform2f(loc(g.sky, "half_extent"), tx, ty);
  glBindVertexArray(g.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);

  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Capsules and membranes: the opaque capsules first, then the creature's shadow (capsules
  // and membranes flattened onto the ground along the sun), then the ghost's translucent
  // capsules.
  std::vector<float> solid, ghost;
  for (const SceneCapsule& c : s.capsules) {
    auto& inst = c.ghost ? ghost : solid;
    inst.insert(inst.end(), {c.a.x(), c.a.y(), c.a.z(), c.b.x(), c.b.y(), c.b.z(), c.radius,
                             c.color[0], c.color[1], c.color[2], c.color[3]});
  }
  std::vector<float> membranes;
  for (const SceneTriangle& t : s.triangles) {
    Eigen::Vector3f n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
    if (n.norm() > 0) n.normalize();
    for (const auto& p : t.v) {
      membranes.insert(membranes.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), t.color[0],
                                         t.color[1], t.color[2], t.color[3]});
    }
  }
  for (GLuint program : {g.capsule, g.triangle}) {
    glUseProgram(program);
    set_matrix(program, "view_proj", vp);
    glUniform3fv(loc(program, "eye"), 1, eye.data());
    glUniform3fv(loc(program, "sun"), 1, s.sun.data());
    glUniform1i(loc(program, "flatten"), 0);
    glUniform1f(loc(program, "shadow_alpha"), 0.0f);
  }
  auto draw_capsules = [&](const std::vector<float>& inst) {
    if (inst.empty()) return;
    glUseProgram(g.capsule);
    glBindVertexArray(g.capsule_vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo);
    glBufferData(GL_ARRAY_BUFFER, inst.size() * sizeof(float), inst.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLES, 0, g.capsule_vertices,
                          static_cast<GLsizei>(inst.size() / 11));
  };
  auto draw_membranes = [&](int first, int count) {
    if (count == 0) return;
    glUseProgram(g.triangle);
    glBindVertexArray(g.triangle_vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.triangle_vbo);
    glBufferData(GL_ARRAY_BUFFER, membranes.size() * sizeof(float), membranes.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, first * 3, count * 3);
  };
  int solid_triangles = 0;  // the creature's membranes come before the ghost's
  while (solid_triangles < static_cast<int>(s.triangles.size()) &&
         !s.triangles[solid_triangles].ghost) {
    ++solid_triangles;
  }
  draw_capsules(solid);
  if (s.shadow_alpha > 0.0f) {
    glDepthMask(GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (GLuint program : {g.capsule, g.triangle}) {
      glUseProgram(program);
      glUniform1i(loc(program, "flatten"), 1);
      glUniform1f(loc(program, "shadow_alpha"), s.shadow_alpha);
    }
    draw_capsules(solid);
    draw_membranes(0, solid_triangles);
    for (GLuint program : {g.capsule, g.triangle}) {
      glUseProgram(program);
      glUniform1i(loc(program, "flatten"), 0);
      glUniform1f(loc(program, "shadow_alpha"), 0.0f);
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
  }
  glDepthMask(GL_FALSE);
  draw_capsules(ghost);
  glDepthMask(GL_TRUE);

  draw_lines(s, vp);

  // Membranes and tail: translucent and two-sided, after everything opaque.
  glDepthMask(GL_FALSE);
  draw_membranes(0, static_cast<int>(s.triangles.size()));
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Renderer::draw_lines(const Scene& s, const Eigen::Matrix4f& vp) {
  Gl& g = *gl_;
  std::vector<float> v;
  const float hw = 0.5f * width_, hh = 0.5f * height_;
  for (const ScenePolyline& l : s.lines) {
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      const Eigen::Vector4f c0 = vp * l.points[i].homogeneous();
      const Eigen::Vector4f c1 = vp * l.points[i + 1].homogeneous();
      if (c0.w() <= 1e-6f || c1.w() <= 1e-6f) continue;  // behind the camera
      const Eigen::Vector2f d((c1.x() / c1.w() - c0.x() / c0.w()) * hw,
                              (c1.y() / c1.w() - c0.y() / c0.w()) * hh);
      if (d.norm() < 1e-4f) continue;
      // One pixel wider on each side than the line: that pixel fades out in the shader.
      const float half = 0.5f * l.width_px + 1.0f;
      const Eigen::Vector2f n = Eigen::Vector2f(-d.y(), d.x()).normalized() * half;
      const Eigen::Vector4f o(n.x() / hw, n.y() / hh, 0, 0);
      const Eigen::Vector4f q[4] = {c0 + o * c0.w(), c0 - o * c0.w(), c1 - o * c1.w(),
                                    c1 + o * c1.w()};
      const float side[4] = {1.0f, -1.0f, -1.0f, 1.0f};
      for (int k : {0, 1, 2, 0, 2, 3}) {
        v.insert(v.end(), {q[k].x(), q[k].y(), q[k].z(), q[k].w(), l.color[0], l.color[1],
                           l.color[2], l.color[3], side[k], half});
      }
    }
  }
  if (v.empty()) return;
  glUseProgram(g.line);
  glBindVertexArray(g.line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.line_vbo);
  glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 10));
}

void Renderer::draw_texts(const Scene& s) {
  if (s.texts.empty()) return;
  Gl& g = *gl_;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(g.text);
  glUniform2f(loc(g.text, "viewport"), float(width_), float(height_));
  glBindVertexArray(g.text_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.text_vbo);
  for (const SceneText& t : s.texts) {
    const FontAtlas& f = font(t.size_px);
    // A dark translucent box behind the line keeps it legible over sky and ground.
    const float pad = 0.3f * t.size_px;
    const float x0 = t.x - pad, y0 = t.y - pad, x1 = t.x + f.width(t.text) + pad,
                y1 = t.y + 1.25f * t.size_px + pad;
    const float box[] = {x0, y0, 0, 0, 0, 0, 0, 0.45f, x1, y0, 0, 0, 0, 0, 0, 0.45f,
                         x1, y1, 0, 0, 0, 0, 0, 0.45f, x0, y0, 0, 0, 0, 0, 0, 0.45f,
                         x1, y1, 0, 0, 0, 0, 0, 0.45f, x0, y1, 0, 0, 0, 0, 0, 0.45f};
    glUniform1i(loc(g.text, "solid"), 1);
    glBufferData(GL_ARRAY_BUFFER, sizeof box, box, GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    std::vector<float> v;
    for (const auto& q : f.layout(t.text, t.x, t.y + f.ascent())) {
      const float c[4] = {t.color[0], t.color[1], t.color[2], t.color[3]};
      const float corners[6][4] = {{q.x0, q.y0, q.s0, q.t0}, {q.x1, q.y0, q.s1, q.t0},
                                   {q.x1, q.y1, q.s1, q.t1}, {q.x0, q.y0, q.s0, q.t0},
                                   {q.x1, q.y1, q.s1, q.t1}, {q.x0, q.y1, q.s0, q.t1}};
      for (const auto& k : corners)
        v.insert(v.end(), {k[0], k[1], k[2], k[3], c[0], c[1], c[2], c[3]});
    }
    glUniform1i(loc(g.text, "solid"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.font_textures[static_cast<int>(std::lround(t.size_px))]);
    glUniform1i(loc(g.text, "atlas"), 0);
    glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 8));
  }
  glDisable(GL_BLEND);
}

std::array<int, 4> Renderer::creature_box(const Scene& s, const Eigen::Matrix4f& vp,
                                          float focal) const {
  // Pixel bounds (x0, y0, x1, y1; GL's y up) of every capsule and triangle, with a margin for
  // the radius and the FXAA search; the whole image when something is behind the camera.
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  const float scale = 0.5f * height_ * focal;  // pixels per unit of size at w = 1
  auto add = [&](const Vec3f& p, float radius) {
    const Eigen::Vector4f c = vp * p.homogeneous();
    if (c.w() <= 1e-6f) {
      x0 = y0 = -1e9f;
      x1 = y1 = 1e9f;
      return;
    }
    const float x = (c.x() / c.w() * 0.5f + 0.5f) * width_,
                y = (c.y() / c.w() * 0.5f + 0.5f) * height_;
    const float r = std::abs(radius * scale / c.w()) + 10.0f;
    x0 = std::min(x0, x - r);
    y0 = std::min(y0, y - r);
    x1 = std::max(x1, x + r);
    y1 = std::max(y1, y + r);
  };
  for (const SceneCapsule& c : s.capsules) {
    add(c.a, c.radius);
    add(c.b, c.radius);
  }
  for (const SceneTriangle& t : s.triangles) {
    for (const auto& p : t.v) add(p, 0.0f);
  }
  auto clampi = [](float v, int hi) { return static_cast<int>(std::clamp(v, 0.0f, float(hi))); };
  return {clampi(x0, width_), clampi(y0, height_), clampi(x1, width_), clampi(y1, height_)};
}

void Renderer::draw_frame(const Scene& s) {
  Gl& g = *gl_;
  const double aspect = static_cast<double>(width_) / height_;
  const Eigen::Matrix4f view = view_matrix(s.camera);
  const Eigen::Matrix4f proj = projection_matrix(s.camera.fov_deg, aspect, s.near, s.far);

  glBindFramebuffer(GL_FRAMEBUFFER, g.scene_fbo);
  glViewport(0, 0, width_, height_);
  glClearColor(0.8f, 0.86f, 0.92f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  draw_world(s, view, proj);

  // Anti-alias. MSAA resolves in a blit. The ground grid and the lines are anti-aliased in
  // their shaders and the sky has no edges, so FXAA runs only over the creature's part of the
  // image, read from a copy of that part: on llvmpipe a full-screen pass (or even a full-screen
  // copy) costs more than the whole scene.
  if (aa_ == AntiAliasing::kMsaa) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.scene_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.final_fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  } else if (aa_ == AntiAliasing::kFxaa) {
    const auto box = creature_box(s, proj * view, proj(1, 1));
    const int bw = box[2] - box[0], bh = box[3] - box[1];
    if (bw > 0 && bh > 0) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, g.scene_fbo);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, g.fxaa_source);
      glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, box[0], box[1], bw, bh);
      glBindFramebuffer(GL_FRAMEBUFFER, g.scene_fbo);
      glEnable(GL_SCISSOR_TEST);
      glScissor(box[0], box[1], bw, bh);
      glDisable(GL_DEPTH_TEST);
      glUseProgram(g.fxaa);
      glUniform1i(loc(g.fxaa, "image"), 0);
      glUniform2f(loc(g.fxaa, "texel"), 1.0f / width_, 1.0f / height_);
      glUniform2i(loc(g.fxaa, "origin"), box[0], box[1]);
      glUniform2i(loc(g.fxaa, "last"), bw - 1, bh - 1);
      glBindVertexArray(g.empty_vao);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glDisable(GL_SCISSOR_TEST);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, g.output_fbo);
  glDisable(GL_DEPTH_TEST);
  draw_texts(s);
}

void Renderer::render(const Scene& s, Image& out, bool bottom_up) {
  Gl& g = *gl_;
  draw_frame(s);
  // Read back; GL's row 0 is the bottom row.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  g.readback.resize(row * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.output_fbo);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, g.readback.data());
  gl::check("render");
  out.width = width_;
  out.height = height_;
  out.bottom_up = bottom_up;
  if (bottom_up) {
    out.rgba.swap(g.readback);  // no copy: the encoder reads rows backwards
    return;
  }
  out.rgba.resize(row * height_);
  for (int y = 0; y < height_; ++y) {
    std::memcpy(&out.rgba[y * row], &g.readback[(height_ - 1 - y) * row], row);
  }
}

}  // namespace flyer
