// The backend options, the two factories and the GPU-to-CPU fallback.
#include "app/backend.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "app/app_error.h"
#include "app/options.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"
#include "hfc/methods/method_choice.h"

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
            "auto (the GPU, falling back to the CPU with a warning)")
      ->type_name("gpu|cpu");
  addContextOption(cmd, c.context);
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
                                       const BackendChoice& choice) {
  if (backend == Backend::Gpu) {
    GpuOptions o;
    o.context = choice.context;
    return makeGpuRenderer(job.program, job.modelPath, o);
  }
  cpu::CpuOptions o;
  o.reference = choice.reference;
  return cpu::makeCpuRenderer(job.program, o);
}

ActiveRenderer start(Backend backend, const RenderJob& job, const BackendChoice& choice) {
  ActiveRenderer a;
  a.backend = backend;
  a.renderer = makeRenderer(backend, job, choice);
  a.first = a.renderer->render(job.scene, a.info);
  return a;
}

}  // namespace

ActiveRenderer startRenderer(const RenderJob& job, const BackendChoice& choice) {
  // A model the analytic method cannot take is refused here, once: it is not a GPU failure,
  // so falling back to the CPU backend would only repeat the refusal.
  if (job.scene.method.method == Method::Analytic) {
    std::vector<double> a(job.scene.params.begin(), job.scene.params.end());
    a.resize(std::max<size_t>(a.size(), std::max(job.program.aDim, 1)), 0.0);
    hfc::MethodChoice c = hfc::chooseMethod(job.program, a, hfc::RayMethod::Analytic);
    if (!c.ok) throw AppError("--method analytic: " + c.reason);
  }
  Backend first = choice.backend == Backend::Auto ? Backend::Gpu : choice.backend;
  try {
    return start(first, job, choice);
  } catch (const std::exception& e) {
    if (choice.backend != Backend::Auto)
      throw AppError(std::string(backendName(first)) + " backend: " + e.what());
    std::cerr << "frep: warning: GPU backend failed: " << e.what()
              << "\nfrep: warning: falling back to the CPU backend\n";
  }
  try {
    return start(Backend::Cpu, job, choice);
  } catch (const std::exception& e) {
    throw AppError(std::string("cpu backend: ") + e.what());
  }
}

}  // namespace frep
