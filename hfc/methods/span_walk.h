// The sign grid's walk (SignGrid::searchSpans with two spans) for a packet of up to 16 rays
// at once, written without branches over the lanes so that the compiler turns one step of
// all the rays into a few vector instructions. Same spans, bit for bit, as one searchSpans
// call per ray. For packets whose rays go different ways (the secondary rays) it measured
// cheaper than tracing the skip proxy (cpu/skip_proxy.h) and than one scalar walk per ray,
// which stalls on every step.
#pragma once

#include <cstdint>
#include <vector>

#include "hfc/methods/sign_grid.h"

namespace hfc {

namespace span_walk {
struct WalkGrid;
struct WalkLanes;
}  // namespace span_walk

class SpanWalker {
 public:
  static constexpr int kLanes = 16;
  static constexpr int kSpans = 2;

  // The grid must outlive the walker. skip: Outside (entry searches) or Inside (exits).
  SpanWalker(const SignGrid& grid, CellSign skip);

  struct Rays {
    int n = 0;  // at most kLanes
    const float *ox, *oy, *oz, *dx, *dy, *dz, *t0, *t1;
  };
  // Ray i's spans into spans[i][0..3] and their count into nSpans[i] (searchSpans with
  // maxSpans = kSpans and stopLength).
  void walk(const Rays& rays, float (*spans)[2 * kSpans], int* nSpans, float stopLength = 0) const;
  // The instruction set of the step loop in use: "avx512", "avx2" or "generic".
  const char* isa() const { return isa_; }

  using WalkFn = void (*)(const span_walk::WalkGrid&, span_walk::WalkLanes&, int rounds);

 private:
  const SignGrid& grid_;
  CellSign skip_;
  // Per cell: the distance field (low byte) and, in bit 8, whether the cell is proven to
  // have the sign opposite to skip_ (the stopLength rule): one gather per step.
  std::vector<int32_t> table_;
  WalkFn walk_;
  const char* isa_;
};

}  // namespace hfc
