// Choosing and making a renderer: the GPU backend (frep_gpu) or the CPU backend (frep_cpu).
// The default (auto) takes the GPU where the GL device is hardware and the CPU where the only
// GL is a software rasteriser (llvmpipe, softpipe, swrast), says which and why, and falls back
// to the CPU with a warning when the GPU fails.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "app/gpu_budget.h"
#include "app/render_job.h"
#include "gpu/context.h"
#include "render/renderer.h"

namespace frep {

enum class Backend { Auto, Gpu, Cpu };  // Auto: the GPU on hardware GL, else the CPU

const char* backendName(Backend b);  // "auto", "gpu", "cpu"

struct BackendChoice {
  Backend backend = Backend::Auto;
  gpu::ContextKind context = gpu::ContextKind::Auto;  // the GPU backend's GL context path
  bool reference = false;  // CPU reference mode (double precision, fine step)
  GpuBudget gpuBudget;     // the GPU backend's compile budget (--gpu-budget)
};

// Adds --context (the headless kinds only: auto, egl, egl-device, osmesa).
void addContextOption(CLI::App& cmd, gpu::ContextKind& context);
// Adds --backend, --context, --gpu-budget and --reference.
void addBackendOptions(CLI::App& cmd, BackendChoice& c);
// What --backend and --reference say together: --reference selects the CPU backend; with
// --backend gpu it is a UsageError.
BackendChoice resolveBackendChoice(BackendChoice c);

// What auto means here: the backend and a sentence saying why (e.g. "the GL device is
// llvmpipe (...), a software rasteriser"). A failed GL probe picks the CPU; `context`, when
// the GPU is picked, is the probed context for the GPU backend to render with.
struct AutoChoice {
  Backend backend = Backend::Cpu;
  std::string reason;
  std::unique_ptr<gpu::Context> context;
};
AutoChoice chooseAutoBackend(gpu::ContextKind context);

// Whether a GL_RENDERER string names a software rasteriser (llvmpipe, softpipe, swrast).
bool isSoftwareGl(const std::string& glRenderer);

// A renderer that has rendered its first frame (so shader or context failures are behind it).
struct ActiveRenderer {
  std::unique_ptr<gpu::Context> context;  // the auto probe's context the GPU renders with
  std::unique_ptr<Renderer> renderer;
  Backend backend = Backend::Gpu;  // Gpu or Cpu: the one that rendered
  Frame first;
  RenderInfo info;
  std::string why;  // with Backend::Auto: why this backend
};

// Makes the chosen backend and renders the first frame. With Backend::Auto a GPU failure
// prints a warning and the CPU backend is used. Throws AppError with the complete message.
ActiveRenderer startRenderer(const RenderJob& job, const BackendChoice& choice);

}  // namespace frep
