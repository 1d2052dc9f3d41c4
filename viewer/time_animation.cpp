// Advancing the animated parameter.
#include "viewer/time_animation.h"

#include <algorithm>
#include <cmath>

namespace frep::viewer {

bool TimeAnimation::advance(double dt) {
  if (!playing || !(hi > lo) || !(dt > 0)) return false;
  value += direction * speed * dt;
  if (loop) {
    if (value > hi) value = lo + std::fmod(value - lo, hi - lo);
  } else if (value > hi || value < lo) {
    direction = -direction;
    value = std::clamp(value, lo, hi);
  }
  return true;
}

void TimeAnimation::apply(std::vector<double>& params) const {
  if (param < 1) return;
  if (static_cast<int>(params.size()) < param) params.resize(param, 0.0);
  params[param - 1] = value;
}

}  // namespace frep::viewer
