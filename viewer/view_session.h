// The view state the viewer's parts share: the loaded model, the scene as the panel and the
// script changed it, the orbit camera, time, the render thread and the newest frame. Every
// change is a new version; the render thread renders the newest version at the adaptive
// scale, and a full-resolution frame of the current version is what screenshots write.
#pragma once

#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "viewer/adaptive_scale.h"
#include "viewer/hud.h"
#include "viewer/model_watcher.h"
#include "viewer/orbit_camera.h"
#include "viewer/render_worker.h"
#include "viewer/time_animation.h"
#include "viewer/viewer.h"

namespace frep::viewer {

using Clock = std::chrono::steady_clock;

// Milliseconds from t to now.
inline double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

class ViewerSession {
 public:
  ViewerSession(const ViewerOptions& o, LoadedModel model, RendererFactory factory);

  // Camera moves (interactions: the next frames are at the adaptive scale).
  void orbit(float degX, float degY);
  void pan(float dx, float dy);
  void zoom(float factor);
  // F: the model's extent at the current parameters (render/auto_frame.h), searched off the
  // UI thread in the scene's box; when found, the rays' box shrinks to it and the camera
  // frames it.
  void frameBox();
  void resetCamera();  // R
  // A scene-file setting; throws std::invalid_argument on a bad key or value.
  void set(const std::string& key, const std::string& value);
  void setTime(double t);
  TimeAnimation& time() { return time_; }
  void applyReload(ReloadResult r);

  // Takes finished frames and asks the render thread for the next one when needed.
  void step();
  // The scene a frame at `scale` renders (the camera applied).
  Scene renderScene(double scale) const;
  Scene& view() { return view_; }
  void changed(bool interaction);

  void requestScreenshot(const std::string& path);  // written once a full frame is current
  bool screenshotPending() const { return !screenshotPath_.empty(); }
  void handleScreenshotRequest();
  void saveScene(const std::string& path);  // throws ImageError
  void startBench(int frames);
  bool benchDone();  // prints the timing line when done

  // The compare view: 0 off, 1 this backend and the other side by side, 2 the diff map.
  void setCompareMode(int mode);
  int compareMode() const { return compareMode_; }
  bool canCompare() const { return compareWorker_ != nullptr; }
  const std::string& compareReport() const { return compareReport_; }
  // The compare view (when on) shows the current version: its screenshot may be taken.
  bool compareCurrent() const;

  bool needUpload();
  const Frame& frame() const { return frame_; }
  const HudState& hud() const { return hud_; }
  AdaptiveScale& scale() { return scale_; }
  const LoadedModel& model() const { return model_; }
  const hfc::Program& program() const { return model_.program; }
  bool currentFullFrame() const;
  long version() const { return version_; }

 private:
  void screenshot(const std::string& path);
  void stepCompare();
  void stepReframe();

  ViewerOptions options_;
  LoadedModel model_;
  Scene view_;
  OrbitCamera camera_, home_;
  std::vector<double> framedParams_;
  TimeAnimation time_;
  RenderWorker worker_;
  std::unique_ptr<RenderWorker> compareWorker_;
  struct CompareDone {  // a comparison made off the UI thread
    long version = 0;
    int mode = 0;
    std::string report;
    bool pass = false;
    Frame shown;  // side by side or the diff map
  };
  std::future<CompareDone> comparing_;
  std::future<Framing> reframe_;
  std::vector<double> reframeParams_;
  Vec3 searchMin_{-10}, searchMax_{10};  // the box the extent is searched in
  int compareMode_ = 0;
  long compareVersion_ = 0, compareShown_ = 0;
  std::string compareReport_;
  AdaptiveScale scale_;
  HudState hud_;
  std::vector<std::string> sceneExtras_, setExtras_;
  long version_ = 1;
  Clock::time_point lastInput_{}, started_ = Clock::now();
  bool shown_ = false, needUpload_ = false, forceFull_ = false, benchPending_ = false;
  long shownVersion_ = 0;
  double shownScale_ = 0;
  Frame frame_, full_;
  std::vector<double> benchTimes_;
  std::string benchDevice_, screenshotPath_, screenshotError_;
};

}  // namespace frep::viewer
