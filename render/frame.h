// The per-pixel result of a render, the same on every backend: colour plus the layers that
// validation compares (hit mask, depth, normal, step count). Rows are top-down.
#pragma once

#include <vector>

namespace frep {

struct Frame {
  int width = 0, height = 0;
  std::vector<float> color;   // RGBA, 4 per pixel, linear 0..1
  std::vector<float> depth;   // ray parameter t of the first hit (world units); +inf on miss
  std::vector<float> normal;  // unit normal, 3 per pixel; 0 on miss
  std::vector<float> hit;     // 1 hit, 0 miss
  std::vector<float> steps;   // root-search steps (sign-search steps / interval pops)

  void resize(int w, int h) {
    width = w;
    height = h;
    size_t n = static_cast<size_t>(w) * h;
    color.assign(4 * n, 0.f);
    depth.assign(n, 0.f);
    normal.assign(3 * n, 0.f);
    hit.assign(n, 0.f);
    steps.assign(n, 0.f);
  }
  size_t pixels() const { return static_cast<size_t>(width) * height; }
};

}  // namespace frep
