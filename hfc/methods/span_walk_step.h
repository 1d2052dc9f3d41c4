// SpanWalker's inner loop (span_walk.h): the lanes' walk state in structure-of-arrays form and
// one branch-free step of every lane, each expression the one SignGrid::searchSpans evaluates,
// in the same order. Included by one file per instruction set (span_walk_avx512.cpp, ...),
// each built without floating-point contraction, so every variant gives the same spans.
#pragma once

#include <cmath>
#include <cstdint>

namespace hfc::span_walk {

constexpr int kWalkLanes = 16, kWalkSpans = 2;

struct WalkLanes {
  float ox[kWalkLanes], oy[kWalkLanes], oz[kWalkLanes];
  float dx[kWalkLanes], dy[kWalkLanes], dz[kWalkLanes];
  float ix[kWalkLanes], iy[kWalkLanes], iz[kWalkLanes];
  float t[kWalkLanes], t1[kWalkLanes];
  float s0a[kWalkLanes], s0b[kWalkLanes], s1a[kWalkLanes], s1b[kWalkLanes];
  int n[kWalkLanes], open[kWalkLanes], live[kWalkLanes];
};

struct WalkGrid {
  float lo[3], cell[3], inv[3], nudge, stopLength;
  int dims[3];
  const int32_t* table;
};

static inline float minf(float a, float b) { return b < a ? b : a; }  // std::min
static inline int clampi(int v, int lo, int hi) { return v < lo ? lo : (hi < v ? hi : v); }

// The exit parameter of the cube of cells within r of cell c along one axis (searchSpans'
// slab), or tExit where the ray is parallel to the axis.
static inline float slab(float o, float d, float inv, float lo, float cell, int c, int r,
                         float tExit) {
  const float up = (lo + static_cast<float>(c + r + 1) * cell - o) * inv;
  const float down = (lo + static_cast<float>(c - r) * cell - o) * inv;
  return d > 0 ? up : (d < 0 ? down : tExit);
}

// One step of every live lane; returns how many are still live.
static inline int stepLanes(const WalkGrid& grid, WalkLanes& L) {
  // the grid in locals (so the compiler knows the lanes' stores cannot change it)
  const WalkGrid g = grid;
  const int32_t* __restrict table = grid.table;
  int live = 0;
  for (int j = 0; j < kWalkLanes; ++j) {
    const float t = L.t[j], t1 = L.t1[j];
    const float tq = t + g.nudge + 4e-7f * std::fabs(t);
    const int cx =
        clampi(static_cast<int>(std::floor((L.ox[j] + tq * L.dx[j] - g.lo[0]) * g.inv[0])), 0,
               g.dims[0] - 1);
    const int cy =
        clampi(static_cast<int>(std::floor((L.oy[j] + tq * L.dy[j] - g.lo[1]) * g.inv[1])), 0,
               g.dims[1] - 1);
    const int cz =
        clampi(static_cast<int>(std::floor((L.oz[j] + tq * L.dz[j] - g.lo[2]) * g.inv[2])), 0,
               g.dims[2] - 1);
    const int v = table[(cz * g.dims[1] + cy) * g.dims[0] + cx];
    const int dc = v & 255;
    const int r = dc > 0 ? dc - 1 : 0;
    float tExit = t1;
    tExit = minf(tExit, slab(L.ox[j], L.dx[j], L.ix[j], g.lo[0], g.cell[0], cx, r, tExit));
    tExit = minf(tExit, slab(L.oy[j], L.dy[j], L.iy[j], g.lo[1], g.cell[1], cy, r, tExit));
    tExit = minf(tExit, slab(L.oz[j], L.dz[j], L.iz[j], g.lo[2], g.cell[2], cz, r, tExit));
    tExit = tExit > t ? tExit : minf(tq, t1);
    // the span bookkeeping of searchSpans, as selects on 0/1 integers
    const int on = L.live[j];
    const int here = dc == 0 ? 1 : 0;
    const int n = L.n[j], open = L.open[j];
    const int extend = on & here & open;
    const int fresh = on & here & (open ^ 1);
    const int full = fresh & (n == kWalkSpans ? 1 : 0);
    const int start = fresh & (n < kWalkSpans ? 1 : 0);
    const int end0 = (extend & (n == 1 ? 1 : 0)) | (start & (n == 0 ? 1 : 0));
    const int end1 = (extend & (n == 2 ? 1 : 0)) | (start & (n == 1 ? 1 : 0));
    L.s0b[j] = end0 ? tExit : L.s0b[j];
    L.s1b[j] = full ? t1 : (end1 ? tExit : L.s1b[j]);
    L.s0a[j] = (start & (n == 0 ? 1 : 0)) ? t : L.s0a[j];
    L.s1a[j] = (start & (n == 1 ? 1 : 0)) ? t : L.s1a[j];
    L.n[j] = n + start;
    L.open[j] = on ? here : open;
    const int stop =
        (g.stopLength > 0 ? 1 : 0) & here & ((v >> 8) & 1) & (tExit - t >= g.stopLength ? 1 : 0);
    const int done = full | (tExit >= t1 ? 1 : 0) | stop;
    L.t[j] = on ? tExit : t;
    L.live[j] = on & (done ^ 1);
    live += L.live[j];
  }
  return live;
}

// Up to `rounds` steps (fewer once no lane is live) on a local copy of the lanes: the
// compiler vectorises the step only on an object it sees whole.
static inline void walkLanes(const WalkGrid& g, WalkLanes& lanes, int rounds) {
  WalkLanes L = lanes;
  for (int r = 0; r < rounds && stepLanes(g, L) > 0; ++r) {
  }
  lanes = L;
}

// The variants (span_walk_avx512.cpp, span_walk_avx2.cpp, span_walk.cpp).
void walkLanesAvx512(const WalkGrid& g, WalkLanes& lanes, int rounds);
void walkLanesAvx2(const WalkGrid& g, WalkLanes& lanes, int rounds);
void walkLanesGeneric(const WalkGrid& g, WalkLanes& lanes, int rounds);

}  // namespace hfc::span_walk
