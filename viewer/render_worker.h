// The render thread: it owns the backend's renderer (made on that thread, so a GL context is
// current only there) and renders the latest request while the UI thread keeps drawing. A
// request made while a frame renders replaces any older waiting one; the UI never waits for
// a frame unless it asks to (wait()).
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "hfc/ir/ir.h"
#include "render/renderer.h"

namespace frep::viewer {

// Makes a renderer for a program (called on the render thread; throws on failure).
using RendererFactory =
    std::function<std::unique_ptr<Renderer>(const hfc::Program&, const std::string& modelPath)>;

struct RenderRequest {
  Scene scene;  // at the size to render (the full size times the scale)
  double scale = 1;
  long version = 0;  // the view state it shows
  int repeat = 1;    // > 1: a benchmark, the frame rendered this many times
};

struct RenderResult {
  Frame frame;
  RenderInfo info;
  double scale = 1;
  long version = 0;
  std::string error;          // the render failed; frame empty
  std::vector<double> times;  // per repeat: the backend's frame time (ms)
  double gpuMs = -1;          // the last frame's GL time (timer query); -1 without one
};

class RenderWorker {
 public:
  // glTimer: the renderer leaves its GL context current on this thread (the GPU backend), and
  // each frame is also timed with GL timestamp queries (RenderResult::gpuMs).
  explicit RenderWorker(RendererFactory factory, bool glTimer = false);
  ~RenderWorker();

  // A new program: the next request renders with a renderer made for it. Throws nothing;
  // a failure to make it comes back as the next result's error (the old renderer stays).
  void setProgram(const hfc::Program& program, const std::string& modelPath);
  void request(RenderRequest r);
  bool busy() const;
  // The newest finished result, if one came since the last call.
  std::optional<RenderResult> take();
  // Blocks until nothing is waiting or rendering.
  void wait();

 private:
  void loop();

  RendererFactory factory_;
  bool glTimer_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<RenderRequest> pending_;
  std::optional<std::pair<hfc::Program, std::string>> newProgram_;
  std::optional<RenderResult> done_;
  bool rendering_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace frep::viewer
