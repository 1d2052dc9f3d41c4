// Hand-built IR programs (hfc::Builder) for the GLSL tests: each stands for a HyperFun model
// and carries .hf line numbers so that the line map can be checked.
#pragma once

#include <string>
#include <vector>

#include "hfc/ir/ir.h"

namespace glsltest {

struct TestProgram {
  std::string name;  // golden file stem
  hfc::Program program;
  std::vector<double> params;  // a[1..]
};

// sphere: a[1]^2 - x^2 - y^2 - z^2 with s[1..3] set from the point.
TestProgram sphereProgram();
// csg: R-function union/intersection/subtraction of primitives with transcendental terms.
TestProgram csgProgram();
// control: local arrays with dynamic indexing, if/else, a while loop, select.
TestProgram controlProgram();
// allops: every pure op of ops.def on in-domain arguments, summed.
TestProgram allOpsProgram();
// a loop that never ends (the cap stops it).
TestProgram endlessProgram();

std::vector<TestProgram> allPrograms();

}  // namespace glsltest
