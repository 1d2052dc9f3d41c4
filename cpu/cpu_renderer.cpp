// The CPU Renderer: owns the Embree device, the model scene (rebuilt when the box changes)
// and one surface kernel per thread (fast float or double reference; the analytic and
// interval methods through a per-thread RaySearch), runs the secondary-ray pass when the
// scene asks for it, and reports the device line "CPU Embree 3.13.5, N threads, <cpu model>".
#include "cpu/cpu_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <thread>

#include "cpu/approx_kernel.h"
#include "cpu/embree_device.h"
#include "cpu/method_kernel.h"
#include "cpu/method_select.h"
#include "cpu/ray_search.h"
#include "cpu/reference_kernel.h"
#include "cpu/secondary_rays.h"
#include "cpu/skip_proxy.h"
#include "cpu/tile_renderer.h"
#include "cpu/user_geometry.h"
#include "hfc/methods/cell_tapes.h"
#include "hfc/methods/float_range.h"
#include "hfc/methods/sign_grid.h"
#include "hfc/methods/span_cull.h"
#include "image/environment_loader.h"
#include "render/camera.h"
#include "render/environment.h"

namespace frep::cpu {

namespace {

// Pruning is used when the undecided cells' tapes are at most this share of the full one.
constexpr double kPruneWorthwhile = 0.7;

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
    for (const hfc::Instr& in : program_.code)
      if (in.op == hfc::Op::Param) {
        if (in.ia >= static_cast<int>(readsParam_.size())) readsParam_.resize(in.ia + 1, false);
        readsParam_[in.ia] = true;
      }
    device_ = std::make_unique<EmbreeDevice>();
    deviceLine_ = std::string("CPU Embree ") + EmbreeDevice::version() + ", " + std::to_string(n) +
                  (n == 1 ? " thread, " : " threads, ") + cpuModelName();
    if (opts.reference) deviceLine_ += " (reference, double)";
  }

  Frame render(const Scene& scene, RenderInfo& info) override {
    auto start = std::chrono::steady_clock::now();
    info.device = deviceLine_;
    if (scene.width <= 0 || scene.height <= 0)
      throw RenderError("render: image size must be positive");
    const PixelWindow window = renderWindow(scene);
    if (!windowFits(window, scene.width, scene.height))
      throw RenderError("render: the crop window must lie inside the image");
    const ResolvedMethod& rm = resolve(scene);
    info.methodUsed = methodName(rm.method);
    info.methodReason = rm.reason;
    prepareSearches(scene, rm);
    loadEnvironment(scene);
    if (!modelScene_ || modelScene_->boxMin() != scene.boxMin ||
        modelScene_->boxMax() != scene.boxMax)
      modelScene_ = std::make_unique<ModelScene>(*device_, scene.boxMin, scene.boxMax);

    std::vector<SurfaceKernel*> kernels;
    const bool approx = rm.method == Method::Approx;
    const hfc::SignGrid* grid = approx && !opts_.reference ? signGridFor(scene) : nullptr;
    // FREP_NO_PROXY (a testing aid): the kernels walk the grid themselves
    const bool useProxy = grid && !std::getenv("FREP_NO_PROXY");
    const hfc::CellTapes* tapes = grid && scene.method.prune ? cellTapesFor(*grid, true) : nullptr;
    // Too little to prune (the grouping by cell would cost more than it saves): the full tape.
    if (tapes && tapes->stats().meanOpsUndecided > kPruneWorthwhile * tapes->stats().fullOps)
      tapes = nullptr;
    const hfc::CellTapes* refine = tapes ? cellTapesFor(*grid, false) : nullptr;
    // docs/ray_methods.md, "Float overflow": the double re-evaluation of non-finite samples,
    // for models that can leave float's range over this box (the GPU's choice too)
    const float lo[3] = {scene.boxMin.x, scene.boxMin.y, scene.boxMin.z};
    const float hi[3] = {scene.boxMax.x, scene.boxMax.y, scene.boxMax.z};
    const bool dbl = !opts_.reference && hfc::mayLeaveFloatRange(program_, lo, hi, scene.params);
    for (auto& s : searches_) s->setDoubleResample(dbl);
    // docs/ray_methods.md, "Span culling": where a ray can take thousands of samples
    const bool cull = approx && !opts_.reference &&
                      hfc::spanCullPays(program_, lo, hi, scene.method.step, scene.method.maxSteps);
    for (size_t i = 0; i < kernels_.size(); ++i) {
      if (auto* fast = dynamic_cast<ApproxKernel*>(kernels_[i].get())) {
        fast->setSignGrid(grid);
        fast->setCellTapes(tapes, refine);
        fast->setDoubleResample(dbl);
        fast->setSpanCull(cull);
      }
      SurfaceKernel* k = approx ? kernels_[i].get() : methodKernels_[i].get();
      k->prepare(scene.method, scene.params);
      k->stats() = {};
      kernels.push_back(k);
    }
    Frame frame;
    frame.resize(window.width, window.height);
    FrameJob job;
    job.scene = &scene;
    job.window = window;
    job.camera = cameraFrame(scene);
    job.rtcScene = modelScene_->get();
    job.frame = &frame;
    job.modelColor = program_.sDim >= 3;
    if (useProxy) job.proxy = proxy_.get();
    const bool secondary = wantsSecondaryRays(scene);
    job.shadeHits = !secondary;  // the secondary pass shades every hit again
    renderAllTiles(kernels, job);
    device_->check("tracing");
    if (secondary) {
      SecondaryJob sj;
      sj.scene = &scene;
      sj.window = window;
      sj.camera = job.camera;
      sj.rtcScene = job.rtcScene;
      sj.frame = &frame;
      sj.modelColor = job.modelColor;
      sj.env = &env_;
      sj.exitProxy = useProxy ? exitProxy_.get() : nullptr;
      sj.entryProxy = job.proxy;
      std::vector<SecondaryWorker> workers;
      for (size_t i = 0; i < kernels.size(); ++i)
        workers.push_back({kernels[i], searches_[i].get()});
      shadeSecondary(workers, sj);
      device_->check("tracing secondary rays");
    }

    KernelStats sum;
    for (SurfaceKernel* k : kernels) {
      const KernelStats& st = k->stats();
      sum.loopCapHits += st.loopCapHits;
      sum.maxStepMisses += st.maxStepMisses;
      sum.points += st.points;
      sum.paddedPoints += st.paddedPoints;
      sum.searchSteps += st.searchSteps;
      sum.calls += st.calls;
      sum.ops += st.ops;
      sum.instructions += st.instructions;
      sum.gradientPoints += st.gradientPoints;
      sum.gradientInstructions += st.gradientInstructions;
    }
    long stackOverflows = 0;
    for (auto& s : searches_) {
      sum.loopCapHits += s->stats().loopCapHits;
      sum.maxStepMisses += s->stats().maxStepMisses;
      stackOverflows += s->stats().stackOverflows;
    }
    info.loopCapHits = sum.loopCapHits;
    info.points = sum.points;
    info.ops = sum.ops;
    info.instructions = sum.instructions;
    info.evaluatorThreads = static_cast<int>(kernels.size());
    info.gradientPoints = sum.gradientPoints;
    info.gradientInstructions = sum.gradientInstructions;
    info.cells = grid ? grid->stats().cells : 0;
    info.tapes = tapes ? tapes->stats().classes : 0;
    if (std::getenv("FREP_CPU_STATS"))  // a debugging aid: where the evaluations go
      std::fprintf(stderr,
                   "frep cpu: %ld points (%ld with chunk padding) in %ld evaluator calls, %ld "
                   "sign-search steps needed, %ld rays stopped at maxSteps, %ld tape ops\n",
                   sum.points, sum.paddedPoints, sum.calls, sum.searchSteps, sum.maxStepMisses,
                   sum.ops);
    info.stackOverflows = stackOverflows;
    info.nonFiniteSamples = makeColorFinite(frame);
    info.environmentNonFinite = secondary ? envNonFinite_ : 0;
    info.environmentPath = info.environmentNonFinite ? envPath_ : "";
    info.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return frame;
  }

 private:
  // The method for the scene, re-resolved only when the request or the parameters change.
  const ResolvedMethod& resolve(const Scene& scene) {
    if (!resolved_ || resolvedFor_ != scene.method.method || resolvedParams_ != scene.params) {
      resolved_.reset();
      resolved_ = resolveMethod(program_, scene.method.method, scene.params, opts_.reference);
      resolvedFor_ = scene.method.method;
      resolvedParams_ = scene.params;
    }
    return *resolved_;
  }

  // One RaySearch per thread (exit searches, and the analytic / interval kernels).
  void prepareSearches(const Scene& scene, const ResolvedMethod& rm) {
    while (searches_.size() < kernels_.size()) {
      searches_.push_back(std::make_unique<RaySearch>(program_));
      methodKernels_.push_back(std::make_unique<MethodKernel>(*searches_.back()));
    }
    for (auto& s : searches_) {
      s->prepare(rm.method, opts_.reference, scene.method, scene.params,
                 rm.model ? &*rm.model : nullptr);
      s->stats() = {};
    }
  }

  // The sign grid of the approx search for this box, parameters and resolution, built on
  // first use and kept while they stay the same (like the Embree scene); nullptr when off or
  // when the build went over its budget.
  const hfc::SignGrid* signGridFor(const Scene& scene) {
    const int res = scene.method.signGrid;
    if (res <= 0) return nullptr;
    if (!grid_ || gridBoxMin_ != scene.boxMin || gridBoxMax_ != scene.boxMax ||
        gridParams_ != paramsRead(scene.params) || gridRes_ != res) {
      const double lo[3] = {scene.boxMin[0], scene.boxMin[1], scene.boxMin[2]};
      const double hi[3] = {scene.boxMax[0], scene.boxMax[1], scene.boxMax[2]};
      hfc::SignGridOptions opt;
      opt.resolution = res;
      opt.threads = static_cast<int>(kernels_.size());
      grid_ = std::make_unique<hfc::SignGrid>(
          hfc::SignGrid::build(program_, scene.params, lo, hi, opt));
      gridBoxMin_ = scene.boxMin, gridBoxMax_ = scene.boxMax;
      gridParams_ = paramsRead(scene.params), gridRes_ = res;
      proxy_.reset();
      exitProxy_.reset();
      cellTapes_[0].reset(), cellTapes_[1].reset();
      if (!grid_->empty()) {
        proxy_ = std::make_unique<SkipProxy>(device_->get(), *grid_, hfc::CellSign::Outside);
        exitProxy_ = std::make_unique<SkipProxy>(device_->get(), *grid_, hfc::CellSign::Inside);
      }
      device_->check("building the sign-grid proxy");
      const hfc::SignGridStats& st = grid_->stats();
      if (std::getenv("FREP_CPU_STATS"))
        std::fprintf(stderr,
                     "frep cpu: sign grid %dx%dx%d%s, %.1f%% of cells proven outside, %.1f%% "
                     "inside, %ld interval evaluations, %.1f ms, %ld proxy faces\n",
                     grid_->dims()[0], grid_->dims()[1], grid_->dims()[2],
                     st.coarse ? " (coarse: the build budget stopped its refinement)" : "",
                     st.cells ? 100.0 * st.outside / st.cells : 0.0,
                     st.cells ? 100.0 * st.inside / st.cells : 0.0, st.evaluations, st.milliseconds,
                     proxy_ ? proxy_->faces() : 0L);
    }
    return grid_->empty() ? nullptr : grid_.get();
  }

  // The parameters with those the model never reads set to 0: what the sign grid depends on,
  // so an animation of a parameter the model does not read keeps its grid.
  std::vector<double> paramsRead(const std::vector<double>& params) const {
    std::vector<double> v = params;
    for (size_t i = 0; i < v.size(); ++i)
      if (i >= readsParam_.size() || !readsParam_[i]) v[i] = 0.0;
    return v;
  }

  // The pruned tapes of the grid's cells (cell_tapes.h), built on first use per grid: with
  // every choice (sign search) or the exact ones only (refinement).
  const hfc::CellTapes* cellTapesFor(const hfc::SignGrid& grid, bool signChoices) {
    std::unique_ptr<hfc::CellTapes>& t = cellTapes_[signChoices ? 0 : 1];
    if (!t) {
      hfc::CellTapeOptions opt;
      opt.threads = static_cast<int>(kernels_.size());
      opt.signChoices = signChoices;
      t = std::make_unique<hfc::CellTapes>(hfc::CellTapes::build(program_, gridParams_, grid, opt));
      const hfc::CellTapeStats& st = t->stats();
      if (std::getenv("FREP_CPU_STATS"))
        std::fprintf(stderr,
                     "frep cpu: cell tapes (%s): %d distinct, %ld blocks analysed, %d ops full, "
                     "%.1f mean over undecided cells, %.1f ms\n",
                     signChoices ? "search" : "refinement", st.classes, st.cellsAnalysed,
                     st.fullOps, st.meanOpsUndecided, st.milliseconds);
    }
    return t.get();
  }

  void loadEnvironment(const Scene& scene) {
    if (scene.environment == envPath_) return;
    if (scene.environment.empty()) {
      env_ = EnvironmentMap{};
    } else {
      try {
        env_ = loadEnvironmentMap(scene.environment);
      } catch (const std::exception& e) {
        throw RenderError(std::string("environment: ") + e.what());
      }
    }
    envNonFinite_ = replaceNonFinite(env_);
    envPath_ = scene.environment;
  }

  hfc::Program program_;
  CpuOptions opts_;
  std::vector<std::unique_ptr<SurfaceKernel>> kernels_;
  std::vector<std::unique_ptr<RaySearch>> searches_;
  std::vector<std::unique_ptr<SurfaceKernel>> methodKernels_;
  std::optional<ResolvedMethod> resolved_;
  Method resolvedFor_ = Method::Approx;
  std::vector<double> resolvedParams_;
  EnvironmentMap env_;
  std::string envPath_;
  long envNonFinite_ = 0;  // env_'s texels that were NaN or inf (now 0)
  std::unique_ptr<EmbreeDevice> device_;
  std::unique_ptr<ModelScene> modelScene_;
  std::unique_ptr<hfc::SignGrid> grid_;
  std::unique_ptr<hfc::CellTapes> cellTapes_[2];  // search and refinement tapes of grid_
  std::unique_ptr<SkipProxy> proxy_;              // grid_'s entry-search region as Embree faces
  std::unique_ptr<SkipProxy> exitProxy_;          // and its exit-search region
  Vec3 gridBoxMin_{0, 0, 0}, gridBoxMax_{0, 0, 0};
  std::vector<double> gridParams_;  // paramsRead of the grid's parameters
  std::vector<bool> readsParam_;    // by a[] index (0-based): whether the model reads it
  int gridRes_ = 0;
  std::string deviceLine_;
};

}  // namespace

std::unique_ptr<Renderer> makeCpuRenderer(const hfc::Program& program, const CpuOptions& opts) {
  return std::make_unique<CpuRenderer>(program, opts);
}

}  // namespace frep::cpu
