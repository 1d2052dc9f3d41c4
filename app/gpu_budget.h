// The GPU backend's compile budget. A model's shaders can take the driver's compiler minutes
// and gigabytes (deep expression trees, long unrolled loops), so the GPU renderer runs on a
// thread of its own: the first frame, which compiles the shaders, must finish within a time
// budget, else that thread is abandoned (still compiling) and the GPU counts as failed. Every
// later frame runs on the same thread, since a GL context belongs to one thread. Before
// that, GLSL over a size budget is refused without compiling it.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "render/renderer.h"

namespace frep {

struct GpuBudget {
  double compileSeconds = 30;            // wall time of the first GPU frame (context + compile)
  size_t glslBytes = size_t{512} << 10;  // the model's generated GLSL (all its forms)
};

// Throws RenderError "the model's GLSL is N KiB, over the GPU budget of M KiB" when glslBytes
// (the size of hfc::emitGlsl's code) is over the budget.
void checkGlslSize(size_t glslBytes, const GpuBudget& budget);

// Runs make() and the first render(scene) on a new thread and waits up to
// budget.compileSeconds. Returns the renderer (whose later frames run on that thread) with
// the first frame and its info; throws what make or render threw, or RenderError "the GPU
// shader compile took longer than the budget of S s" when the wait runs out.
std::unique_ptr<Renderer> startGpuWithinBudget(std::function<std::unique_ptr<Renderer>()> make,
                                               const Scene& scene, const GpuBudget& budget,
                                               Frame& first, RenderInfo& info);

// Whether a GPU thread was abandoned: the process must then end with _exit, since the
// driver's exit handlers would run under the thread still compiling.
bool gpuThreadAbandoned();

}  // namespace frep
