// The view state between the input, the script, the reloads and the render thread.
#include "viewer/view_session.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "render/scene_file.h"
#include "viewer/side_by_side.h"
#include "viewer/snapshot.h"

namespace frep::viewer {

namespace {

// Every parameter the model reads gets a value (0 where the scene gives none, as in a render),
// so that a slider's first move is a change of a value, not of the list's length.
void padParams(Scene& s, const hfc::Program& p) {
  if (static_cast<int>(s.params.size()) < std::max(p.aDim, 1)) s.params.resize(std::max(p.aDim, 1));
}

}  // namespace

ViewerSession::ViewerSession(const ViewerOptions& o, LoadedModel model, RendererFactory factory)
    : options_(o),
      model_(std::move(model)),
      worker_(std::move(factory), o.backend == "gpu"),
      scale_(o.targetMs) {
  view_ = model_.scene;
  padParams(view_, model_.program);
  camera_ = home_ = OrbitCamera(view_);
  framedParams_ = view_.params;
  searchMin_ = model_.framed ? model_.framing.searchedMin : view_.boxMin;
  searchMax_ = model_.framed ? model_.framing.searchedMax : view_.boxMax;
  hud_.backend = o.backend;
  if (!model_.scenePath.empty()) sceneExtras_ = unwrittenLines(o.sceneFileText);
  worker_.setProgram(model_.program, model_.modelPath);
  if (o.compareFactory) {
    compareWorker_ = std::make_unique<RenderWorker>(o.compareFactory, o.compareBackend == "gpu");
    compareWorker_->setProgram(model_.program, model_.modelPath);
  }
  for (const ParamRange& r : view_.paramRanges)
    if (r.index == time_.param) time_.lo = r.lo, time_.hi = r.hi;
  time_.value = view_.params[0];
}

Scene ViewerSession::renderScene(double scale) const {
  Scene s = view_;
  camera_.apply(s);
  // A framed box holds the surface at the parameters it was framed with; at others the
  // object may leave it, so the searched box is used.
  if (model_.framed && model_.framing.found && s.params != framedParams_)
    s.boxMin = model_.framing.searchedMin, s.boxMax = model_.framing.searchedMax;
  if (scale < 1) {
    s.width = std::max(1, static_cast<int>(s.width * scale + 0.5));
    s.height = std::max(1, static_cast<int>(s.height * scale + 0.5));
  }
  return s;
}

void ViewerSession::changed(bool interaction) {
  ++version_;
  if (interaction) lastInput_ = Clock::now();
}

void ViewerSession::orbit(float x, float y) { camera_.orbit(x, y), changed(true); }
void ViewerSession::pan(float x, float y) { camera_.pan(x, y), changed(true); }
void ViewerSession::zoom(float f) { camera_.zoom(f), changed(true); }
void ViewerSession::frameBox() {
  if (reframe_.valid()) return;  // one search at a time
  reframeParams_ = view_.params;
  reframe_ = std::async(std::launch::async,
                        [program = model_.program, params = view_.params, lo = searchMin_,
                         hi = searchMax_] { return findFraming(program, params, lo, hi); });
}

void ViewerSession::stepReframe() {
  if (!reframe_.valid() || reframe_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  Framing f = reframe_.get();
  std::cerr << "view: " << describeFraming(f) << "\n";
  model_.framed = true;
  model_.framing = f;
  framedParams_ = reframeParams_;
  view_.boxMin = f.boxMin, view_.boxMax = f.boxMax;
  camera_.frame(f.boxMin, f.boxMax);
  changed(true);
}
void ViewerSession::resetCamera() { camera_ = home_, changed(true); }

void ViewerSession::set(const std::string& key, const std::string& value) {
  std::string dir = model_.scenePath.empty()
                        ? ""
                        : std::filesystem::path(model_.scenePath).parent_path().string();
  camera_.apply(view_);
  const Scene before = view_;
  try {
    applySceneSetting(view_, key, value, dir);
    checkScene(view_);
  } catch (...) {
    view_ = before;  // a refused setting changes nothing
    throw;
  }
  camera_ = OrbitCamera(view_);
  if (key.rfind("box.", 0) == 0) {  // an explicit box: searched as given, no framed box
    searchMin_ = view_.boxMin, searchMax_ = view_.boxMax;
    model_.framed = false;
  }
  if (!writtenKey(key)) setExtras_.push_back(key + " = " + value);
  changed(true);
}

void ViewerSession::setTime(double t) {
  time_.value = t;
  time_.apply(view_.params);
  changed(true);
}

void ViewerSession::applyReload(ReloadResult r) {
  if (!r.model) {
    hud_.error = r.error;
    std::cerr << "view: reload failed: " << r.error << "\n";
    return;
  }
  hud_.error.clear();
  LoadedModel m = std::move(*r.model);
  padParams(m.scene, m.program);
  if (r.sceneChanged) {
    view_ = m.scene;
    camera_ = home_ = OrbitCamera(view_);
    searchMin_ = m.framed ? m.framing.searchedMin : view_.boxMin;
    searchMax_ = m.framed ? m.framing.searchedMax : view_.boxMax;
  } else if (m.framed && m.framing.found) {
    view_.boxMin = m.scene.boxMin, view_.boxMax = m.scene.boxMax;
  }
  framedParams_ = m.scene.params;
  worker_.setProgram(m.program, m.modelPath);
  if (compareWorker_) compareWorker_->setProgram(m.program, m.modelPath);
  model_ = std::move(m);
  std::cerr << "view: reloaded " << model_.modelPath << "\n";
  changed(false);
}

bool ViewerSession::currentFullFrame() const {
  return shown_ && shownVersion_ == version_ && shownScale_ == 1.0;
}

void ViewerSession::step() {
  stepReframe();
  // Finished frames first: the newest is shown.
  if (std::optional<RenderResult> res = worker_.take()) {
    if (!res->error.empty()) {
      std::cerr << "view: render failed: " << res->error << "\n";
      hud_.error = res->error;
      shownVersion_ = res->version;  // the last good image stays for this version
      shownScale_ = res->scale;
    } else if (res->times.size() > 1) {
      benchTimes_ = res->times;
      benchDevice_ = res->info.device;
      frame_ = std::move(res->frame);
    } else {
      scale_.frameDone(res->scale, res->info.milliseconds);
      hud_.update(res->frame, res->info, res->scale, res->gpuMs);
      hud_.seconds = std::chrono::duration<double>(Clock::now() - started_).count();
      std::cerr << hudLine(hud_) << "\n";
      if (res->scale == 1.0) full_ = res->frame;
      frame_ = std::move(res->frame);
      shown_ = true;
      shownVersion_ = res->version;
      shownScale_ = res->scale;
      needUpload_ = true;
    }
  }
  if (compareWorker_ && compareMode_) stepCompare();
  if (!worker_.busy() && !benchPending_) {
    const double want = forceFull_ ? 1.0 : scale_.next(msSince(lastInput_));
    if (!shown_ || shownVersion_ != version_ || shownScale_ < want) {
      RenderRequest rq;
      rq.scene = renderScene(want);
      rq.scale = want;
      rq.version = version_;
      worker_.request(std::move(rq));
    }
  }
}

void ViewerSession::setCompareMode(int mode) {
  compareMode_ = compareWorker_ ? mode : 0;
  compareVersion_ = 0;
  compareShown_ = 0;
  if (!compareMode_ && shown_) {
    frame_ = full_.pixels() ? full_ : frame_;
    needUpload_ = true;
  }
}

// Once this backend's full frame of the current view is in, the other backend renders the
// same scene; the two are then shown side by side or as the diff map, with the report. The
// comparison runs off the UI thread (a large frame's takes longer than a window frame).
void ViewerSession::stepCompare() {
  if (comparing_.valid() &&
      comparing_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    CompareDone c = comparing_.get();
    // A view or a mode changed meanwhile: the comparison is of an old one.
    if (c.version == version_ && c.mode == compareMode_ && currentFullFrame()) {
      compareReport_ = std::move(c.report);
      std::cerr << "view: compare " << options_.backend << " against " << options_.compareBackend
                << ": " << (c.pass ? "PASS" : "FAIL") << "\n";
      frame_ = std::move(c.shown);
      compareShown_ = c.version;
      needUpload_ = true;
    }
  }
  if (comparing_.valid()) return;
  if (std::optional<RenderResult> res = compareWorker_->take()) {
    if (!res->error.empty()) {
      compareReport_ = options_.compareBackend + " backend: " + res->error;
      std::cerr << "view: compare: " << compareReport_ << "\n";
      compareShown_ = res->version;  // nothing more to wait for: this backend's frame stays
    } else if (res->version == version_ && currentFullFrame() && res->frame.width == full_.width &&
               res->frame.height == full_.height) {
      comparing_ =
          std::async(std::launch::async, [a = full_, b = std::move(res->frame), mode = compareMode_,
                                          version = res->version, compare = options_.compare] {
            CompareDone c;
            c.version = version;
            c.mode = mode;
            Frame diff;
            c.report = compare(a, b, diff, c.pass);
            c.shown = mode == 2 ? std::move(diff) : sideBySide(a, b);
            return c;
          });
    }
  }
  if (currentFullFrame() && compareVersion_ != version_ && !compareWorker_->busy()) {
    RenderRequest rq;
    rq.scene = renderScene(1);
    rq.version = version_;
    compareVersion_ = version_;
    compareWorker_->request(std::move(rq));
  }
}

void ViewerSession::startBench(int n) {
  worker_.wait();
  RenderRequest rq;
  rq.scene = renderScene(1);
  rq.version = version_;
  rq.repeat = n;
  benchTimes_.clear();
  benchPending_ = true;
  worker_.request(std::move(rq));
}

bool ViewerSession::benchDone() {
  if (!benchPending_) return true;
  step();
  if (benchTimes_.empty()) return false;
  std::vector<double> t = benchTimes_;
  std::sort(t.begin(), t.end());
  const size_t n = t.size();
  const double median = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
  std::printf("frames=%zu median_ms=%.3f fps=%.2f device=%s\n", n, median,
              median > 0 ? 1000.0 / median : 0.0, benchDevice_.c_str());
  std::fflush(stdout);
  benchPending_ = false;
  benchTimes_.clear();
  return true;
}

bool ViewerSession::compareCurrent() const { return !compareMode_ || compareShown_ == version_; }

// In the compare view the screenshot is what the window shows (both frames, or the diff map).
void ViewerSession::screenshot(const std::string& path) {
  std::vector<std::string> written = writeScreenshot(compareMode_ ? frame_ : full_, path);
  std::cerr << "view: wrote " << written[0] << " and " << written[1] << "\n";
}

void ViewerSession::saveScene(const std::string& path) {
  std::vector<std::string> extra = sceneExtras_;
  extra.insert(extra.end(), setExtras_.begin(), setExtras_.end());
  writeSceneFile(path, sceneText(renderScene(1), extra));
  std::cerr << "view: saved the view as " << path << "\n";
}

void ViewerSession::requestScreenshot(const std::string& path) {
  screenshotPath_ = path;
  forceFull_ = true;
}

void ViewerSession::handleScreenshotRequest() {
  if (screenshotPath_.empty() || !currentFullFrame() || !compareCurrent()) return;
  try {
    screenshot(screenshotPath_);
  } catch (const std::exception& e) {
    std::cerr << "view: screenshot failed: " << e.what() << "\n";
    screenshotError_ = e.what();
  }
  screenshotPath_.clear();
  forceFull_ = false;
}

bool ViewerSession::needUpload() {
  bool u = needUpload_;
  needUpload_ = false;
  return u;
}

}  // namespace frep::viewer
