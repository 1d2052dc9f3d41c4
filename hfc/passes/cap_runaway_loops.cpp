// Runaway loops capped at once: a while loop proven to run to its cap whenever its first test
// is true is marked kLoopCappedAtOnce and its body removed, so every evaluator reaches the cap
// at that first true test (the same no-value result and the same loop-cap status as running
// the cap's iterations) at the cost of one test. Two proofs:
//  (a) invariant condition: the condition reads no slot the loop stores (and nothing else that
//      changes between tests), so once true it stays true;
//  (b) counted loop: the condition compares a slot with a constant, the slot is set to an
//      integer constant before the loop and stepped by an integer constant once per iteration
//      at the body's top level, and the comparison still holds after `cap` steps, in double as
//      in float (the values stay integers below 2^24, exact in both).
// The body must be unable to raise a point-mode error (no strict op, index or possibly
// uninitialised load, no nested loop), since running it could have ended the evaluation with
// a domain error before the cap; so must the test part wherever it is not invariant.
#include <cmath>
#include <vector>

#include "hfc/eval/hf_math.h"
#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

namespace {

struct LoopShape {
  int start = -1, test = -1, end = -1;
};

bool isRegionOp(Op op) {
  return op == Op::If || op == Op::Else || op == Op::EndIf || op == Op::Loop ||
         op == Op::LoopTest || op == Op::EndLoop;
}

// The top-level LoopTest of the loop at `start`, or -1.
int topLevelTest(const Program& p, int start, int end) {
  int depth = 0;
  for (int k = start + 1; k < end; ++k) {
    Op o = p.code[k].op;
    if (o == Op::If || o == Op::Loop) ++depth;
    if (o == Op::EndIf || o == Op::EndLoop) --depth;
    if (o == Op::LoopTest && depth == 0) return k;
  }
  return -1;
}

// Slots stored anywhere in [from, to].
std::vector<char> storedIn(const Program& p, int from, int to) {
  std::vector<char> stored(p.slotCount(), 0);
  for (int i = from; i <= to; ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::StoreVar) stored[in.ia] = 1;
    if (in.op == Op::StoreIdx)
      for (int k = 0; k < in.ib; ++k) stored[in.ia + k] = 1;
  }
  return stored;
}

// Per instruction of the test part: its value is the same at every test of the loop.
std::vector<char> invariants(const Program& p, const LoopShape& l,
                             const std::vector<char>& stored) {
  std::vector<char> inv(p.code.size(), 0);
  auto operandInvariant = [&](ValueId v) { return v <= l.start || inv[v]; };
  for (int i = l.start + 1; i < l.test; ++i) {
    const Instr& in = p.code[i];
    switch (in.op) {
      case Op::Const:
      case Op::Input:
      case Op::Param: inv[i] = 1; break;
      case Op::LoadVar: inv[i] = !stored[in.ia]; break;
      case Op::LoadIdx: {
        bool any = false;
        for (int k = 0; k < in.ib; ++k) any = any || stored[in.ia + k];
        inv[i] = !any && operandInvariant(in.a);
        break;
      }
      case Op::StoreVar:
      case Op::StoreIdx:
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop: break;
      case Op::Neg:
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::Pow:
      case Op::Square:
      case Op::Sqrt:
      case Op::Exp:
      case Op::Log:
      case Op::Log10:
      case Op::Sin:
      case Op::Cos:
      case Op::Tan:
      case Op::Asin:
      case Op::Acos:
      case Op::Atan:
      case Op::Atan2:
      case Op::Sinh:
      case Op::Cosh:
      case Op::Tanh:
      case Op::Abs:
      case Op::Min:
      case Op::Max:
      case Op::Floor:
      case Op::Ceil:
      case Op::Trunc:
      case Op::Frac:
      case Op::Round:
      case Op::Fmod:
      case Op::ROr:
      case Op::RAnd:
      case Op::RSub:
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::EqEps:
      case Op::NeEps:
      case Op::And:
      case Op::Or:
      case Op::Not:
      case Op::Select:
      case Op::ZeroSetHint: {
        bool all = true;
        for (int k = 0; k < operandCount(in); ++k) all = all && operandInvariant(operand(in, k));
        inv[i] = all;
        break;
      }
    }
  }
  return inv;
}

// Slots certainly initialised when the loop at `start` is entered: attribute slots and slots
// stored at the program's top level before it (top-level code runs unconditionally, in order).
std::vector<char> initialisedAt(const Program& p, int start) {
  std::vector<char> init(p.slotCount(), 0);
  for (int s = 0; s < p.slotCount(); ++s) init[s] = p.slots[s].role == SlotRole::S;
  int depth = 0;
  for (int i = 0; i < start; ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::If || in.op == Op::Loop) ++depth;
    if (in.op == Op::EndIf || in.op == Op::EndLoop) --depth;
    if (depth == 0 && in.op == Op::StoreVar) init[in.ia] = 1;
  }
  return init;
}

// The body (after the test, to the EndLoop) can raise no point-mode error, holds no loop and
// stores no attribute (whose final value a capped evaluation would otherwise keep).
bool safeBody(const Program& p, const LoopShape& l, std::vector<char> init) {
  std::vector<char> attr(p.slotCount(), 0);
  for (int s : p.attrSlots) attr[s] = 1;
  int depth = 0;
  for (int i = l.test + 1; i < l.end; ++i) {
    const Instr& in = p.code[i];
    switch (in.op) {
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop: return false;
      case Op::If: ++depth; break;
      case Op::EndIf: --depth; break;
      case Op::LoadVar:
        if (!init[in.ia]) return false;
        break;
      case Op::StoreVar:
        if (attr[in.ia]) return false;
        if (depth == 0) init[in.ia] = 1;  // later loads in this iteration see it
        break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadIdx:
      case Op::StoreIdx:
      case Op::Else:
      case Op::Neg:
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::Pow:
      case Op::Square:
      case Op::Sqrt:
      case Op::Exp:
      case Op::Log:
      case Op::Log10:
      case Op::Sin:
      case Op::Cos:
      case Op::Tan:
      case Op::Asin:
      case Op::Acos:
      case Op::Atan:
      case Op::Atan2:
      case Op::Sinh:
      case Op::Cosh:
      case Op::Tanh:
      case Op::Abs:
      case Op::Min:
      case Op::Max:
      case Op::Floor:
      case Op::Ceil:
      case Op::Trunc:
      case Op::Frac:
      case Op::Round:
      case Op::Fmod:
      case Op::ROr:
      case Op::RAnd:
      case Op::RSub:
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::EqEps:
      case Op::NeEps:
      case Op::And:
      case Op::Or:
      case Op::Not:
      case Op::Select:
      case Op::ZeroSetHint:
        if (mayTrap(p, i)) return false;
        break;
    }
  }
  return true;
}

// The test part's instructions that change between tests can raise no point-mode error (the
// load of the counted slot `counter`, initialised before the loop, excepted), and it holds no
// region and no store (run once instead of at every test).
bool safeTestPart(const Program& p, const LoopShape& l, const std::vector<char>& inv, int counter) {
  for (int i = l.start + 1; i < l.test; ++i) {
    const Instr& in = p.code[i];
    if (isRegionOp(in.op) || in.op == Op::StoreVar || in.op == Op::StoreIdx) return false;
    if (inv[i]) continue;
    if (in.op == Op::LoadVar && in.ia == counter) continue;
    if (mayTrap(p, i)) return false;
  }
  return true;
}

bool isIntegral(double v) { return std::isfinite(v) && std::floor(v) == v; }

// The constant a slot holds when the loop at `start` is entered: the last store to it before
// the loop in the loop's own region, when no nested region in between stores it.
bool entryConstant(const Program& p, int start, int slot, double& value) {
  for (int i = start - 1; i >= 0; --i) {
    const Instr& in = p.code[i];
    if (in.op == Op::EndIf || in.op == Op::EndLoop) {  // a nested region: skip it
      int depth = 0, k = i;
      for (; k >= 0; --k) {
        Op o = p.code[k].op;
        if (o == Op::EndIf || o == Op::EndLoop) ++depth;
        if (o == Op::If || o == Op::Loop) {
          if (--depth == 0) break;
        }
      }
      if (k < 0 || storedIn(p, k, i)[slot]) return false;
      i = k;
      continue;
    }
    if (isRegionOp(in.op)) return false;  // the start of the enclosing region
    if (in.op == Op::StoreIdx && slot >= in.ia && slot < in.ia + in.ib) return false;
    if (in.op == Op::StoreVar && in.ia == slot) {
      if (!isConst(p, in.a)) return false;
      value = p.code[in.a].imm;
      return true;
    }
  }
  return false;
}

bool compareDouble(Op op, double a, double b) {
  DomainErr err = DomainErr::None;
  return hfTruth(hfPureOp(op, a, b, 0, err)) && err == DomainErr::None;
}

// The comparison as the float paths (batch evaluator, GLSL) make it.
bool compareFloat(Op op, float a, float b) {
  if (op == Op::Lt) return a < b;
  if (op == Op::Le) return a <= b;
  if (op == Op::Gt) return a > b;
  return op == Op::Ge && a >= b;
}

// Proof (b): a counted loop whose condition still holds after `cap` steps.
bool countedToCap(const Program& p, const LoopShape& l, int cap, int& counter) {
  const Instr& cond = p.code[p.code[l.test].a];
  if (cond.op != Op::Lt && cond.op != Op::Le && cond.op != Op::Gt && cond.op != Op::Ge)
    return false;
  // slot < bound, or bound < slot (as Gt/Lt etc. with the operands swapped)
  ValueId loadId = kNoValue;
  double bound = 0;
  bool slotLeft = false;
  auto isCounterLoad = [&](ValueId v) {
    return v > l.start && v < l.test && p.code[v].op == Op::LoadVar;
  };
  if (isCounterLoad(cond.a) && isConst(p, cond.b)) {
    loadId = cond.a, bound = p.code[cond.b].imm, slotLeft = true;
  } else if (isConst(p, cond.a) && isCounterLoad(cond.b)) {
    loadId = cond.b, bound = p.code[cond.a].imm;
  } else {
    return false;
  }
  const int slot = p.code[loadId].ia;
  // Exactly one store to the slot in the loop: at the body's top level, slot +- constant.
  int store = -1, depth = 0;
  for (int i = l.start + 1; i < l.end; ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::If || in.op == Op::Loop) ++depth;
    if (in.op == Op::EndIf || in.op == Op::EndLoop) --depth;
    if (in.op == Op::StoreIdx && slot >= in.ia && slot < in.ia + in.ib) return false;
    if (in.op == Op::StoreVar && in.ia == slot) {
      if (store >= 0 || depth != 0 || i < l.test) return false;
      store = i;
    }
  }
  if (store < 0) return false;
  const Instr& step = p.code[p.code[store].a];
  // A load of the slot before its one store reads the value the iteration started with.
  auto isBodyLoad = [&](ValueId v) {
    return v > l.start && v < store && p.code[v].op == Op::LoadVar && p.code[v].ia == slot;
  };
  double delta = 0;
  if (step.op == Op::Add && isBodyLoad(step.a) && isConst(p, step.b)) {
    delta = p.code[step.b].imm;
  } else if (step.op == Op::Add && isConst(p, step.a) && isBodyLoad(step.b)) {
    delta = p.code[step.a].imm;
  } else if (step.op == Op::Sub && isBodyLoad(step.a) && isConst(p, step.b)) {
    delta = -p.code[step.b].imm;
  } else {
    return false;
  }
  double first = 0;
  if (!entryConstant(p, l.start, slot, first)) return false;
  if (!isIntegral(first) || !isIntegral(delta)) return false;
  const double last = first + delta * cap;
  constexpr double kExactFloat = 16777216.0;  // 2^24: integers below are exact in float
  if (std::fabs(first) + std::fabs(delta) * cap > kExactFloat) return false;
  // The comparison is monotone along the steps: true at the first and the last test, true at
  // every test in between.
  const Op op = cond.op;
  const float boundF = static_cast<float>(bound);
  for (double v : {first, last}) {
    const double a = slotLeft ? v : bound, b = slotLeft ? bound : v;
    const float af = slotLeft ? static_cast<float>(v) : boundF;
    const float bf = slotLeft ? boundF : static_cast<float>(v);
    if (!compareDouble(op, a, b) || !compareFloat(op, af, bf)) return false;
  }
  counter = slot;
  return true;
}

// Removes the body of the loop and marks it capped at once.
void capAtOnce(Program& p, const LoopShape& l) {
  std::vector<ValueId> repl = identityMap(p);
  std::vector<char> keep(p.code.size(), 1);
  for (int i = l.test + 1; i < l.end; ++i) keep[i] = 0;
  p.code[l.start].ib = kLoopCappedAtOnce;
  compact(p, repl, keep);
}

}  // namespace

bool capRunawayLoops(Program& p) {
  bool changed = false;
  for (int i = 0; i < static_cast<int>(p.code.size()); ++i) {
    if (p.code[i].op != Op::Loop || loopCappedAtOnce(p.code[i])) continue;
    LoopShape l;
    l.start = i;
    l.end = regionEnd(p, i);
    l.test = topLevelTest(p, i, l.end);
    if (l.test < 0) continue;
    const int cap = p.code[i].ia > 0 ? p.code[i].ia : p.loopCap;
    const std::vector<char> stored = storedIn(p, l.start, l.end);
    const std::vector<char> inv = invariants(p, l, stored);
    int counter = -1;
    const ValueId cond = p.code[l.test].a;
    const bool proven = cond <= l.start || inv[cond] || countedToCap(p, l, cap, counter);
    if (!proven || !safeTestPart(p, l, inv, counter)) continue;
    std::vector<char> init = initialisedAt(p, l.start);
    if (counter >= 0) init[counter] = 1;  // stored on every entry (entryConstant)
    if (!safeBody(p, l, std::move(init))) continue;
    capAtOnce(p, l);
    changed = true;
  }
  return changed;
}

}  // namespace hfc
