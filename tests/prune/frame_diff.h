// How two renders of one view differ, pixel by pixel: the counts the pruning tests hold to the
// bar of docs/ray_methods.md ("Tape pruning per cell"): the same hit mask, depths within 1e-6
// relative, normals within 0.01 degrees, the same 8-bit colour; and the search's steps.
#pragma once

#include <algorithm>
#include <cmath>

#include "render/frame.h"

namespace frep::test {

struct FrameDiff {
  long hits = 0, maskDiffs = 0, stepDiffs = 0, depthDiffs = 0, normalDiffs = 0, colourDiffs = 0;
  double maxDepthRel = 0, maxAngleDeg = 0, maxColour = 0;
};

inline FrameDiff diffFrames(const Frame& a, const Frame& b) {
  FrameDiff d;
  for (size_t i = 0; i < a.pixels(); ++i) {
    d.hits += a.hit[i] != 0.0f;
    d.stepDiffs += a.steps[i] != b.steps[i];
    if (a.hit[i] != b.hit[i]) {
      ++d.maskDiffs;
      continue;
    }
    if (a.hit[i] != 0.0f) {
      const double rel = std::fabs(double(a.depth[i]) - b.depth[i]) / std::fabs(double(a.depth[i]));
      d.maxDepthRel = std::max(d.maxDepthRel, rel);
      d.depthDiffs += rel > 1e-6;
      double x[3], y[3];
      for (int k = 0; k < 3; ++k) x[k] = a.normal[3 * i + k], y[k] = b.normal[3 * i + k];
      // atan2 of |x cross y| and x . y: accurate for the tiny angles the bar is about.
      const double cx = x[1] * y[2] - x[2] * y[1], cy = x[2] * y[0] - x[0] * y[2],
                   cz = x[0] * y[1] - x[1] * y[0];
      const double deg = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz),
                                    x[0] * y[0] + x[1] * y[1] + x[2] * y[2]) *
                         180.0 / M_PI;
      d.maxAngleDeg = std::max(d.maxAngleDeg, deg);
      d.normalDiffs += deg > 0.01;
    }
    for (int k = 0; k < 4; ++k) {
      const double c = std::fabs(a.color[4 * i + k] - b.color[4 * i + k]);
      d.maxColour = std::max(d.maxColour, c);
      d.colourDiffs += c > 1.0 / 1024;  // the same 8-bit colour, with room for rounding
    }
  }
  return d;
}

}  // namespace frep::test
