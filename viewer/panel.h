// The viewer's panel (Dear ImGui): the method and its knobs, normals, secondary rays,
// material, light and background, a slider per model parameter (ranges from `param.range`,
// else -10..10), time (which a[k], range, speed, loop, play), save buttons and the HUD.
#pragma once

#include "gpu/context/glfw_context.h"
#include "viewer/view_session.h"

namespace frep::viewer {

class Panel {
 public:
  explicit Panel(gpu::GlfwContext& window);
  ~Panel();
  Panel(const Panel&) = delete;
  Panel& operator=(const Panel&) = delete;

  // Builds and draws the panel over the current frame; edits go to the session.
  void draw(ViewerSession& session);
  bool wantsMouse() const;
  bool wantsKeys() const;

 private:
  int saves_ = 0;
};

}  // namespace frep::viewer
