// The scale model: a frame's time grows with its pixel count, the square of the scale.
#include "viewer/adaptive_scale.h"

#include <algorithm>
#include <cmath>

namespace frep::viewer {

void AdaptiveScale::frameDone(double scale, double ms) {
  if (!(scale > 0) || !(ms >= 0)) return;
  const double full = ms / (scale * scale);
  // Smoothed, so one slow frame does not halve the picture.
  msPerFullFrame_ = msPerFullFrame_ > 0 ? 0.6 * msPerFullFrame_ + 0.4 * full : full;
}

double AdaptiveScale::next(double sinceInputMs) const {
  if (idle(sinceInputMs) || !(msPerFullFrame_ > 0)) return 1.0;
  const double s = std::sqrt(targetMs_ / msPerFullFrame_);
  // Quantised to eighths, so that small changes of the estimate do not change the texture.
  if (s < 0.125) return kMinScale;
  const double q = std::floor(std::min(s, 1.0) * 8) / 8;
  return std::max(q, 0.125);
}

}  // namespace frep::viewer
