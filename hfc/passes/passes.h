// The optimisation passes over the IR. Each keeps verifyProgram() valid and preserves the
// point-mode semantics (value, attributes and every run-time error that the reference would
// report on an evaluated path), except that dead-code elimination may drop an unused value
// whose evaluation would have raised an error (see docs/ops.md, "Passes").
#pragma once

#include "hfc/ir/ir.h"

namespace hfc {

// The standard pipeline: forwarding/promotion, folding, CSE, DCE, bounded unrolling of loops
// with a compile-time trip count, if-conversion of small branches and runaway loops capped at
// once, iterated to a fixed point. Keeps ZeroSetHint intact.
void optimize(Program& p);

// Individual passes (each returns true when it changed the program).
bool forwardStores(Program& p);  // store-to-load forwarding / slot promotion to SSA
bool foldConstants(Program& p);  // constant folding and algebraic simplification
bool eliminateCommonSubexpressions(Program& p);
// keepTraps: an unused value whose evaluation may raise a point-mode error is kept (strict,
// what optimize() does); false drops it too (for evaluation tapes that do not report errors).
bool eliminateDeadCode(Program& p, bool keepTraps = true);
bool unrollLoops(Program& p, int maxTripCount = 64, int maxInstructions = 20000);
// Small If regions of non-trapping pure ops and stores -> Select (straight-line code).
bool convertIfs(Program& p, int maxOps = 24);
// While loops proven to run to their cap whenever entered with a true test (an invariant
// condition, or a counter that cannot reach its bound within the cap) -> capped at once
// (kLoopCappedAtOnce, body removed): the same result and loop-cap status at O(1) cost.
bool capRunawayLoops(Program& p);

// For evaluation tapes only: replaces ZeroSetHint(a, b) by a (then DCE drops b). The analytic
// recogniser needs the hint, so optimize() never calls this.
bool stripAnalysisHints(Program& p);

// For non-strict evaluation tapes (batch, GLSL): stripAnalysisHints, then DCE without
// keeping unused trapping values, then the standard pipeline again.
void prepareEvaluationTape(Program& p);

}  // namespace hfc
