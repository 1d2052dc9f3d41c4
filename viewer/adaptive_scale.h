// The adaptive resolution: while the view moves, the frame is rendered at a reduced scale
// chosen so that it takes about the target time; once input stops for a short while, the
// next frame is at full resolution.
#pragma once

namespace frep::viewer {

class AdaptiveScale {
 public:
  explicit AdaptiveScale(double targetMs = 33, double idleMs = 150)
      : targetMs_(targetMs), idleMs_(idleMs) {}

  // Learns from a finished frame rendered at `scale` in `ms`.
  void frameDone(double scale, double ms);
  // The scale for the next frame, given the time since the last input (ms).
  double next(double sinceInputMs) const;
  bool idle(double sinceInputMs) const { return sinceInputMs >= idleMs_; }

  void setTargetMs(double ms) { targetMs_ = ms; }
  double targetMs() const { return targetMs_; }
  // Eighths down to 1/8, then 1/16: the floor, for views whose 1/8 frame still misses the
  // target (a heavy model on a software GL rasteriser).
  static constexpr double kMinScale = 0.0625;

 private:
  double targetMs_, idleMs_;
  double msPerFullFrame_ = 0;  // learnt cost of a full-resolution frame (0: none yet)
};

}  // namespace frep::viewer
