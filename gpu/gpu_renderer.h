// The GPU backend of frep::Renderer: the model as GLSL (hfc::emitGlsl), a GL 4.5 context chosen
// at run time (gpu/context.h) and the pass chain of the paper's Figure 2 (gpu/passes/).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "gpu/context.h"
#include "hfc/glsl/glsl_emitter.h"
#include "hfc/ir/ir.h"
#include "render/renderer.h"

namespace frep {

struct GpuOptions {
  gpu::ContextKind context = gpu::ContextKind::Auto;
  int tileSize = 128;  // tile edge in pixels (the first tile's when adaptive); <= 0: one draw
  // Adaptive tiles (gpu/passes/tile_schedule.h): each GL submission is timed and the tile size
  // chosen so that none takes much over this many ms; <= 0: fixed tiles of tileSize.
  double submitBudgetMs = 50;
  // Render with this (current-able) context instead of making one, e.g. the viewer's window.
  gpu::Context* externalContext = nullptr;
  // The pruned search's choice bits (docs/ray_methods.md, "Tape pruning per cell", GPU): -1
  // the model's own choice (gpu::PrunedSearch::guardsFor), N >= 0 that many guards (tests).
  int pruneGuards = -1;
  // Test hook: edits the emitted GLSL before it is compiled (e.g. to inject a failure).
  std::function<void(hfc::GlslModel&)> glslHook;
};

// Throws RenderError (no GL context; shader compile failure mapped to the .hf line).
std::unique_ptr<Renderer> makeGpuRenderer(const hfc::Program& program, const std::string& modelFile,
                                          const GpuOptions& opts = {});

// The same from GLSL already emitted (hfc::GlslModel, with HF_S_DIM = max(sDim, 1)).
std::unique_ptr<Renderer> makeGpuRendererFromGlsl(const hfc::GlslModel& model,
                                                  const GpuOptions& opts = {});

// Bytes of texture memory per pixel the primary-ray chain uses (ray data plus colour).
size_t gpuBytesPerPixel();
// The same for the chain this scene runs (secondary rays: 16 more per shadow, reflection and
// refraction pass; 96 with all three).
size_t gpuBytesPerPixel(const Scene& scene);

}  // namespace frep
