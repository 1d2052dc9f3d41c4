// Matching brackets of the structured control flow, computed once per Program and shared by
// the evaluators: for If the index of its Else (or EndIf), for Else its EndIf, for LoopTest
// its EndLoop, for EndLoop its Loop, for Loop its EndLoop.
#pragma once

#include <vector>

#include "hfc/ir/ir.h"

namespace hfc {

struct ControlMap {
  std::vector<int> match;                  // per instruction; -1 for non-control ops
  std::vector<int> endIf;                  // for If: its EndIf (also when there is an Else)
  std::vector<unsigned char> arity;        // value operands per instruction (opInfo().arity)
  std::vector<unsigned char> initialInit;  // per slot: 1 for S slots (start at 0, initialised)
  explicit ControlMap(const Program& p);
};

// The cap of the loop opened at `loopIndex`: Loop.ia when positive, else Program::loopCap.
inline int loopCapOf(const Program& p, int loopIndex) {
  int cap = p.code[loopIndex].ia;
  return cap > 0 ? cap : p.loopCap;
}

}  // namespace hfc
