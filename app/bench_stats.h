// Order statistics of benchmark samples (median, p10, p90 of frame times; p99 of per-pixel
// errors) and the timing loop: warm-up frames, then N timed frames of one renderer.
#pragma once

#include <vector>

#include "render/renderer.h"
#include "render/scene.h"

namespace frep {

// The q-quantile (0..1) of the samples, linear between order statistics; NaN when empty.
double quantile(std::vector<double> samples, double q);

struct Spread {
  double median = 0, p10 = 0, p90 = 0;
};
Spread spreadOf(const std::vector<double>& samples);

struct Timing {
  std::vector<double> ms;  // the timed frames' times (RenderInfo::milliseconds, else wall)
  Frame last;              // the last frame rendered
  RenderInfo info;         // its info
};

// Renders `warmups` frames untimed, then `frames` timed ones. Throws what the renderer does.
Timing timeFrames(Renderer& r, const Scene& scene, int warmups, int frames);

}  // namespace frep
