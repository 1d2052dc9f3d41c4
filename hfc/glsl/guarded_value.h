// The guarded variant of the GLSL value form: hf_value_guarded(p, m), f(p) as hf_value
// computes it, except that each guarded node (a min, max, R-function or Select) reads a
// 2-bit choice from the mask words m and, where one operand survives, takes that operand and
// leaves the other one's exclusive subtree unevaluated (it sits in a branch of its own). The
// mask comes from hfc::PruneMask (hfc/methods/prune_mask.h) per sign-grid cell.
#pragma once

#include <string>
#include <vector>

#include "hfc/ir/ir.h"

namespace hfc {

// Whether the guarded form can be emitted for the program: no If or Loop regions (their code
// stays as written and nothing inside them is prunable).
bool guardedValueApplies(const Program& p);

// The GLSL function
//   float hf_value_guarded(vec3 p, uvec3 m);
// to be appended to emitGlsl's code (it uses its prelude and uniforms). guards[g] is the
// instruction index of guard g; its choice is bits 2 (g % 16) .. +1 of m[g / 16]: 0 both
// operands (the node as written), 1 operand a, 2 operand b, 3 operand c (a Select's else).
// At most 48 guards. The value with m = 0 is hf_value's, op for op.
std::string emitGuardedValue(const Program& p, const std::vector<int>& guards);

// The ops a guarded evaluation runs at least (those of no branch) and at most (all of them),
// counted as TapePruner::opCount does: what the guards can save at best.
struct GuardedOps {
  int unguarded = 0, total = 0;
};
GuardedOps guardedOps(const Program& p, const std::vector<int>& guards);

}  // namespace hfc
