// The backend options, the two factories, the auto choice and the GPU-to-CPU fallback.
#include "app/backend.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <string>
#include <vector>

#include "app/app_error.h"
#include "app/gpu_budget.h"
#include "app/memory_budget.h"
#include "app/options.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"
#include "hfc/glsl/glsl_emitter.h"
#include "hfc/methods/method_choice.h"
#include "render/scene_file.h"

namespace frep {

const char* backendName(Backend b) {
  switch (b) {
    case Backend::Auto: return "auto";
    case Backend::Gpu: return "gpu";
    case Backend::Cpu: return "cpu";
  }
  return "?";
}

void addContextOption(CLI::App& cmd, gpu::ContextKind& context) {
  using gpu::ContextKind;
  std::vector<std::pair<std::string, ContextKind>> kinds;
  for (ContextKind k :
       {ContextKind::Auto, ContextKind::Egl, ContextKind::EglDevice, ContextKind::Osmesa})
    kinds.emplace_back(gpu::contextKindName(k), k);
  addChoice(cmd, "--context", context, kinds, "auto|egl|egl-device|osmesa",
            "OpenGL context of the GPU backend: egl (surfaceless), egl-device, osmesa; "
            "default: auto (egl-device on a hardware device, else egl, else osmesa)")
      ->type_name("KIND");
}

void addBackendOptions(CLI::App& cmd, BackendChoice& c) {
  addChoice(cmd, "--backend", c.backend,
            {{"auto", Backend::Auto}, {"gpu", Backend::Gpu}, {"cpu", Backend::Cpu}}, "gpu or cpu",
            "renderer: gpu (OpenGL) or cpu (Embree), a failure then being an error; default: "
            "auto (the GPU where the GL device is hardware, the CPU where it is a software "
            "rasteriser or missing, and the CPU with a warning when the GPU fails)")
      ->type_name("gpu|cpu");
  addContextOption(cmd, c.context);
  addNumber(cmd, "--gpu-budget", c.gpuBudget.compileSeconds, 0.001, 86400,
            "seconds the GPU backend's first frame (its shader compile) may take; past it "
            "--backend auto falls back to the CPU, --backend gpu fails; default: 30")
      ->type_name("S");
  cmd.add_flag("--reference", c.reference,
               "the CPU backend's reference mode (double precision, fine step); implies "
               "--backend cpu; default: off");
}

BackendChoice resolveBackendChoice(BackendChoice c) {
  if (c.reference && c.backend == Backend::Gpu)
    throw UsageError("--reference is a CPU mode; it cannot be used with --backend gpu");
  if (c.reference) c.backend = Backend::Cpu;
  return c;
}

namespace {

// backend: Gpu or Cpu (Auto is resolved by startRenderer).
std::unique_ptr<Renderer> makeRenderer(Backend backend, const RenderJob& job,
                                       const BackendChoice& choice, gpu::Context* context) {
  if (backend == Backend::Gpu) {
    GpuOptions o;
    o.context = choice.context;
    o.externalContext = context;
    return makeGpuRenderer(job.program, job.modelPath, o);
  }
  cpu::CpuOptions o;
  o.reference = choice.reference;
  return cpu::makeCpuRenderer(job.program, o);
}

ActiveRenderer start(Backend backend, const RenderJob& job, const BackendChoice& choice,
                     std::unique_ptr<gpu::Context> context = nullptr) {
  ActiveRenderer a;
  a.backend = backend;
  checkRenderMemory(job.scene);
  if (backend == Backend::Gpu) {
    // Within the compile budget (app/gpu_budget.h), on a thread of its own that makes its own
    // context: the probe's is current on this thread, and a context is current on one only.
    checkGlslSize(hfc::emitGlsl(job.program).code.size(), choice.gpuBudget);
    context.reset();
    auto shared = std::make_shared<const RenderJob>(job);
    a.renderer = startGpuWithinBudget(
        [shared, choice] { return makeRenderer(Backend::Gpu, *shared, choice, nullptr); },
        job.scene, choice.gpuBudget, a.first, a.info);
    return a;
  }
  a.context = std::move(context);
  a.renderer = makeRenderer(backend, job, choice, a.context.get());
  a.first = a.renderer->render(job.scene, a.info);
  return a;
}

}  // namespace

bool isSoftwareGl(const std::string& glRenderer) {
  std::string r = glRenderer;
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* s : {"llvmpipe", "softpipe", "swrast", "software rasterizer"})
    if (r.find(s) != std::string::npos) return true;
  return false;
}

AutoChoice chooseAutoBackend(gpu::ContextKind context) {
  AutoChoice c;
  std::unique_ptr<gpu::Context> probe;
  try {
    probe = gpu::createContext(context);
  } catch (const std::exception& e) {
    c.reason = std::string("no GL context (") + e.what() + ")";
    return c;
  }
  const std::string device = probe->glRenderer() + " (" + probe->kind() + ")";
  if (isSoftwareGl(probe->glRenderer())) {
    c.reason = "the GL device is " + device +
               ", a software rasteriser, on which the CPU backend is the faster";
    return c;
  }
  c.backend = Backend::Gpu;
  c.reason = "the GL device is " + device + ", hardware";
  c.context = std::move(probe);
  return c;
}

ActiveRenderer startRenderer(const RenderJob& job, const BackendChoice& choice) {
  // Numbers the renderers cannot trace are refused before either backend sees them (the same
  // refusal for both: no fallback). Scene files are checked line by line as they are read;
  // this also covers the overrides and the automatic camera.
  try {
    checkScene(job.scene);
  } catch (const std::invalid_argument& e) {
    throw AppError(std::string("scene") + (job.scenePath.empty() ? "" : " " + job.scenePath) +
                   ": " + e.what());
  }
  // A model the analytic method cannot take is refused here, once: it is not a GPU failure,
  // so falling back to the CPU backend would only repeat the refusal.
  if (job.scene.method.method == Method::Analytic) {
    std::vector<double> a(job.scene.params.begin(), job.scene.params.end());
    a.resize(std::max<size_t>(a.size(), std::max(job.program.aDim, 1)), 0.0);
    hfc::MethodChoice c = hfc::chooseMethod(job.program, a, hfc::RayMethod::Analytic);
    if (!c.ok) throw AppError("--method analytic: " + c.reason);
  }
  Backend first = choice.backend;
  std::string why;
  std::unique_ptr<gpu::Context> context;
  if (choice.backend == Backend::Auto) {
    AutoChoice a = chooseAutoBackend(choice.context);
    first = a.backend;
    why = a.reason;
    context = std::move(a.context);
    std::cout << "backend choice: auto picked " << backendName(first) << ": " << why << "\n";
    if (first == Backend::Cpu && !context && why.rfind("no GL context", 0) == 0)
      std::cerr << "frep: warning: GPU backend failed: " << why
                << "\nfrep: warning: falling back to the CPU backend\n";
  }
  if (first == Backend::Gpu) {
    try {
      ActiveRenderer a = start(first, job, choice, std::move(context));
      a.why = why;
      return a;
    } catch (const std::exception& e) {
      // An unreadable environment map is the scene's mistake, not the backend's: reported at
      // the scene line that names it, with no fallback (the CPU would only repeat it).
      const std::string what = e.what();
      if (what.rfind("environment: ", 0) == 0 && !job.scenePath.empty())
        throw AppError(settingLocation(job.scenePath, "environment") + ": " + what);
      if (dynamic_cast<const AppError*>(&e)) throw;  // not the GPU's failure (memory)
      if (choice.backend != Backend::Auto)
        throw AppError(std::string(backendName(first)) + " backend: " + e.what());
      std::cerr << "frep: warning: GPU backend failed: " << e.what()
                << "\nfrep: warning: falling back to the CPU backend\n";
    }
  }
  try {
    ActiveRenderer a = start(Backend::Cpu, job, choice);
    a.why = why;
    return a;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (what.rfind("environment: ", 0) == 0 && !job.scenePath.empty())
      throw AppError(settingLocation(job.scenePath, "environment") + ": " + what);
    if (dynamic_cast<const AppError*>(&e)) throw;
    throw AppError(std::string("cpu backend: ") + e.what());
  }
}

}  // namespace frep
