// Backend factories behind FREP_HAVE_GPU / FREP_HAVE_CPU, and the GPU-to-CPU fallback.
#include "frep/app/backend.h"

#include <algorithm>
#include <iostream>
#include <vector>

#include "frep/app/commands.h"

#ifdef FREP_HAVE_HFC
#include "hfc/methods/method_choice.h"
#endif
#ifdef FREP_HAVE_GPU
#include "gpu/gpu_renderer.h"
#endif
#ifdef FREP_HAVE_CPU
#include "cpu/cpu_renderer.h"
#endif

namespace frep {

void addBackendOptions(OptionSpec& spec) {
  spec.withValue.insert({"--backend", "--context"});
  spec.flags.insert("--reference");
}

BackendChoice backendChoice(const Args& args) {
  BackendChoice c;
  c.backend = args.get("--backend", "auto");
  c.context = args.get("--context", "auto");
  c.reference = args.has("--reference");
  if (c.backend != "auto" && c.backend != "gpu" && c.backend != "cpu")
    throw UsageError("--backend: expected gpu or cpu, got '" + c.backend + "'");
  if (c.context != "auto" && c.context != "egl" && c.context != "egl-device" && c.context != "osmesa")
    throw UsageError("--context: expected auto|egl|egl-device|osmesa, got '" + c.context + "'");
  if (c.reference && c.backend == "gpu")
    throw UsageError("--reference is a CPU mode; it cannot be used with --backend gpu");
  if (c.reference) c.backend = "cpu";
  return c;
}

bool backendBuilt(const std::string& name) {
#ifdef FREP_HAVE_GPU
  if (name == "gpu") return true;
#endif
#ifdef FREP_HAVE_CPU
  if (name == "cpu") return true;
#endif
  return false;
}

namespace {

std::unique_ptr<Renderer> makeRenderer(const std::string& name, const RenderJob& job,
                                       const BackendChoice& choice) {
  if (!backendBuilt(name))
    throw AppError("the " + name + " backend is not built into this frep (target frep_" + name + ")");
#ifdef FREP_HAVE_GPU
  if (name == "gpu") {
    GpuOptions o;
    o.context = choice.context;
    return makeGpuRenderer(job.program, job.modelPath, o);
  }
#endif
#ifdef FREP_HAVE_CPU
  if (name == "cpu") {
    cpu::CpuOptions o;
    o.reference = choice.reference;
    return cpu::makeCpuRenderer(job.program, o);
  }
#endif
  (void)job;
  (void)choice;
  return nullptr;
}

ActiveRenderer start(const std::string& name, const RenderJob& job, const BackendChoice& choice) {
  ActiveRenderer a;
  a.backend = name;
  a.renderer = makeRenderer(name, job, choice);
  a.first = a.renderer->render(job.scene, a.info);
  return a;
}

}  // namespace

ActiveRenderer startRenderer(const RenderJob& job, const BackendChoice& choice) {
#ifdef FREP_HAVE_HFC
  // A model the analytic method cannot take is refused here, once: it is not a GPU failure,
  // so falling back to the CPU backend would only repeat the refusal.
  if (job.scene.method.method == Method::Analytic) {
    std::vector<double> a(job.scene.params.begin(), job.scene.params.end());
    a.resize(std::max<size_t>(a.size(), std::max(job.program.aDim, 1)), 0.0);
    hfc::MethodChoice c = hfc::chooseMethod(job.program, a, hfc::RayMethod::Analytic);
    if (!c.ok) throw AppError("--method analytic: " + c.reason);
  }
#endif
  std::string first = choice.backend == "auto" ? "gpu" : choice.backend;
  try {
    return start(first, job, choice);
  } catch (const AppError& e) {
    if (choice.backend != "auto") throw;
    std::cerr << "frep: warning: " << e.what() << "; using the CPU backend\n";
  } catch (const std::exception& e) {
    if (choice.backend != "auto") throw AppError(first + " backend: " + e.what());
    std::cerr << "frep: warning: GPU backend failed: " << e.what()
              << "\nfrep: warning: falling back to the CPU backend\n";
  }
  try {
    return start("cpu", job, choice);
  } catch (const AppError&) {
    throw;
  } catch (const std::exception& e) {
    throw AppError(std::string("cpu backend: ") + e.what());
  }
}

}  // namespace frep
