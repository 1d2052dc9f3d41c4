// Lowering: the resolved AST of the selected object -> IR (hfc::Builder). x is copied into
// X-role slots (space maps may rewrite it), s lives in S-role slots starting from 0, a[] reads
// are run-time parameters (or slots when a is passed by reference), calls of earlier objects
// are inlined with copied arguments and s copied back, library calls expand through the
// function table (hfc/lib/library.h). Bounded: inlining depth and program size are capped.
#pragma once

#include "hfc/front/ast.h"
#include "hfc/front/diagnostics.h"
#include "hfc/ir/ir.h"

namespace hfc {

struct LowerOptions {
  int loopCap = kDefaultLoopCap;
  size_t maxInstructions = 4000000;  // after inlining; larger models are rejected
  int maxCallDepth = 64;             // nested object calls
};

// Lowers object `objectIndex` of `m` into `out` (which must be empty). Errors go to `diags`;
// returns false when there was any.
bool lowerObject(const Module& m, int objectIndex, Program& out, DiagSink& diags,
                 const LowerOptions& opts = {});

}  // namespace hfc
