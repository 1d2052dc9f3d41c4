// Unrolling of loops whose trip count is known at compile time (placeholder: no change).
#include "hfc/passes/passes.h"

namespace hfc {

bool unrollLoops(Program& p, int maxTripCount, int maxInstructions) { return false; }

}  // namespace hfc
