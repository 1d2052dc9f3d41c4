// SpanWalker: the cell table, the lanes' set-up, the rounds of steps (the variant for this
// processor) and the spans read back.
#include "hfc/methods/span_walk.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "hfc/batch/simd_variant.h"
#include "hfc/methods/span_walk_step.h"

namespace hfc {

namespace span_walk {
void walkLanesGeneric(const WalkGrid& g, WalkLanes& lanes, int rounds) {
  walkLanes(g, lanes, rounds);
}
}  // namespace span_walk

SpanWalker::SpanWalker(const SignGrid& grid, CellSign skip) : grid_(grid), skip_(skip) {
  // FREP_WALK_ISA=avx512|avx2|generic asks for a variant (tests)
  const SimdLevel level = chooseSimdLevel("FREP_WALK_ISA");
  walk_ = level == SimdLevel::Avx512 ? span_walk::walkLanesAvx512
          : level == SimdLevel::Avx2 ? span_walk::walkLanesAvx2
                                     : span_walk::walkLanesGeneric;
  isa_ = simdLevelName(level);
  if (grid.empty() || skip == CellSign::Unknown) return;
  const int* n = grid.dims();
  const size_t cells = static_cast<size_t>(n[0]) * n[1] * n[2];
  const uint8_t* dist = grid.distances(skip);
  table_.resize(cells);
  size_t c = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++c) {
        const bool opposite = static_cast<int8_t>(grid.at(i, j, k)) == -static_cast<int8_t>(skip);
        table_[c] = static_cast<int32_t>(dist[c]) | (opposite ? 256 : 0);
      }
}

void SpanWalker::walk(const Rays& rays, float (*spans)[2 * kSpans], int* nSpans,
                      float stopLength) const {
  const float* cell = grid_.cellSize();
  span_walk::WalkGrid g;
  for (int a = 0; a < 3; ++a) {
    g.lo[a] = grid_.lo()[a], g.cell[a] = cell[a], g.inv[a] = grid_.invCellSize()[a];
    g.dims[a] = grid_.dims()[a];
  }
  g.nudge = 1e-5f * std::min(cell[0], std::min(cell[1], cell[2]));
  g.stopLength = stopLength;
  g.table = table_.data();
  span_walk::WalkLanes L;
  int live = 0;
  for (int j = 0; j < kLanes; ++j) {
    const bool on = j < rays.n && rays.t0[j] <= rays.t1[j];
    const int s = j < rays.n ? j : 0;
    L.ox[j] = rays.ox[s], L.oy[j] = rays.oy[s], L.oz[j] = rays.oz[s];
    L.dx[j] = rays.dx[s], L.dy[j] = rays.dy[s], L.dz[j] = rays.dz[s];
    L.ix[j] = 1.0f / L.dx[j], L.iy[j] = 1.0f / L.dy[j], L.iz[j] = 1.0f / L.dz[j];
    L.t[j] = rays.t0[s], L.t1[j] = rays.t1[s];
    L.s0a[j] = L.s0b[j] = L.s1a[j] = L.s1b[j] = 0;
    L.n[j] = 0, L.open[j] = 0;
    L.live[j] = on && !table_.empty() ? 1 : 0;
    live += L.live[j];
  }
  const int guard = 4 * (g.dims[0] + g.dims[1] + g.dims[2]) + 16;
  if (live > 0) walk_(g, L, guard);
  for (int j = 0; j < rays.n; ++j) {
    float* sp = spans[j];
    if (!(rays.t0[j] <= rays.t1[j])) {
      nSpans[j] = 0;
      continue;
    }
    if (table_.empty()) {  // no grid, or nothing to skip: search it all
      sp[0] = rays.t0[j], sp[1] = rays.t1[j], nSpans[j] = 1;
      continue;
    }
    int n = L.n[j];
    sp[0] = L.s0a[j], sp[1] = L.s0b[j], sp[2] = L.s1a[j], sp[3] = L.s1b[j];
    if (L.live[j]) {  // past the guard (rounding kept it from progressing): search the rest
      if (n == 0 || !L.open[j]) {
        if (n == kSpans) --n;
        sp[2 * n] = L.t[j], ++n;
      }
      sp[2 * n - 1] = rays.t1[j];
    }
    nSpans[j] = n;
  }
}

}  // namespace hfc
