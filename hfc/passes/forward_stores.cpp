// Store-to-load forwarding (slot promotion to SSA in straight-line code): a LoadVar whose slot
// holds a known SSA value visible at that point is replaced by that value; a LoadIdx with a
// constant in-range index becomes a LoadVar first. Region rules: inside If/Else the state at
// the If is inherited; after EndIf every slot stored in either branch is unknown; a Loop
// forgets, at entry and at exit, every slot stored anywhere in its body.
// Uninitialised reads stay: a load is only forwarded from a store (or an earlier load) that
// certainly executed before it.
#include <vector>

#include "hfc/eval/hf_math.h"
#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

namespace {

// Constant in-range index of a LoadIdx/StoreIdx, or -1.
int constElement(const Program& p, const Instr& in) {
  if (!isConst(p, in.a)) return -1;
  double r = hfRound(p.code[in.a].imm);
  if (!(r >= 1 && r <= in.ib)) return -1;
  return static_cast<int>(r) - 1;
}

// Slots a region [start, end] may store to.
void storedSlots(const Program& p, int start, int end, std::vector<char>& out) {
  for (int i = start; i <= end; ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::StoreVar) out[in.ia] = 1;
    if (in.op == Op::StoreIdx)
      for (int k = 0; k < in.ib; ++k) out[in.ia + k] = 1;
  }
}

}  // namespace

bool forwardStores(Program& p) {
  bool changed = false;
  // LoadIdx/StoreIdx with constant in-range index -> LoadVar/StoreVar.
  for (Instr& in : p.code) {
    if (in.op != Op::LoadIdx && in.op != Op::StoreIdx) continue;
    int e = constElement(p, in);
    if (e < 0) continue;
    if (in.op == Op::LoadIdx) {
      in.op = Op::LoadVar;
      in.a = kNoValue;
    } else {
      in.op = Op::StoreVar;
      in.a = in.b;
      in.b = kNoValue;
    }
    in.ia += e;
    in.ib = 0;
    changed = true;
  }

  const int ns = p.slotCount();
  const int n = static_cast<int>(p.code.size());
  std::vector<ValueId> known(ns, kNoValue);
  std::vector<ValueId> repl = identityMap(p);
  struct Frame {
    std::vector<ValueId> saved;  // state at region entry
    std::vector<char> stored;    // slots stored inside (If: both branches so far)
    bool isLoop;
  };
  std::vector<Frame> stack;
  auto markStored = [&](int s) {
    for (Frame& f : stack) f.stored[s] = 1;
  };
  for (int i = 0; i < n; ++i) {
    Instr& in = p.code[i];
    switch (in.op) {
      case Op::LoadVar:
        if (known[in.ia] != kNoValue) {
          repl[i] = known[in.ia];
          changed = true;
        } else {
          known[in.ia] = i;  // later loads reuse this one
        }
        break;
      case Op::StoreVar: {
        ValueId v = in.a;
        while (repl[v] != v) v = repl[v];
        known[in.ia] = v;
        markStored(in.ia);
        break;
      }
      case Op::StoreIdx:
        for (int k = 0; k < in.ib; ++k) {
          known[in.ia + k] = kNoValue;
          markStored(in.ia + k);
        }
        break;
      case Op::If: stack.push_back({known, std::vector<char>(ns, 0), false}); break;
      case Op::Loop: {
        Frame f{{}, std::vector<char>(ns, 0), true};
        storedSlots(p, i, regionEnd(p, i), f.stored);
        for (int s = 0; s < ns; ++s)
          if (f.stored[s]) known[s] = kNoValue;
        f.saved = known;
        for (int s = 0; s < ns; ++s)
          if (f.stored[s]) markStored(s);
        stack.push_back(std::move(f));
        break;
      }
      case Op::Else:
        if (!stack.empty()) known = stack.back().saved;
        break;
      case Op::EndIf:
      case Op::EndLoop:
        if (!stack.empty()) {
          Frame f = std::move(stack.back());
          stack.pop_back();
          known = f.saved;
          for (int s = 0; s < ns; ++s)
            if (f.stored[s]) known[s] = kNoValue;
        }
        break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadIdx:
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
      case Op::LoopTest: break;  // neither reads nor writes a slot's known value
    }
  }
  if (!changed) return false;
  std::vector<char> keep(n, 1);
  for (int i = 0; i < n; ++i)
    if (repl[i] != i) keep[i] = 0;
  compact(p, repl, keep);
  return true;
}

}  // namespace hfc
