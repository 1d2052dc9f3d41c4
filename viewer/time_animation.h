// Time: one model parameter a[k] animated over a range at a speed, looping or bouncing,
// played and paused with Space or the panel (the metamorphosis model's t = a[1]).
#pragma once

#include <vector>

namespace frep::viewer {

struct TimeAnimation {
  int param = 1;  // k of a[k]
  double lo = 0, hi = 1;
  double speed = 0.25;  // range units per second
  bool loop = true;     // false: bounce between the ends
  bool playing = false;
  double value = 0;
  int direction = 1;

  // Advances by dt seconds while playing; true when the value moved.
  bool advance(double dt);
  // Writes the value into params (grown to hold a[param]).
  void apply(std::vector<double>& params) const;
};

}  // namespace frep::viewer
