// Helpers shared by the passes: operand replacement with instruction removal and
// renumbering (compaction), region scanning, and the "may trap" test that keeps strict
// point-mode errors alive.
#pragma once

#include <vector>

#include "hfc/ir/ir.h"

namespace hfc::passes {

// Applies the replacement map (value -> earlier value, identity when repl[v] == v) to every
// operand and to Program::result, drops instructions with keep[i] == false and renumbers.
// Every replacement target and every operand of a kept instruction must be kept.
void compact(Program& p, std::vector<ValueId>& repl, const std::vector<char>& keep);

// Identity replacement map and all-true keep vector for p.
std::vector<ValueId> identityMap(const Program& p);

// Index of the matching EndIf/EndLoop of the If/Loop at `start` (Else is skipped over).
int regionEnd(const Program& p, int start);

// True when evaluating the instruction can raise a point-mode run-time error (division,
// '^', sqrt, log, tan, asin/acos, loads of possibly uninitialised slots, indexing) given what
// is known about its operands (constants, non-negative values).
bool mayTrap(const Program& p, int i);

// Operand list of an instruction (value operands only).
inline int operandCount(const Instr& in) { return opInfo(in.op).arity; }
inline ValueId& operand(Instr& in, int k) { return k == 0 ? in.a : (k == 1 ? in.b : in.c); }
inline ValueId operand(const Instr& in, int k) { return k == 0 ? in.a : (k == 1 ? in.b : in.c); }

inline bool isConst(const Program& p, ValueId v) { return v >= 0 && p.code[v].op == Op::Const; }

}  // namespace hfc::passes
