// The accuracy measures of a frame against the reference frame of the same view: interior
// hit-mask errors (missed and extra hits off the silhouettes, as frep compare classifies
// them), depth relative error p99 and max, normal angle p99, colour error p99, and the frame's
// NaN and infinite pixels.
#pragma once

#include <cstddef>

#include "render/frame.h"

namespace frep {

struct ErrorStats {
  long pixels = 0, refHits = 0, hits = 0;
  long missedInterior = 0;  // the reference hits, the frame does not, off the silhouette
  long extraInterior = 0;   // the frame hits, the reference does not, off the silhouette
  long maskSilhouette = 0;  // disagreements on a silhouette (either way)
  double depthRelP99 = 0, depthRelMax = 0;  // over pixels both hit; non-finite counts as inf
  double normalDegP99 = 0;
  double colorP99 = 0;                // largest |R, G or B difference| per pixel, over all pixels
  long nanPixels = 0, infPixels = 0;  // of the frame: see countNonFinite
  double interiorMaskShare() const {
    return pixels ? double(missedInterior + extraInterior) / double(pixels) : 0.0;
  }
};

// Throws std::invalid_argument when the sizes differ.
ErrorStats errorsAgainst(const Frame& f, const Frame& ref);

// Pixels with a NaN (resp. an infinity and no NaN) in the colour, the hit layer, or, on a hit
// pixel, the depth or the normal (a miss pixel's depth is +inf by definition).
void countNonFinite(const Frame& f, long& nanPixels, long& infPixels);

}  // namespace frep
