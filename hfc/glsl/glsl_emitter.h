// GLSL 4.50 from the IR: the model's value, its attributes s[1..K] and its gradient (forward
// mode), as functions a shader pass includes. Parameters a[1..M] are the uniform array hf_a.
// The interval form (hf_interval) is emitted here too; the polynomial (analytic) form is added
// by the methods module.
#pragma once

#include <string>
#include <vector>

#include "hfc/ir/ir.h"

namespace hfc {

struct GlslOptions {
  int loopCap = kDefaultLoopCap;  // iteration cap compiled into every while loop
                                  // (kDefaultLoopCap: each loop's own cap from the IR)
  bool emitGradient = true;       // hf_gradient
  bool emitInterval = true;       // hf_interval
  // hf_value_d, hf_gradient_d and HF_DOUBLE_VALUE: f and its gradient in double, for the samples
  // whose float value is not finite (docs/ray_methods.md, "Float overflow"); only for models that
  // can leave float's range (hfc::mayLeaveFloatRange), since it adds a copy of the model to every
  // search.
  bool emitDouble = false;
};

// The emitted code defines (names are fixed; passes rely on them):
//   uniform float hf_a[HF_A_DIM];                 -- parameters (HF_A_DIM = max(aDim,1))
//   #define HF_A_DIM / HF_S_DIM
//   float hf_eval(vec3 p, out float s[HF_S_DIM]); -- f(p) and the attributes (one body)
//   float hf_value(vec3 p);                      -- f(p)
//   void  hf_attrs(vec3 p, out float s[HF_S_DIM]); -- s after evaluating at p (from zeros)
//   vec4  hf_gradient(vec3 p);                   -- (df/dx, df/dy, df/dz, f)
//   vec2  hf_interval(vec3 lo, vec3 hi);         -- enclosure [x, y] of f over the box
//   double hf_value_d(dvec3 p);                  -- f(p) in double (emitDouble; defines
//                                                   HF_DOUBLE_VALUE)
//   dvec4 hf_gradient_d(dvec3 p);                -- hf_gradient in double (emitDouble)
//   bool  hf_loop_cap_hit;                       -- global, set when a loop hit its cap
// Helpers are prefixed hf_; coordinates beyond x[3] read as 0.
struct GlslModel {
  std::string code;  // to be prepended (after #version) to a pass's source
  // lineMap[i] = .hf line that generated line i+1 of `code` (0: no source line)
  std::vector<int> lineMap;
  std::string file;  // the .hf file, for messages
};

GlslModel emitGlsl(const Program& p, const GlslOptions& opts = {});

// Rewrites a driver's shader info log so that line references into `code` (which starts at
// line `firstLine` of the full shader source) point at "file:line" of the .hf model.
std::string mapShaderLog(const GlslModel& m, const std::string& log, int firstLine);

}  // namespace hfc
