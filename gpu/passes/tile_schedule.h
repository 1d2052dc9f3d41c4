// The size of the GPU's tiles, from measured time: each pass draws the frame in tiles (scissor
// rects, one GL submission each, timed with a GL_TIME_ELAPSED query), and the next tile's side
// is chosen so that, at the cost per pixel measured so far, it takes about half the
// per-submission budget (real drivers kill a submission that runs for seconds; a budget of
// 50 ms also keeps a desktop responsive). Only scissor rects change, never the per-fragment
// work, so the image is the same bit for bit whatever the tiles.
#pragma once

#include <algorithm>
#include <cmath>

namespace frep::gpu {

class TileSchedule {
 public:
  // budgetMs <= 0: fixed tiles of `initial` pixels a side.
  TileSchedule(int initial, double budgetMs) : side_(initial), budgetMs_(budgetMs) {}

  // The side of the next tile.
  int side() const { return side_; }

  // A tile of `pixels` pixels took `ms`: the cost per pixel is updated (leaning to the higher
  // of the new and the old figure, so that a slow region shrinks the tiles at once and a fast
  // one grows them gradually) and the next side set to fit half the budget, within
  // [kMinSide, kMaxSide].
  void measured(long pixels, double ms) {
    if (budgetMs_ <= 0 || pixels <= 0) return;
    const double perPixel = ms / static_cast<double>(pixels);
    msPerPixel_ = msPerPixel_ <= 0 ? perPixel : std::max(perPixel, 0.5 * (msPerPixel_ + perPixel));
    if (msPerPixel_ <= 0) {
      side_ = kMaxSide;
      return;
    }
    const double s = std::sqrt(0.5 * budgetMs_ / msPerPixel_);
    side_ = static_cast<int>(
        std::clamp(s, static_cast<double>(kMinSide), static_cast<double>(kMaxSide)));
  }

  double msPerPixel() const { return msPerPixel_; }

  static constexpr int kMinSide = 8;
  static constexpr int kMaxSide = 4096;

 private:
  int side_;
  double budgetMs_;
  double msPerPixel_ = 0;
};

}  // namespace frep::gpu
