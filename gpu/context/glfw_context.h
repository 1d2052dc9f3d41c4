// A GLFW window with a GL 4.5 core context: for an interactive viewer and the windowed
// smoke test (run under xvfb-run where there is no display: GLFW 3.3 has no headless mode).
#pragma once

#include <memory>
#include <string>

#include "gpu/context.h"

struct GLFWwindow;

namespace frep::gpu {

class GlfwContext : public Context {
 public:
  // Throws ContextError (no display, no GL 4.5 core).
  GlfwContext(int width, int height, const std::string& title, bool visible);
  ~GlfwContext() override;
  GLFWwindow* window() const { return window_; }
  void swapBuffers();
  bool shouldClose() const;

 protected:
  void bind() override;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace frep::gpu
