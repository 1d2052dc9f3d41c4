// The CPU backend's front door: an Embree 3 ray tracer whose only geometry is the FRep model
// (one user geometry over the scene box). Same method semantics as the GPU path
// (docs/ray_methods.md), so the two agree pixel for pixel; `reference` switches to the
// double-precision point evaluator with a fine step, the accuracy yardstick.
#pragma once

#include <memory>

#include "hfc/ir/ir.h"
#include "render/renderer.h"

namespace frep::cpu {

struct CpuOptions {
  int threads = 0;         // rendering threads; 0 = all cores
  bool reference = false;  // double precision, step/8, tolerance 1e-7
};

// Throws frep::RenderError when Embree cannot be set up. The program is copied.
std::unique_ptr<frep::Renderer> makeCpuRenderer(const hfc::Program& program,
                                                const CpuOptions& opts = {});

}  // namespace frep::cpu

namespace frep {
using cpu::CpuOptions;
using cpu::makeCpuRenderer;
}  // namespace frep
