// writeContactSheet: tiles copied into one frame with a 2-pixel grey gap, then writePng.
#include "app/bench_contact_sheet.h"

#include <cmath>
#include <stdexcept>

#include "image/image_io.h"

namespace frep {

void writeContactSheet(const std::vector<std::optional<Frame>>& tiles, int width, int height,
                       const std::string& path) {
  const int gap = 2;
  int n = static_cast<int>(tiles.size());
  Frame sheet;
  sheet.resize(n * width + (n - 1) * gap, height);
  for (size_t i = 0; i < sheet.pixels(); ++i)
    for (int k = 0; k < 3; ++k) sheet.color[4 * i + k] = 0.5f;
  for (int t = 0; t < n; ++t) {
    const std::optional<Frame>& f = tiles[t];
    if (f && (f->width != width || f->height != height))
      throw std::invalid_argument("contact sheet tile of another size");
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        size_t d = static_cast<size_t>(y) * sheet.width + t * (width + gap) + x;
        size_t s = static_cast<size_t>(y) * width + x;
        bool bad = false;  // a NaN or infinite colour shows as bright magenta
        for (int k = 0; k < 3 && f; ++k) bad = bad || !std::isfinite(f->color[4 * s + k]);
        for (int k = 0; k < 3; ++k) {
          float v = f ? f->color[4 * s + k] : (k == 0 ? 0.25f : 0.05f);
          sheet.color[4 * d + k] = bad ? (k == 1 ? 0.f : 1.f) : v;
        }
        sheet.color[4 * d + 3] = 1;
      }
  }
  writePng(sheet, path);
}

}  // namespace frep
