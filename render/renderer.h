// What every backend offers the frep command: render a Scene of a compiled model to a Frame.
// gpu/ and cpu/ each provide a factory (gpu/gpu_renderer.h, cpu/cpu_renderer.h).
#pragma once

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/frame.h"
#include "render/scene.h"

namespace frep {

struct RenderInfo {
  std::string device;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" or "CPU Embree 3.13.5, 2 threads"
  std::string methodUsed;    // approx | analytic | interval
  std::string methodReason;  // why (for --method auto, and refusals)
  double milliseconds = 0;   // wall time of the last render call
  long loopCapHits = 0;      // evaluations that stopped at the loop cap
  long stackOverflows = 0;   // interval method: full-stack events
  // Pixels whose colour had a NaN or inf channel, each such channel made 0
  // (makeColorFinite; docs/ray_methods.md "NaN: outside, and never in a pixel").
  long nonFiniteSamples = 0;
  // Texels of the scene's environment map that were NaN or inf and are read as 0, and the
  // map's file or folder (reported with the count).
  long environmentNonFinite = 0;
  std::string environmentPath;
  // Evaluator work of the frame (--stats): points evaluated, the ops their tapes ran (after
  // pruning), sign-grid cells and distinct pruned tapes (0 without pruning).
  long points = 0, ops = 0, cells = 0, tapes = 0;
  // The tape instructions the evaluations ran (value tapes, and gradient tapes where the
  // gradient was evaluated); of the points, those evaluated with their gradient (Newton
  // refinement, normals), and the instructions their gradient tapes ran: ops counts them at
  // their value tapes' length.
  long instructions = 0, gradientPoints = 0, gradientInstructions = 0;
  int evaluatorThreads = 0;  // the threads those evaluations ran on (0: not counted)
  // The GPU's pruned search counts no points: the ops per evaluated point its shader runs,
  // estimated from the prune masks (0: no estimate).
  double estimatedOpsPerPoint = 0;
};

// Thrown for failures a user should see (no GL context, shader compile error mapped to the
// .hf line, method not applicable): the message is complete and printable as is.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The last step of every backend's frame: a colour channel that is NaN or inf becomes 0.
// Returns the number of pixels changed.
inline long makeColorFinite(Frame& f) {
  long n = 0;
  for (size_t i = 0; i < f.pixels(); ++i) {
    bool bad = false;
    for (int k = 0; k < 3; ++k) {
      float& c = f.color[4 * i + k];
      if (!std::isfinite(c)) c = 0.0f, bad = true;
    }
    n += bad;
  }
  return n;
}

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Renders one frame; may be called repeatedly (for --frames) with the same scene.
  virtual Frame render(const Scene& scene, RenderInfo& info) = 0;
};

}  // namespace frep
