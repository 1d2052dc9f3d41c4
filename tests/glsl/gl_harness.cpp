// Headless GL 4.5 harness for the GLSL tests (see gl_harness.h).
#define GL_GLEXT_PROTOTYPES 1
#define EGL_EGLEXT_PROTOTYPES 1
#include "tests/glsl/gl_harness.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>

namespace glsltest {

namespace {

constexpr int kRows = 4;  // value+attrs, gradient, interval over the box, interval at p

const char* kVertex = R"(#version 450 core
void main() {
  vec2 v = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(v, 0.0, 1.0);
}
)";

const char* kFragHead = "#version 450 core\n";

const char* kFragTail = R"(
uniform vec3 u_pts[64];
uniform float u_h;
out vec4 o_color;
void main() {
  int i = int(gl_FragCoord.x);
  int row = int(gl_FragCoord.y);
  vec3 p = u_pts[i];
  hf_loop_cap_hit = false;
  if (row == 0) {
    float s[HF_S_DIM];
    hf_attrs(p, s);
    o_color = vec4(hf_value(p), 0.0, 0.0, 0.0);
    for (int k = 0; k < min(3, HF_S_DIM); ++k) o_color[k + 1] = s[k];
  } else if (row == 1) {
    o_color = hf_gradient(p);
  } else if (row == 2) {
    vec2 r = hf_interval(p - vec3(u_h), p + vec3(u_h));
    o_color = vec4(r, hf_loop_cap_hit ? 1.0 : 0.0, 0.0);
  } else {
    o_color = vec4(hf_interval(p, p), 0.0, 0.0);
  }
}
)";

std::string infoLog(GLuint obj, bool program) {
  GLint n = 0;
  if (program)
    glGetProgramiv(obj, GL_INFO_LOG_LENGTH, &n);
  else
    glGetShaderiv(obj, GL_INFO_LOG_LENGTH, &n);
  std::string s(n > 0 ? n : 0, '\0');
  if (n > 0) {
    if (program)
      glGetProgramInfoLog(obj, n, nullptr, s.data());
    else
      glGetShaderInfoLog(obj, n, nullptr, s.data());
  }
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

GLuint compile(GLenum type, const std::string& src, std::string* log) {
  GLuint sh = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    if (log) *log = infoLog(sh, false);
    glDeleteShader(sh);
    return 0;
  }
  return sh;
}

EGLDisplay openDisplay() {
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) return EGL_NO_DISPLAY;
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  // the EGL device platform (NVIDIA)
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!queryDevices) return EGL_NO_DISPLAY;
  EGLDeviceEXT devs[8];
  EGLint n = 0;
  if (!queryDevices(8, devs, &n) || n < 1) return EGL_NO_DISPLAY;
  d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devs[0], nullptr);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  return EGL_NO_DISPLAY;
}

}  // namespace

std::string evalShaderSource(const hfc::GlslModel& m) {
  return std::string(kFragHead) + m.code + kFragTail;
}
int evalShaderFirstLine() { return 2; }

GlHarness::GlHarness() {
  EGLDisplay d = openDisplay();
  if (d == EGL_NO_DISPLAY) {
    error_ = "no EGL display (surfaceless or device)";
    return;
  }
  display_ = d;
  const EGLint cfgAttrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                             EGL_NONE};
  EGLConfig cfg;
  EGLint n = 0;
  if (!eglBindAPI(EGL_OPENGL_API) || !eglChooseConfig(d, cfgAttrs, &cfg, 1, &n) || n < 1) {
    error_ = "no EGL config for OpenGL";
    return;
  }
  const EGLint ctxAttrs[] = {EGL_CONTEXT_MAJOR_VERSION,
                             4,
                             EGL_CONTEXT_MINOR_VERSION,
                             5,
                             EGL_CONTEXT_OPENGL_PROFILE_MASK,
                             EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                             EGL_NONE};
  EGLContext c = eglCreateContext(d, cfg, EGL_NO_CONTEXT, ctxAttrs);
  if (c == EGL_NO_CONTEXT || !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
    error_ = "cannot create or bind a GL 4.5 core context";
    return;
  }
  context_ = c;
  ok_ = glGetString(GL_VERSION) != nullptr;
  if (!ok_) error_ = "glGetString(GL_VERSION) is null";
}

GlHarness::~GlHarness() {
  if (context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  if (display_) eglTerminate(display_);
}

std::string GlHarness::renderer() const {
  const GLubyte* r = ok_ ? glGetString(GL_RENDERER) : nullptr;
  return r ? reinterpret_cast<const char*>(r) : "none";
}

unsigned GlHarness::compileFragment(const std::string& source, std::string* log) {
  return compile(GL_FRAGMENT_SHADER, source, log);
}

bool GlHarness::evaluate(const hfc::GlslModel& m, const std::vector<std::array<float, 3>>& pts,
                         const std::vector<float>& params, float h, std::vector<PointOut>* out,
                         std::string* log) {
  const int n = static_cast<int>(pts.size());
  if (n < 1 || n > kMaxPoints) return false;
  GLuint vs = compile(GL_VERTEX_SHADER, kVertex, log);
  GLuint fs = compile(GL_FRAGMENT_SHADER, evalShaderSource(m), log);
  if (!vs || !fs) return false;
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &linked);
  if (!linked) {
    if (log) *log = infoLog(prog, true);
    glDeleteProgram(prog);
    return false;
  }
  GLuint tex, fbo, vao;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, n, kRows);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glViewport(0, 0, n, kRows);
  glUseProgram(prog);
  std::vector<float> flat(3 * kMaxPoints, 0.0f);
  for (int i = 0; i < n; ++i) std::memcpy(&flat[3 * i], pts[i].data(), 3 * sizeof(float));
  glUniform3fv(glGetUniformLocation(prog, "u_pts"), kMaxPoints, flat.data());
  glUniform1f(glGetUniformLocation(prog, "u_h"), h);
  GLint la = glGetUniformLocation(prog, "hf_a");
  if (la >= 0 && !params.empty())
    glUniform1fv(la, static_cast<GLsizei>(params.size()), params.data());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<float> px(4 * n * kRows);
  glReadPixels(0, 0, n, kRows, GL_RGBA, GL_FLOAT, px.data());
  out->assign(n, {});
  for (int i = 0; i < n; ++i) {
    PointOut& o = (*out)[i];
    const float* r0 = &px[4 * i];
    const float* r1 = &px[4 * (n + i)];
    const float* r2 = &px[4 * (2 * n + i)];
    const float* r3 = &px[4 * (3 * n + i)];
    o.lo0 = r3[0];
    o.hi0 = r3[1];
    o.value = r0[0];
    o.attrs = {r0[1], r0[2], r0[3]};
    o.gradient = {r1[0], r1[1], r1[2], r1[3]};
    o.lo = r2[0];
    o.hi = r2[1];
    o.capHit = r2[2] > 0.5f;
  }
  glDeleteVertexArrays(1, &vao);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &tex);
  glDeleteProgram(prog);
  return glGetError() == GL_NO_ERROR;
}

}  // namespace glsltest
