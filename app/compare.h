// Per-pixel comparison of two renders through their layers (hit mask, depth, normal, colour):
// the logic behind `frep compare` and `frep validate`, callable from tests.
#pragma once

#include <string>

#include "render/frame.h"

namespace frep {

struct CompareThresholds {
  double maxMaskFrac = 0.001;      // hit-mask disagreements: share of all pixels
  bool maskOnlySilhouette = true;  // ... and every one of them on a silhouette
  double maxDepthRel = 1e-4;       // depth relative error bound ...
  double depthFrac = 0.999;        // ... met on this share of pixels both images hit
  double maxNormalDeg = 1.0;       // normal angle bound (degrees) ...
  double normalFrac = 0.99;        // ... met on this share of pixels both images hit
  double maxColor = 0.05;          // colour: largest |difference| of R, G or B ...
  double colorFrac = 0.99;         // ... met on this share of all pixels
};

// The worst pixel of one measure.
struct Worst {
  double value = 0;
  int x = -1, y = -1;
};

struct CompareResult {
  int width = 0, height = 0;
  long pixels = 0, bothHit = 0;
  long maskDiff = 0, maskDiffSilhouette = 0;  // disagreements; those on a silhouette
  Worst maskInterior;                         // one disagreement off the silhouette (if any)
  long depthOver = 0, normalOver = 0, colorOver = 0;
  long nonFinite = 0;  // hit pixels with non-finite depth or normal in either image
  Worst depth, normal, color;
  bool maskOk = true, depthOk = true, normalOk = true, colorOk = true;
  bool pass() const { return maskOk && depthOk && normalOk && colorOk; }
};

// Throws std::invalid_argument when the sizes differ.
CompareResult compareFrames(const Frame& a, const Frame& b, const CompareThresholds& t = {});

// The human-readable report: one line per measure, then PASS/FAIL.
std::string formatReport(const CompareResult& r, const CompareThresholds& t);

// A diff picture (colour layer only): mask disagreements on a silhouette yellow, elsewhere
// red; depth over threshold blue; normal over threshold green; colour over threshold magenta;
// agreeing pixels a dimmed grey copy of image A.
Frame diffImage(const Frame& a, const Frame& b, const CompareThresholds& t = {});

}  // namespace frep
