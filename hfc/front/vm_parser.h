// The second front end: the `.vm` format of the min/max SDF benchmark models (one op per
// line, `_ID OPCODE ARG...`, `#` comment lines, the last op is the result). It lowers
// straight into the IR: the SDF convention (negative inside) is negated into HyperFun's
// (f >= 0 inside), and a 2-D model (no var-z) is intersected with a thin slab |z| <= h.
#pragma once

#include <string>

#include "hfc/front/diagnostics.h"
#include "hfc/front/source.h"
#include "hfc/ir/ir.h"

namespace hfc {

struct VmOptions {
  double slabHalfThickness = 0.05;  // h of the slab a 2-D model is intersected with
};

struct VmInfo {
  int ops = 0;        // op lines read (the model's own size, before optimisation)
  bool twoD = false;  // no var-z: intersected with the slab
};

// Lowers the text into `out` (any previous contents replaced). Errors (unknown opcode, bad
// or undefined operand, redefined id, wrong operand count, empty model) go to `diags` at
// their line and column; returns false when there was any.
bool lowerVm(const SourceText& src, DiagSink& diags, Program& out, VmInfo* info = nullptr,
             const VmOptions& opts = {});

// True when the path names a .vm model (by its extension).
bool isVmPath(const std::string& path);

}  // namespace hfc
