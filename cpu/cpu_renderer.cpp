// The CPU Renderer: owns the Embree device, the model scene (rebuilt when the box changes)
// and one surface kernel per thread (fast float or double reference), and reports the
// device line "CPU Embree 3.13.5, N threads, <cpu model>".
#include "cpu/cpu_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "cpu/approx_kernel.h"
#include "cpu/embree_device.h"
#include "cpu/reference_kernel.h"
#include "cpu/tile_renderer.h"
#include "cpu/user_geometry.h"
#include "frep/scene/camera.h"

namespace frep::cpu {

namespace {

std::string cpuModelName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      size_t colon = line.find(':');
      if (colon != std::string::npos) {
        size_t start = line.find_first_not_of(" \t", colon + 1);
        return start == std::string::npos ? "" : line.substr(start);
      }
    }
  }
  return "unknown CPU";
}

class CpuRenderer : public Renderer {
 public:
  CpuRenderer(const hfc::Program& program, const CpuOptions& opts)
      : program_(program), opts_(opts) {
    int n = opts.threads > 0 ? opts.threads
                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (int i = 0; i < n; ++i) {
      if (opts.reference)
        kernels_.push_back(std::make_unique<ReferenceKernel>(program_));
      else
        kernels_.push_back(std::make_unique<ApproxKernel>(program_));
    }
    device_ = std::make_unique<EmbreeDevice>();
    deviceLine_ = std::string("CPU Embree ") + EmbreeDevice::version() + ", " + std::to_string(n) +
                  (n == 1 ? " thread, " : " threads, ") + cpuModelName();
    if (opts.reference) deviceLine_ += " (reference, double)";
  }

  Frame render(const Scene& scene, RenderInfo& info) override {
    auto start = std::chrono::steady_clock::now();
    info.device = deviceLine_;
    chooseMethod(scene.method.method, info);
    if (scene.width <= 0 || scene.height <= 0)
      throw RenderError("render: image size must be positive");
    if (!modelScene_ || modelScene_->boxMin() != scene.boxMin ||
        modelScene_->boxMax() != scene.boxMax)
      modelScene_ = std::make_unique<ModelScene>(*device_, scene.boxMin, scene.boxMax);

    std::vector<SurfaceKernel*> kernels;
    for (auto& k : kernels_) {
      k->prepare(scene.method, scene.params);
      k->stats() = {};
      kernels.push_back(k.get());
    }
    Frame frame;
    frame.resize(scene.width, scene.height);
    FrameJob job;
    job.scene = &scene;
    job.camera = cameraFrame(scene);
    job.rtcScene = modelScene_->get();
    job.frame = &frame;
    job.modelColor = program_.sDim >= 3;
    renderAllTiles(kernels, job);
    device_->check("tracing");

    KernelStats sum;
    for (auto& k : kernels_) {
      const KernelStats& st = k->stats();
      sum.loopCapHits += st.loopCapHits;
      sum.maxStepMisses += st.maxStepMisses;
      sum.points += st.points;
      sum.paddedPoints += st.paddedPoints;
      sum.searchSteps += st.searchSteps;
      sum.calls += st.calls;
    }
    info.loopCapHits = sum.loopCapHits;
    if (std::getenv("FREP_CPU_STATS"))  // a debugging aid: where the evaluations go
      std::fprintf(stderr,
                   "frep cpu: %ld points (%ld with chunk padding) in %ld evaluator calls, %ld "
                   "sign-search steps needed, %ld rays stopped at maxSteps\n",
                   sum.points, sum.paddedPoints, sum.calls,
                   sum.searchSteps, sum.maxStepMisses);
    info.stackOverflows = 0;
    info.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return frame;
  }

 private:
  // Only the approximate method exists on the CPU so far (analytic and interval: issue 5).
  void chooseMethod(Method m, RenderInfo& info) const {
    info.methodUsed = "approx";
    switch (m) {
      case Method::Approx:
        info.methodReason = opts_.reference ? "reference mode: double, step/8, tolerance 1e-7"
                                            : "requested";
        return;
      case Method::Auto:
        info.methodReason = "auto: the CPU backend implements only the approximate method";
        return;
      case Method::Analytic:
        throw RenderError("the CPU backend has no analytic method yet; use --method approx");
      case Method::Interval:
        throw RenderError("the CPU backend has no interval method yet; use --method approx");
    }
  }

  hfc::Program program_;
  CpuOptions opts_;
  std::vector<std::unique_ptr<SurfaceKernel>> kernels_;
  std::unique_ptr<EmbreeDevice> device_;
  std::unique_ptr<ModelScene> modelScene_;
  std::string deviceLine_;
};

}  // namespace

std::unique_ptr<Renderer> makeCpuRenderer(const hfc::Program& program, const CpuOptions& opts) {
  return std::make_unique<CpuRenderer>(program, opts);
}

}  // namespace frep::cpu
