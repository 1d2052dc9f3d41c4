// The viewer's window: a GLFW window with a GL 4.5 core context (gpu/context/glfw_context.h),
// its mouse and keyboard read as camera moves, and the latest frame drawn as a texture that
// fills it (a reduced-scale frame is stretched).
#pragma once

#include <memory>
#include <string>

#include "gpu/context/glfw_context.h"
#include "render/frame.h"

namespace frep::viewer {

// What the mouse and keys did since the last poll.
struct InputEvents {
  float orbitX = 0, orbitY = 0;  // degrees
  float panX = 0, panY = 0;      // view heights
  float zoom = 1;                // distance divisor
  bool frame = false, reset = false, screenshot = false, playPause = false;
  // Anything the window or the panel may have to redraw for: a mouse move or button, a key,
  // a character, the wheel, a resize or an expose.
  bool activity = false;
  bool any() const { return orbitX || orbitY || panX || panY || zoom != 1; }
};

class Window {
 public:
  // Throws gpu::ContextError when no window can be opened (no display).
  Window(int width, int height, const std::string& title);
  ~Window();

  gpu::GlfwContext& context() { return *context_; }
  // Reads the input; `mouseFree`/`keysFree` are false while the panel takes them.
  InputEvents poll(bool mouseFree, bool keysFree);
  void show(const Frame& frame);  // uploads the frame's colour as the texture
  void draw();                    // draws the texture over the window
  void swap();
  bool shouldClose() const;
  void size(int& w, int& h) const;

 private:
  std::unique_ptr<gpu::GlfwContext> context_;
  unsigned texture_ = 0, program_ = 0, vao_ = 0;
  int texW_ = 0, texH_ = 0;
  double lastX_ = 0, lastY_ = 0;
  bool keyDown_[4] = {false, false, false, false};
};

}  // namespace frep::viewer
