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

}  // namespace

bool convertIfs(Program& p, int maxOps) {
  const int n = static_cast<int>(p.code.size());
  const int ns = p.slotCount();
  // Must-initialised slots at each If, by a walk with region merging.
  std::vector<char> init(ns, 0);
  for (int s = 0; s < ns; ++s) init[s] = p.slots[s].role == SlotRole::S;
  struct Frame {
    std::vector<char> entry, thenState;
    bool isLoop, sawElse = false;
  };
  std::vector<Frame> stack;
  std::vector<Candidate> cands;
  std::vector<std::vector<char>> initAt;
  for (int i = 0; i < n; ++i) {
    const Instr& in = p.code[i];
    switch (in.op) {
      case Op::StoreVar: init[in.ia] = 1; break;
      case Op::If: {
        Candidate c;
        if (qualifies(p, i, maxOps, c)) {
          cands.push_back(c);
          initAt.push_back(init);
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
      default: break;
    }
  }
  if (cands.empty()) return false;

  // Rebuild; a candidate needing the old value of a possibly uninitialised slot stays an If.
  std::vector<Instr> out;
  out.reserve(n + 8 * cands.size());
  std::vector<ValueId> map(n, kNoValue);
  auto remap = [&](Instr in) {
    for (int k = 0; k < operandCount(in); ++k) operand(in, k) = map[operand(in, k)];
    return in;
  };
  bool changed = false;
  size_t ci = 0;
  for (int i = 0; i < n; ++i) {
    while (ci < cands.size() && cands[ci].ifAt < i) ++ci;
    if (ci < cands.size() && cands[ci].ifAt == i) {
      const Candidate& c = cands[ci];
      std::vector<ValueId> thenVal(ns, kNoValue), elseVal(ns, kNoValue);
      std::vector<int> order;
      const int thenEnd = c.elseAt >= 0 ? c.elseAt : c.endAt;
      bool ok = true;
      for (int k = c.ifAt + 1; k < c.endAt; ++k) {
        const Instr& in = p.code[k];
        if (in.op != Op::StoreVar) continue;
        bool inThen = k < thenEnd;
        (inThen ? thenVal : elseVal)[in.ia] = in.a;
        bool seen = false;
        for (int s : order) seen = seen || s == in.ia;
        if (!seen) order.push_back(in.ia);
      }
      for (int s : order)
        if ((thenVal[s] == kNoValue || elseVal[s] == kNoValue) && !initAt[ci][s]) ok = false;
      if (ok) {
        // Old values, the hoisted arms, then one Select and store per written slot.
        std::vector<ValueId> oldVal(ns, kNoValue);
        for (int s : order)
          if (thenVal[s] == kNoValue || elseVal[s] == kNoValue) {
            Instr ld;
            ld.op = Op::LoadVar;
            ld.ia = s;
            ld.loc = p.code[i].loc;
            oldVal[s] = static_cast<ValueId>(out.size());
            out.push_back(ld);
          }
        for (int k = c.ifAt + 1; k < c.endAt; ++k) {
          const Instr& in = p.code[k];
          if (in.op == Op::StoreVar || in.op == Op::Else) continue;
          map[k] = static_cast<ValueId>(out.size());
          out.push_back(remap(in));
        }
        ValueId cond = map[p.code[i].a];
        for (int s : order) {
          ValueId t = thenVal[s] != kNoValue ? map[thenVal[s]] : oldVal[s];
          ValueId e = elseVal[s] != kNoValue ? map[elseVal[s]] : oldVal[s];
          Instr sel;
          sel.op = Op::Select;
          sel.a = cond;
          sel.b = t;
          sel.c = e;
          sel.loc = p.code[i].loc;
          ValueId sv = static_cast<ValueId>(out.size());
          out.push_back(sel);
          Instr st;
          st.op = Op::StoreVar;
          st.ia = s;
          st.a = sv;
          st.loc = p.code[i].loc;
          out.push_back(st);
        }
        i = c.endAt;
        changed = true;
        continue;
      }
    }
    map[i] = static_cast<ValueId>(out.size());
    out.push_back(remap(p.code[i]));
  }
  if (!changed) return false;
  if (p.result >= 0) p.result = map[p.result];
  p.code = std::move(out);
  return true;
}

}  // namespace hfc
