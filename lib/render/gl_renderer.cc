#include "render/gl_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace towr {

namespace {

// Lighting (hemisphere ambient + Lambert + Blinn-Phong highlight, two-sided) and fog are
// computed per vertex (the shapes are finely tessellated); only the grid lines are per pixel.
// llvmpipe's cost grows with every interpolated value: per-pixel lighting doubled the drawing
// time for no visible gain.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform vec3 u_light_dir;
uniform vec2 u_fog;
uniform float u_specular;
out vec2 v_xy;
out float v_light;
out float v_spec;
out float v_fog;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_xy = w.xy;
  vec3 n = normalize(u_normal_matrix * a_normal);
  vec3 to_eye = u_eye - w.xyz;
  float dist = length(to_eye);
  vec3 v = to_eye / max(dist, 1e-6);
  if (dot(n, v) < 0.0) n = -n;
  v_light = 0.35 + 0.10 * n.z + 0.62 * max(dot(n, u_light_dir), 0.0);
  float s = max(dot(n, normalize(u_light_dir + v)), 0.0);
  s *= s; s *= s; s *= s; s *= s; s *= s;  // s^32
  v_spec = u_specular * s;
  v_fog = 0.8 * clamp((dist - u_fog.x) / max(u_fog.y - u_fog.x, 1e-3), 0.0, 1.0);
  gl_Position = u_view_proj * w;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec2 v_xy;
in float v_light;
in float v_spec;
in float v_fog;
uniform vec3 u_color;
uniform vec3 u_background;
uniform int u_grid;
out vec4 frag_color;

void main() {
  vec3 base = u_color;
  if (u_grid == 1) {
    // Grid lines every 0.1 m (faint) and 1 m, anti-aliased over about one pixel, fading out
    // where lines would be closer than a few pixels (steep walls, far away).
    vec2 c = v_xy * 10.0;
    vec2 d = max(fwidth(c), vec2(1e-6));
    vec2 g_minor = abs(fract(c - 0.5) - 0.5) / d;
    vec2 g_major = abs(fract(0.1 * c - 0.5) - 0.5) / (0.1 * d);
    float fade = clamp(1.5 - 6.0 * max(d.x, d.y), 0.0, 1.0);
    float minor = (1.0 - clamp(min(g_minor.x, g_minor.y) / 0.9, 0.0, 1.0)) * fade;
    float major = (1.0 - clamp(min(g_major.x, g_major.y) / 1.4, 0.0, 1.0)) *
                  clamp(1.5 - 0.6 * max(d.x, d.y), 0.0, 1.0);
    base = mix(base, base * 0.8, minor);
    base = mix(base, vec3(0.30, 0.32, 0.36), 0.85 * major);
  }
  vec3 color = mix(base * v_light + vec3(v_spec), u_background, v_fog);
  frag_color = vec4(clamp(color, 0.0, 1.0), 1.0);
}
)";

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
};

GLuint Compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

}  // namespace

struct FrameRenderer::Impl {
  int width = 0, height = 0, samples = 0;
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's colour buffer (RGBA, rows bottom-up)
  GLuint program = 0;
  GLuint fbo = 0, color_rb = 0, depth_rb = 0;
  std::vector<GpuMesh> meshes;
  GLint u_model = -1, u_normal_matrix = -1, u_view_proj = -1, u_color = -1, u_eye = -1,
        u_light_dir = -1, u_background = -1, u_specular = -1, u_grid = -1, u_fog = -1;

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
    }
  }
};

FrameRenderer::FrameRenderer(int width, int height, int msaa_samples) : impl_(new Impl) {
  Impl& m = *impl_;
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    throw std::runtime_error("renderer: bad image size " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  m.width = width;
  m.height = height;
  const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 0,           OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE,      OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,  OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (m.ctx == nullptr) {
    throw std::runtime_error(
        "renderer: OSMesa could not create an OpenGL 3.3 core context (libosmesa6)");
  }
  m.buffer.assign(static_cast<size_t>(width) * height * 4, 0);
  m.MakeCurrent();

  const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
  m.program = glCreateProgram();
  glAttachShader(m.program, vs);
  glAttachShader(m.program, fs);
  glLinkProgram(m.program);
  GLint ok = 0;
  glGetProgramiv(m.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(m.program, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: shaders do not link: ") + log);
  }
  glDeleteShader(vs);
  glDeleteShader(fs);
  m.u_model = glGetUniformLocation(m.program, "u_model");
  m.u_normal_matrix = glGetUniformLocation(m.program, "u_normal_matrix");
  m.u_view_proj = glGetUniformLocation(m.program, "u_view_proj");
  m.u_color = glGetUniformLocation(m.program, "u_color");
  m.u_eye = glGetUniformLocation(m.program, "u_eye");
  m.u_light_dir = glGetUniformLocation(m.program, "u_light_dir");
  m.u_background = glGetUniformLocation(m.program, "u_background");
  m.u_specular = glGetUniformLocation(m.program, "u_specular");
  m.u_grid = glGetUniformLocation(m.program, "u_grid");
  m.u_fog = glGetUniformLocation(m.program, "u_fog");

  // Multisampled off-screen framebuffer, resolved into OSMesa's buffer after each frame.
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  m.samples = std::min(msaa_samples, static_cast<int>(max_samples));
  if (m.samples > 1) {
    glGenFramebuffers(1, &m.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    glGenRenderbuffers(1, &m.color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, m.color_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, m.samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.color_rb);
    glGenRenderbuffers(1, &m.depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, m.depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, m.samples, GL_DEPTH_COMPONENT24, width,
                                     height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      m.samples = 0;  // fall back to the plain buffer
    }
  } else {
    m.samples = 0;
  }
}

FrameRenderer::~FrameRenderer() {
  if (impl_->ctx) {
    if (OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                          impl_->height)) {
      for (const GpuMesh& g : impl_->meshes) {
        glDeleteBuffers(1, &g.vbo);
        glDeleteBuffers(1, &g.ibo);
        glDeleteVertexArrays(1, &g.vao);
      }
      if (impl_->fbo) glDeleteFramebuffers(1, &impl_->fbo);
      if (impl_->color_rb) glDeleteRenderbuffers(1, &impl_->color_rb);
      if (impl_->depth_rb) glDeleteRenderbuffers(1, &impl_->depth_rb);
      if (impl_->program) glDeleteProgram(impl_->program);
    }
    OSMesaDestroyContext(impl_->ctx);
  }
}

int FrameRenderer::width() const { return impl_->width; }
int FrameRenderer::height() const { return impl_->height; }

std::string FrameRenderer::Description() const {
  impl_->MakeCurrent();
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?") +
         (impl_->samples > 1 ? ", " + std::to_string(impl_->samples) + "x MSAA" : "");
}

int FrameRenderer::AddMesh(const TriMesh& mesh) {
  Impl& m = *impl_;
  m.MakeCurrent();
  GpuMesh g;
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) interleaved.push_back(mesh.positions[i][k]);
    for (int k = 0; k < 3; ++k) interleaved.push_back(mesh.normals[i][k]);
  }
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, interleaved.size() * sizeof(float), interleaved.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(uint32_t),
               mesh.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  g.count = static_cast<GLsizei>(mesh.indices.size());
  m.meshes.push_back(g);
  return static_cast<int>(m.meshes.size()) - 1;
}

void FrameRenderer::Render(const DrawList& list, Image* out) {
  Impl& m = *impl_;
  m.MakeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, m.samples > 1 ? m.fbo : 0);
  glViewport(0, 0, m.width, m.height);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glClearColor(list.background.x(), list.background.y(), list.background.z(), 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(m.program);
  const Eigen::Matrix4f vp =
      list.camera.ViewProjection(static_cast<float>(m.width) / static_cast<float>(m.height));
  glUniformMatrix4fv(m.u_view_proj, 1, GL_FALSE, vp.data());
  glUniform3fv(m.u_eye, 1, list.camera.eye.data());
  glUniform3fv(m.u_light_dir, 1, list.light_dir.data());
  glUniform3fv(m.u_background, 1, list.background.data());
  glUniform2f(m.u_fog, list.fog_start, list.fog_end);
  for (const DrawItem& item : list.items) {
    if (item.mesh < 0 || item.mesh >= static_cast<int>(m.meshes.size())) {
      throw std::out_of_range("renderer: draw item with an unknown mesh handle");
    }
    const GpuMesh& g = m.meshes[item.mesh];
    const Eigen::Matrix4f model = item.model.matrix();
    const Eigen::Matrix3f normal = item.model.linear().inverse().transpose();
    glUniformMatrix4fv(m.u_model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(m.u_normal_matrix, 1, GL_FALSE, normal.data());
    glUniform3fv(m.u_color, 1, item.color.data());
    glUniform1f(m.u_specular, item.specular);
    glUniform1i(m.u_grid, item.grid ? 1 : 0);
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  if (m.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  if (out->width != m.width || out->height != m.height) *out = Image(m.width, m.height);
  // OSMesa's buffer has rows bottom-up (OSMESA_Y_UP); images are top-down.
  for (int y = 0; y < m.height; ++y) {
    const unsigned char* src = &m.buffer[static_cast<size_t>(m.height - 1 - y) * m.width * 4];
    uint8_t* dst = out->Pixel(0, y);
    for (int x = 0; x < m.width; ++x) {
      dst[3 * x + 0] = src[4 * x + 0];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

}  // namespace towr
