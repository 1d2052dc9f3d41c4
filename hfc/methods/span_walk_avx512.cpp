// SpanWalker's walk built for AVX512 (span_walk_step.h; chosen at run time in span_walk.cpp).
#include "hfc/methods/span_walk_step.h"

namespace hfc::span_walk {
void walkLanesAvx512(const WalkGrid& g, WalkLanes& lanes, int rounds) {
  walkLanes(g, lanes, rounds);
}
}  // namespace hfc::span_walk
