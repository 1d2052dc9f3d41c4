// startGpuWithinBudget: a worker thread that owns the GPU renderer (and so its GL context)
// and runs one task at a time; the caller waits for the first with a timeout.
#include "app/gpu_budget.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

namespace frep {

namespace {

std::atomic<bool> abandoned{false};

// Shared by the caller and the thread, so that an abandoned thread still has what it uses.
struct Worker {
  std::mutex m;
  std::condition_variable cv;
  std::function<void()> task;
  bool hasTask = false, done = false, quit = false;
  std::exception_ptr error;
  std::unique_ptr<Renderer> renderer;
  Scene scene;  // the first frame's, copied
  Frame first;
  RenderInfo info;
};

void serve(std::shared_ptr<Worker> w) {
  for (;;) {
    std::function<void()> t;
    {
      std::unique_lock<std::mutex> l(w->m);
      w->cv.wait(l, [&] { return w->hasTask || w->quit; });
      if (!w->hasTask) break;
      t = std::move(w->task);
      w->hasTask = false;
    }
    std::exception_ptr err;
    try {
      t();
    } catch (...) {
      err = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> l(w->m);
      w->error = err;
      w->done = true;
    }
    w->cv.notify_all();
  }
  w->renderer.reset();  // GL objects are freed on the thread whose context they belong to
}

// Runs t on the worker; false when `seconds` (> 0) ran out first.
bool runOn(Worker& w, std::function<void()> t, double seconds) {
  {
    std::lock_guard<std::mutex> l(w.m);
    w.task = std::move(t);
    w.hasTask = true;
    w.done = false;
    w.error = nullptr;
  }
  w.cv.notify_all();
  std::unique_lock<std::mutex> l(w.m);
  auto finished = [&] { return w.done; };
  if (seconds > 0) {
    if (!w.cv.wait_for(l, std::chrono::duration<double>(seconds), finished)) return false;
  } else {
    w.cv.wait(l, finished);
  }
  if (w.error) std::rethrow_exception(w.error);
  return true;
}

class ThreadRenderer : public Renderer {
 public:
  ThreadRenderer(std::shared_ptr<Worker> w, std::thread t) : w_(std::move(w)), t_(std::move(t)) {}
  ~ThreadRenderer() override {
    {
      std::lock_guard<std::mutex> l(w_->m);
      w_->quit = true;
    }
    w_->cv.notify_all();
    t_.join();
  }
  Frame render(const Scene& scene, RenderInfo& info) override {
    Frame f;
    runOn(
        *w_, [&] { f = w_->renderer->render(scene, info); }, 0);
    return f;
  }

 private:
  std::shared_ptr<Worker> w_;
  std::thread t_;
};

}  // namespace

void checkGlslSize(size_t glslBytes, const GpuBudget& budget) {
  if (glslBytes <= budget.glslBytes) return;
  std::ostringstream m;
  m << "the model's GLSL is " << (glslBytes + 1023) / 1024 << " KiB, over the GPU budget of "
    << budget.glslBytes / 1024 << " KiB (shaders that large take the driver minutes to compile)";
  throw RenderError(m.str());
}

std::unique_ptr<Renderer> startGpuWithinBudget(std::function<std::unique_ptr<Renderer>()> make,
                                               const Scene& scene, const GpuBudget& budget,
                                               Frame& first, RenderInfo& info) {
  auto w = std::make_shared<Worker>();
  w->scene = scene;
  std::thread t(serve, w);
  bool inTime = false;
  try {
    inTime = runOn(
        *w,
        [w, make] {
          w->renderer = make();
          w->first = w->renderer->render(w->scene, w->info);
        },
        budget.compileSeconds);
  } catch (...) {
    {
      std::lock_guard<std::mutex> l(w->m);
      w->quit = true;
    }
    w->cv.notify_all();
    t.join();
    throw;
  }
  if (!inTime) {
    {
      std::lock_guard<std::mutex> l(w->m);
      w->quit = true;  // it stops after the task, if the task ever ends
    }
    t.detach();
    abandoned = true;
    std::ostringstream m;
    m << "the GPU shader compile took longer than the budget of " << budget.compileSeconds
      << " s (--gpu-budget)";
    throw RenderError(m.str());
  }
  first = std::move(w->first);
  info = w->info;
  return std::make_unique<ThreadRenderer>(w, std::move(t));
}

bool gpuThreadAbandoned() { return abandoned; }

}  // namespace frep
