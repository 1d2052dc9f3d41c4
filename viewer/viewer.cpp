// The viewer's loop: input, reloads and the script change the view state (each change a new
// version); the render thread renders the newest version at the adaptive scale; the window
// draws the newest frame with the panel and the HUD over it.
#include "viewer/viewer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "viewer/panel.h"
#include "viewer/script_runner.h"
#include "viewer/view_session.h"
#include "viewer/window.h"

namespace frep::viewer {

int runViewer(const ViewerOptions& o, LoadedModel model, ModelLoader loader,
              RendererFactory factory) {
  std::optional<Script> script;
  if (!o.scriptPath.empty()) {
    try {
      script = loadScript(o.scriptPath);
    } catch (const ScriptError& e) {
      std::cerr << "frep view: " << e.what() << "\n";
      return 2;
    }
  }
  std::unique_ptr<Window> window;
  try {
    // The image's size, enlarged by a whole factor to about 512 pixels or more on its long
    // side (a small image is shown with big pixels, never distorted).
    const int longSide = std::max(model.scene.width, model.scene.height);
    const int k = std::max(1, (512 + longSide - 1) / std::max(longSide, 1));
    window = std::make_unique<Window>(model.scene.width * k, model.scene.height * k,
                                      "frep view: " + model.modelPath);
  } catch (const std::exception& e) {
    std::cerr << "frep view: cannot open a window: " << e.what()
              << "\nfrep view: it needs a display (DISPLAY or WAYLAND_DISPLAY); without one, "
                 "run it under xvfb-run or use frep render\n";
    return 1;
  }
  std::vector<std::string> watched{model.modelPath};
  if (!model.scenePath.empty()) watched.push_back(model.scenePath);
  ModelWatcher watcher(std::move(loader), watched, model.scenePath);
  ViewerSession session(o, std::move(model), std::move(factory));
  std::unique_ptr<Panel> panel;
  if (o.panel) panel = std::make_unique<Panel>(window->context());
  ScriptRunner runner(script ? &*script : nullptr);
  int exitCode = 0;
  auto last = Clock::now();
  long frameNo = 0, drawnVersion = -1;
  int settle = 3;  // window frames still to draw after the last change
  auto lastDraw = Clock::now();
  for (;;) {
    const auto start = Clock::now();
    const double dt = std::chrono::duration<double>(start - last).count();
    last = start;
    InputEvents ev = window->poll(!panel || !panel->wantsMouse(), !panel || !panel->wantsKeys());
    if (window->shouldClose()) break;
    if (ev.orbitX || ev.orbitY) session.orbit(ev.orbitX, ev.orbitY);
    if (ev.panX || ev.panY) session.pan(ev.panX, ev.panY);
    if (ev.zoom != 1) session.zoom(ev.zoom);
    if (ev.frame) session.frameBox();
    if (ev.reset) session.resetCamera();
    if (ev.playPause) session.time().playing = !session.time().playing;
    if (ev.screenshot) session.requestScreenshot("frep_view_" + std::to_string(frameNo));
    if (session.time().advance(dt)) session.setTime(session.time().value);
    watcher.poll();
    if (std::optional<ReloadResult> r = watcher.take()) session.applyReload(std::move(*r));
    ScriptRunner::Status st = runner.step(session, watcher);
    if (st == ScriptRunner::Status::Quit) break;
    if (st == ScriptRunner::Status::Failed) {
      exitCode = 1;
      break;
    }
    session.handleScreenshotRequest();
    session.step();
    // The window is drawn only when something on it may have changed (a new frame, input, a
    // change of the view, a few frames after that for the panel to settle, and twice a second
    // anyway): a resting window costs the renderer's cores nothing, which matters where GL is
    // a software rasteriser sharing them.
    const bool upload = session.needUpload();
    if (upload) window->show(session.frame());
    if (upload || ev.activity || ev.any() || session.version() != drawnVersion ||
        session.time().playing)
      settle = 3;
    if (settle > 0 || msSince(lastDraw) > 500) {
      window->draw();
      if (panel) panel->draw(session);
      window->swap();
      drawnVersion = session.version();
      lastDraw = Clock::now();
      --settle;
    }
    ++frameNo;
    // About 60 frames a second at most: the UI loop never spins a core for nothing.
    const double spent = msSince(start);
    if (spent < 16)
      std::this_thread::sleep_for(
          std::chrono::microseconds(static_cast<long>(1000 * (16 - spent))));
  }
  return exitCode;
}

}  // namespace frep::viewer
