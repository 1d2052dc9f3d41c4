// If-conversion: an innermost If region whose arms hold only non-trapping pure ops and
// StoreVars (no loads, no indexed access, no nested control, at most maxOps instructions)
// becomes straight-line code: the arms' ops are evaluated unconditionally and every slot
// written in an arm gets Select(cond, then-value, else-value), the missing side being the
// slot's value before the If (loaded there; the slot must be certainly initialised then, so
// the load cannot raise an error). Nothing can newly fail: hoisted ops never trap.
#include <vector>

#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

namespace {

struct Candidate {
  int ifAt = -1, elseAt = -1, endAt = -1;
  std::vector<char> initAtIf;  // per slot: certainly initialised when the If is reached
};

// The If at i qualifies structurally (arms of pure non-trapping ops and StoreVars).
bool qualifies(const Program& p, int i, int maxOps, Candidate& c) {
  c.ifAt = i;
  int n = 0;
  for (int k = i + 1; k < static_cast<int>(p.code.size()); ++k) {
    const Instr& in = p.code[k];
    if (in.op == Op::Else) {
      if (c.elseAt >= 0) return false;
      c.elseAt = k;
      continue;
    }
    if (in.op == Op::EndIf) {
      c.endAt = k;
      return true;
    }
    if (++n > maxOps) return false;
    if (in.op == Op::StoreVar) continue;
    if (opInfo(in.op).kind != OpKind::Pure || mayTrap(p, k)) return false;
  }
  return false;
}

// The qualifying Ifs in order, each with the slots certainly initialised when it is reached
// (a walk that merges the states of an If's arms and forgets a loop body's stores).
std::vector<Candidate> findCandidates(const Program& p, int maxOps) {
  const int n = static_cast<int>(p.code.size());
  const int ns = p.slotCount();
  std::vector<char> init(ns, 0);
  for (int s = 0; s < ns; ++s) init[s] = p.slots[s].role == SlotRole::S;
  struct Frame {
    std::vector<char> entry, thenState;
    bool isLoop, sawElse = false;
  };
  std::vector<Frame> stack;
  std::vector<Candidate> cands;
  for (int i = 0; i < n; ++i) {
    const Instr& in = p.code[i];
    switch (in.op) {
      case Op::StoreVar: init[in.ia] = 1; break;
      case Op::If: {
        Candidate c;
        if (qualifies(p, i, maxOps, c)) {
          c.initAtIf = init;
          cands.push_back(std::move(c));
        }
        stack.push_back({init, {}, false});
        break;
      }
      case Op::Loop: stack.push_back({init, {}, true}); break;
      case Op::Else:
        if (!stack.empty()) {
          stack.back().thenState = init;
          stack.back().sawElse = true;
          init = stack.back().entry;
        }
        break;
      case Op::EndIf:
        if (!stack.empty()) {
          Frame f = std::move(stack.back());
          stack.pop_back();
          // Initialised after the If: on entry, or in both arms.
          if (f.sawElse)
            for (int s = 0; s < ns; ++s) init[s] = init[s] && f.thenState[s];
          else
            init = f.entry;
        }
        break;
      case Op::EndLoop:
        if (!stack.empty()) {
          init = stack.back().entry;
          stack.pop_back();
        }
        break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
      case Op::LoadIdx:
      case Op::StoreIdx:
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
      case Op::LoopTest: break;  // initialises nothing
    }
  }
  return cands;
}

// The slots a candidate's arms store, with the value each arm stores last (kNoValue where
// that arm does not store the slot), in order of first store.
struct ArmStores {
  std::vector<ValueId> thenVal, elseVal;  // per slot
  std::vector<int> order;
};

ArmStores armStores(const Program& p, const Candidate& c) {
  const int ns = p.slotCount();
  ArmStores a{std::vector<ValueId>(ns, kNoValue), std::vector<ValueId>(ns, kNoValue), {}};
  const int thenEnd = c.elseAt >= 0 ? c.elseAt : c.endAt;
  for (int k = c.ifAt + 1; k < c.endAt; ++k) {
    const Instr& in = p.code[k];
    if (in.op != Op::StoreVar) continue;
    bool inThen = k < thenEnd;
    (inThen ? a.thenVal : a.elseVal)[in.ia] = in.a;
    bool seen = false;
    for (int s : a.order) seen = seen || s == in.ia;
    if (!seen) a.order.push_back(in.ia);
  }
  return a;
}

// in with its operands renumbered through map (old id -> id in the rebuilt code).
Instr remapped(Instr in, const std::vector<ValueId>& map) {
  for (int k = 0; k < operandCount(in); ++k) operand(in, k) = map[operand(in, k)];
  return in;
}

// Appends the straight-line form of candidate c to out (old values of the slots an arm
// leaves unwritten, the hoisted arms, then one Select and store per written slot) and
// records the new ids in map. Appends nothing and returns false when an old value is needed
// from a slot that may be uninitialised at the If.
bool emitConverted(const Program& p, const Candidate& c, std::vector<Instr>& out,
                   std::vector<ValueId>& map) {
  const ArmStores arms = armStores(p, c);
  auto oneSided = [&](int s) { return arms.thenVal[s] == kNoValue || arms.elseVal[s] == kNoValue; };
  for (int s : arms.order)
    if (oneSided(s) && !c.initAtIf[s]) return false;
  const SourceLoc loc = p.code[c.ifAt].loc;
  std::vector<ValueId> oldVal(p.slotCount(), kNoValue);
  for (int s : arms.order)
    if (oneSided(s)) {
      Instr ld;
      ld.op = Op::LoadVar;
      ld.ia = s;
      ld.loc = loc;
      oldVal[s] = static_cast<ValueId>(out.size());
      out.push_back(ld);
    }
  for (int k = c.ifAt + 1; k < c.endAt; ++k) {
    const Instr& in = p.code[k];
    if (in.op == Op::StoreVar || in.op == Op::Else) continue;
    map[k] = static_cast<ValueId>(out.size());
    out.push_back(remapped(in, map));
  }
  const ValueId cond = map[p.code[c.ifAt].a];
  for (int s : arms.order) {
    Instr sel;
    sel.op = Op::Select;
    sel.a = cond;
    sel.b = arms.thenVal[s] != kNoValue ? map[arms.thenVal[s]] : oldVal[s];
    sel.c = arms.elseVal[s] != kNoValue ? map[arms.elseVal[s]] : oldVal[s];
    sel.loc = loc;
    const ValueId sv = static_cast<ValueId>(out.size());
    out.push_back(sel);
    Instr st;
    st.op = Op::StoreVar;
    st.ia = s;
    st.a = sv;
    st.loc = loc;
    out.push_back(st);
  }
  return true;
}

}  // namespace

bool convertIfs(Program& p, int maxOps) {
  const std::vector<Candidate> cands = findCandidates(p, maxOps);
  if (cands.empty()) return false;
  // Rebuild; a candidate needing the old value of a possibly uninitialised slot stays an If.
  const int n = static_cast<int>(p.code.size());
  std::vector<Instr> out;
  out.reserve(n + 8 * cands.size());
  std::vector<ValueId> map(n, kNoValue);
  bool changed = false;
  size_t ci = 0;
  for (int i = 0; i < n; ++i) {
    while (ci < cands.size() && cands[ci].ifAt < i) ++ci;
    if (ci < cands.size() && cands[ci].ifAt == i && emitConverted(p, cands[ci], out, map)) {
      i = cands[ci].endAt;
      changed = true;
      continue;
    }
    map[i] = static_cast<ValueId>(out.size());
    out.push_back(remapped(p.code[i], map));
  }
  if (!changed) return false;
  if (p.result >= 0) p.result = map[p.result];
  p.code = std::move(out);
  return true;
}

}  // namespace hfc
