// GLFW window context. glfwInit is reference-counted here so several windows may coexist.
#include "gpu/context/glfw_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace frep::gpu {

namespace {
int gWindows = 0;
std::string gLastError;
void onError(int code, const char* text) { gLastError = text ? text : std::to_string(code); }
}  // namespace

GlfwContext::GlfwContext(int width, int height, const std::string& title, bool visible)
    : Context("glfw", reinterpret_cast<ProcAddress>(&glfwGetProcAddress)) {
  glfwSetErrorCallback(onError);
  if (gWindows == 0 && !glfwInit()) throw ContextError("glfw: glfwInit failed: " + gLastError);
  ++gWindows;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    if (--gWindows == 0) glfwTerminate();
    throw ContextError("glfw: cannot open a GL 4.5 core window: " + gLastError);
  }
  detail_ = "GLFW window";
  try {
    initGl();
  } catch (...) {
    glfwDestroyWindow(window_);
    if (--gWindows == 0) glfwTerminate();
    throw;
  }
}

GlfwContext::~GlfwContext() {
  if (window_) glfwDestroyWindow(window_);
  if (--gWindows == 0) glfwTerminate();
}

void GlfwContext::bind() {
  if (glfwGetCurrentContext() != window_) glfwMakeContextCurrent(window_);
}

void GlfwContext::swapBuffers() { glfwSwapBuffers(window_); }

bool GlfwContext::shouldClose() const { return glfwWindowShouldClose(window_); }

std::unique_ptr<Context> createGlfwContextHidden() {
  return std::make_unique<GlfwContext>(64, 64, "frep", false);
}

}  // namespace frep::gpu
