// The pass pipeline: run the passes to a fixed point (bounded number of rounds).
#include "hfc/passes/passes.h"

namespace hfc {

void optimize(Program& p) {
  for (int round = 0; round < 8; ++round) {
    bool changed = false;
    changed |= forwardStores(p);
    changed |= foldConstants(p);
    changed |= eliminateCommonSubexpressions(p);
    changed |= eliminateDeadCode(p);
    changed |= unrollLoops(p);
    changed |= convertIfs(p);
    changed |= capRunawayLoops(p);
    if (!changed) break;
  }
}

}  // namespace hfc
