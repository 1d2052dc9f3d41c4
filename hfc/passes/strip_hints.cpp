// stripAnalysisHints: ZeroSetHint(a, b) -> a, so that DCE can drop the polynomial b from
// evaluation tapes; and prepareEvaluationTape, the non-strict tape pipeline.
#include <vector>

#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

bool stripAnalysisHints(Program& p) {
  std::vector<ValueId> repl = identityMap(p);
  bool changed = false;
  for (size_t i = 0; i < p.code.size(); ++i)
    if (p.code[i].op == Op::ZeroSetHint) {
      repl[i] = p.code[i].a;
      changed = true;
    }
  if (!changed) return false;
  std::vector<char> keep(p.code.size(), 1);
  for (size_t i = 0; i < p.code.size(); ++i)
    if (repl[i] != static_cast<ValueId>(i)) keep[i] = 0;
  compact(p, repl, keep);
  return true;
}

void prepareEvaluationTape(Program& p) {
  stripAnalysisHints(p);
  optimize(p);
  while (eliminateDeadCode(p, /*keepTraps=*/false)) {
  }
  optimize(p);
}

}  // namespace hfc
