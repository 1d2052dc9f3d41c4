// Choosing and making a renderer: GPU (frep_gpu) or CPU (frep_cpu), each compiled in only when
// its target exists. The default tries the GPU and falls back to the CPU with a warning.
#pragma once

#include <memory>
#include <string>

#include "frep/app/options.h"
#include "frep/app/render_job.h"
#include "frep/scene/renderer.h"

namespace frep {

struct BackendChoice {
  std::string backend = "auto";  // auto (GPU, falling back to CPU) | gpu | cpu
  std::string context = "auto";  // GPU context path: auto | egl | egl-device | osmesa
  bool reference = false;        // CPU reference mode (double precision, fine step)
};

// Adds --backend --context --reference; reads them back (UsageError on bad values).
void addBackendOptions(OptionSpec& spec);
BackendChoice backendChoice(const Args& args);

bool backendBuilt(const std::string& name);  // "gpu" or "cpu"

// A renderer that has rendered its first frame (so shader or context failures are behind it).
struct ActiveRenderer {
  std::unique_ptr<Renderer> renderer;
  std::string backend;  // "gpu" or "cpu"
  Frame first;
  RenderInfo info;
};

// Makes the chosen backend (name: gpu or cpu) and renders the first frame. With
// choice.backend == "auto" a GPU failure prints a warning and the CPU backend is used.
// Throws AppError with the complete message.
ActiveRenderer startRenderer(const RenderJob& job, const BackendChoice& choice);

}  // namespace frep
