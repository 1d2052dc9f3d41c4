// A block of grid cells and its split into halves: the unit of the coarse-to-fine passes
// over a grid (the sign grid's build, the automatic framing's search for the object).
#pragma once

#include <vector>

namespace hfc {

// The cells [lo[0], hi[0]) x [lo[1], hi[1]) x [lo[2], hi[2]).
struct CellBlock {
  int lo[3], hi[3];
};

// Appends the halves of b: every side longer than one cell split in two (up to 8 blocks).
inline void splitBlock(const CellBlock& b, std::vector<CellBlock>& out) {
  int mid[3], parts[3];
  for (int a = 0; a < 3; ++a) {
    parts[a] = b.hi[a] - b.lo[a] > 1 ? 2 : 1;
    mid[a] = (b.lo[a] + b.hi[a]) / 2;
  }
  for (int z = 0; z < parts[2]; ++z)
    for (int y = 0; y < parts[1]; ++y)
      for (int x = 0; x < parts[0]; ++x) {
        const int sel[3] = {x, y, z};
        CellBlock c;
        for (int a = 0; a < 3; ++a) {
          c.lo[a] = parts[a] == 1 ? b.lo[a] : (sel[a] ? mid[a] : b.lo[a]);
          c.hi[a] = parts[a] == 1 ? b.hi[a] : (sel[a] ? b.hi[a] : mid[a]);
        }
        out.push_back(c);
      }
}

}  // namespace hfc
