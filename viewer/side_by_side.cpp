// Two frames' rows laid next to each other, layer by layer.
#include "viewer/side_by_side.h"

#include <algorithm>

namespace frep::viewer {

namespace {

// Row y of one layer (k values a pixel) of `from` into the left or right half of `to`.
void copyRow(const std::vector<float>& from, std::vector<float>& to, int width, int y, int k,
             bool right) {
  const size_t src = static_cast<size_t>(y) * width * k;
  const size_t dst = (static_cast<size_t>(y) * 2 * width + (right ? width : 0)) * k;
  std::copy(from.begin() + src, from.begin() + src + static_cast<size_t>(width) * k,
            to.begin() + dst);
}

}  // namespace

Frame sideBySide(const Frame& a, const Frame& b) {
  Frame both;
  both.resize(2 * a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int side = 0; side < 2; ++side) {
      const Frame& f = side ? b : a;
      copyRow(f.color, both.color, a.width, y, 4, side);
      copyRow(f.depth, both.depth, a.width, y, 1, side);
      copyRow(f.normal, both.normal, a.width, y, 3, side);
      copyRow(f.hit, both.hit, a.width, y, 1, side);
      copyRow(f.steps, both.steps, a.width, y, 1, side);
    }
  return both;
}

}  // namespace frep::viewer
