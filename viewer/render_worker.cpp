// The render thread's loop: take the newest request, (re)make the renderer when the program
// changed, render, hand the result back.
#include "viewer/render_worker.h"

#include <chrono>

#include "gpu/gl.h"

namespace frep::viewer {

RenderWorker::RenderWorker(RendererFactory factory, bool glTimer)
    : factory_(std::move(factory)), glTimer_(glTimer) {
  thread_ = std::thread([this] { loop(); });
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard<std::mutex> l(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void RenderWorker::setProgram(const hfc::Program& program, const std::string& modelPath) {
  std::lock_guard<std::mutex> l(mutex_);
  newProgram_ = std::make_pair(program, modelPath);
}

void RenderWorker::request(RenderRequest r) {
  {
    std::lock_guard<std::mutex> l(mutex_);
    pending_ = std::move(r);
  }
  cv_.notify_all();
}

bool RenderWorker::busy() const {
  std::lock_guard<std::mutex> l(mutex_);
  return rendering_ || pending_.has_value();
}

std::optional<RenderResult> RenderWorker::take() {
  std::lock_guard<std::mutex> l(mutex_);
  std::optional<RenderResult> r = std::move(done_);
  done_.reset();
  return r;
}

void RenderWorker::wait() {
  std::unique_lock<std::mutex> l(mutex_);
  cv_.wait(l, [&] { return !rendering_ && !pending_; });
}

void RenderWorker::loop() {
  std::unique_ptr<Renderer> renderer;
  // Two GL timestamp queries around a frame, made in the renderer's context (timestamps, not a
  // GL_TIME_ELAPSED query, which may not nest with the passes' own).
  GLuint query[2] = {0, 0};
  for (;;) {
    RenderRequest req;
    std::optional<std::pair<hfc::Program, std::string>> program;
    {
      std::unique_lock<std::mutex> l(mutex_);
      cv_.wait(l, [&] { return stop_ || pending_.has_value(); });
      if (stop_) break;
      req = std::move(*pending_);
      pending_.reset();
      program = std::move(newProgram_);
      newProgram_.reset();
      rendering_ = true;
    }
    RenderResult res;
    res.scale = req.scale;
    res.version = req.version;
    try {
      if (program) {
        std::unique_ptr<Renderer> made = factory_(program->first, program->second);
        if (query[0]) glDeleteQueries(2, query), query[0] = query[1] = 0;  // in the old context
        renderer.reset();  // the old one's GL objects go before the new one renders
        renderer = std::move(made);
      }
      if (!renderer) throw RenderError("no renderer");
      for (int i = 0; i < std::max(1, req.repeat); ++i) {
        const auto a = std::chrono::steady_clock::now();
        if (glTimer_ && !query[0]) glGenQueries(2, query);
        if (query[0]) glQueryCounter(query[0], GL_TIMESTAMP);
        res.frame = renderer->render(req.scene, res.info);
        if (query[0]) {
          glQueryCounter(query[1], GL_TIMESTAMP);
          GLuint64 t0 = 0, t1 = 0;
          glGetQueryObjectui64v(query[0], GL_QUERY_RESULT, &t0);
          glGetQueryObjectui64v(query[1], GL_QUERY_RESULT, &t1);
          res.gpuMs = 1e-6 * static_cast<double>(t1 - t0);
        }
        const auto b = std::chrono::steady_clock::now();
        res.times.push_back(res.info.milliseconds > 0
                                ? res.info.milliseconds
                                : std::chrono::duration<double, std::milli>(b - a).count());
      }
    } catch (const std::exception& e) {
      res.error = e.what();
      res.frame = Frame{};
    }
    {
      std::lock_guard<std::mutex> l(mutex_);
      done_ = std::move(res);
      rendering_ = false;
    }
    cv_.notify_all();
  }
  if (query[0]) glDeleteQueries(2, query);
  renderer.reset();
}

}  // namespace frep::viewer
