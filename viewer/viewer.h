// `frep view`: the interactive viewer's loop. The window shows the newest frame of the render
// thread; mouse, keys, the panel and a script change the view; the model and scene files are
// watched and recompiled off the UI thread. docs/viewer.md describes it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "viewer/model_watcher.h"
#include "viewer/render_worker.h"

namespace frep::viewer {

struct ViewerOptions {
  std::string scriptPath;     // "" for an interactive session
  double targetMs = 33;       // the adaptive scale's frame-time target
  std::string backend;        // "gpu" or "cpu"
  std::string backendWhy;     // why that backend (auto), shown in the HUD
  bool panel = true;          // the ImGui panel
  std::string sceneFileText;  // the scene file as read (for saved views)
  // The compare view: the other backend's renderer, and the comparison of `frep compare`
  // (fills `diff` with its colour map, returns its report; `pass` its verdict). Without a
  // factory there is no compare view.
  RendererFactory compareFactory;
  std::string compareBackend;
  std::function<std::string(const Frame& a, const Frame& b, Frame& diff, bool& pass)> compare;
};

// Runs the viewer on a loaded model. Returns the exit code: 0 done; 1 no window (no display)
// or a failure; 2 a bad script (reported as file:line before the window opens).
int runViewer(const ViewerOptions& options, LoadedModel model, ModelLoader loader,
              RendererFactory factory);

}  // namespace frep::viewer
