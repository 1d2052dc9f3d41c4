// Window input and the frame texture's draw (a full-window triangle).
#include "viewer/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gpu/gl.h"

namespace frep::viewer {

namespace {

float gScroll = 0;       // wheel notches since the last poll (GLFW reports them by callback)
bool gActivity = false;  // an input or window event since the last poll
void onScroll(GLFWwindow*, double, double dy) {
  gScroll += static_cast<float>(dy);
  gActivity = true;
}
// Installed before the panel's own callbacks, which call them in turn.
void onKey(GLFWwindow*, int, int, int, int) { gActivity = true; }
void onChar(GLFWwindow*, unsigned) { gActivity = true; }
void onButton(GLFWwindow*, int, int, int) { gActivity = true; }
void onCursor(GLFWwindow*, double, double) { gActivity = true; }
void onWindow(GLFWwindow*) { gActivity = true; }
void onSize(GLFWwindow*, int, int) { gActivity = true; }

const char* kVertex = R"(#version 450 core
out vec2 uv;
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  uv = vec2(p.x, 1.0 - p.y);
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})";

// The PNG writer's mapping: linear colour clamped to [0, 1].
const char* kFragment = R"(#version 450 core
in vec2 uv;
out vec4 color;
uniform sampler2D frame;
void main() { color = vec4(clamp(texture(frame, uv).rgb, 0.0, 1.0), 1.0); })";

unsigned compile(unsigned type, const char* src) {
  unsigned s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  int ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) throw std::runtime_error("viewer: the display shader does not compile");
  return s;
}

}  // namespace

Window::Window(int width, int height, const std::string& title)
    : context_(std::make_unique<gpu::GlfwContext>(width, height, title, true)) {
  context_->makeCurrent();
  glfwSwapInterval(0);
  GLFWwindow* w = context_->window();
  glfwSetScrollCallback(w, onScroll);
  glfwSetKeyCallback(w, onKey);
  glfwSetCharCallback(w, onChar);
  glfwSetMouseButtonCallback(w, onButton);
  glfwSetCursorPosCallback(w, onCursor);
  glfwSetWindowRefreshCallback(w, onWindow);
  glfwSetFramebufferSizeCallback(w, onSize);
  unsigned vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  glCreateVertexArrays(1, &vao_);
  glfwGetCursorPos(context_->window(), &lastX_, &lastY_);
}

Window::~Window() {
  context_->makeCurrent();
  if (texture_) glDeleteTextures(1, &texture_);
  glDeleteProgram(program_);
  glDeleteVertexArrays(1, &vao_);
}

InputEvents Window::poll(bool mouseFree, bool keysFree) {
  glfwPollEvents();
  GLFWwindow* w = context_->window();
  InputEvents e;
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  const float dx = static_cast<float>(x - lastX_), dy = static_cast<float>(y - lastY_);
  lastX_ = x, lastY_ = y;
  int ww, wh;
  glfwGetWindowSize(w, &ww, &wh);
  const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                     glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  if (mouseFree && (dx || dy)) {
    if (right || (left && shift)) {
      e.panX = dx / std::max(wh, 1), e.panY = dy / std::max(wh, 1);
    } else if (left) {
      e.orbitX = 0.4f * dx, e.orbitY = 0.4f * dy;
    }
  }
  if (mouseFree && gScroll != 0) e.zoom = std::pow(1.1f, gScroll);
  gScroll = 0;
  e.activity = gActivity;
  gActivity = false;
  const int keys[4] = {GLFW_KEY_F, GLFW_KEY_R, GLFW_KEY_P, GLFW_KEY_SPACE};
  bool* hit[4] = {&e.frame, &e.reset, &e.screenshot, &e.playPause};
  for (int i = 0; i < 4; ++i) {
    const bool down = glfwGetKey(w, keys[i]) == GLFW_PRESS;
    if (keysFree && down && !keyDown_[i]) *hit[i] = true;
    keyDown_[i] = down;
  }
  return e;
}

void Window::show(const Frame& f) {
  context_->makeCurrent();
  if (!texture_ || texW_ != f.width || texH_ != f.height) {
    if (texture_) glDeleteTextures(1, &texture_);
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_RGBA32F, f.width, f.height);
    glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    texW_ = f.width, texH_ = f.height;
  }
  glTextureSubImage2D(texture_, 0, 0, 0, f.width, f.height, GL_RGBA, GL_FLOAT, f.color.data());
}

void Window::draw() {
  context_->makeCurrent();
  int w, h;
  glfwGetFramebufferSize(context_->window(), &w, &h);
  glViewport(0, 0, w, h);
  glClearColor(0.05f, 0.05f, 0.06f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!texture_) return;
  // The texture's shape kept (the compare view is twice as wide), centred in the window.
  const double texAspect = static_cast<double>(texW_) / texH_;
  int vw = w, vh = h;
  if (texAspect > static_cast<double>(w) / std::max(h, 1))
    vh = static_cast<int>(w / texAspect + 0.5);
  else
    vw = static_cast<int>(h * texAspect + 0.5);
  glViewport((w - vw) / 2, (h - vh) / 2, vw, vh);
  glUseProgram(program_);
  glBindTextureUnit(0, texture_);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Window::swap() { context_->swapBuffers(); }
bool Window::shouldClose() const { return context_->shouldClose(); }
void Window::size(int& w, int& h) const { glfwGetWindowSize(context_->window(), &w, &h); }

}  // namespace frep::viewer
