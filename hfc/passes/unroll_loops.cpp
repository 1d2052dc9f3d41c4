// Unrolling of top-level loops whose trip count is known at compile time: the slot state at
// the loop entry is computed by constant propagation over the straight-line code before it,
// the loop is simulated on constants (slots written inside nested regions become unknown)
// and, when its condition is decided at every test within maxTripCount iterations (and within
// the loop's cap), the loop is replaced by n copies of test-part + body followed by one copy
// of the test part (its ops were evaluated by the final, false test too: strict errors stay).
#include <cmath>
#include <vector>

#include "hfc/eval/hf_math.h"
#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

namespace {

struct ConstState {
  std::vector<char> known;  // per instruction
  std::vector<double> value;
  std::vector<char> slotKnown;
  std::vector<double> slotValue;
  explicit ConstState(const Program& p)
      : known(p.code.size(), 0),
        value(p.code.size(), 0.0),
        slotKnown(p.slotCount(), 0),
        slotValue(p.slotCount(), 0.0) {}
};

void forgetStored(const Program& p, int from, int to, ConstState& st) {
  for (int i = from; i <= to; ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::StoreVar) st.slotKnown[in.ia] = 0;
    if (in.op == Op::StoreIdx)
      for (int k = 0; k < in.ib; ++k) st.slotKnown[in.ia + k] = 0;
  }
}

// Constant-evaluates the straight-line instructions of [from, to); nested regions only make
// the slots they store unknown.
void constEval(const Program& p, int from, int to, ConstState& st) {
  for (int i = from; i < to; ++i) {
    const Instr& in = p.code[i];
    st.known[i] = 0;
    switch (in.op) {
      case Op::If:
      case Op::Loop: {
        int end = regionEnd(p, i);
        forgetStored(p, i, end, st);
        i = end;
        continue;
      }
      case Op::Const:
        st.known[i] = 1;
        st.value[i] = in.imm;
        break;
      case Op::LoadVar:
        st.known[i] = st.slotKnown[in.ia];
        st.value[i] = st.slotValue[in.ia];
        break;
      case Op::StoreVar:
        st.slotKnown[in.ia] = st.known[in.a];
        st.slotValue[in.ia] = st.value[in.a];
        break;
      case Op::StoreIdx: {
        double r = st.known[in.a] ? hfRound(st.value[in.a]) : -1;
        if (r >= 1 && r <= in.ib) {
          int s = in.ia + static_cast<int>(r) - 1;
          st.slotKnown[s] = st.known[in.b];
          st.slotValue[s] = st.value[in.b];
        } else {
          for (int k = 0; k < in.ib; ++k) st.slotKnown[in.ia + k] = 0;
        }
        break;
      }
      case Op::LoadIdx: {
        double r = st.known[in.a] ? hfRound(st.value[in.a]) : -1;
        if (r >= 1 && r <= in.ib) {
          int s = in.ia + static_cast<int>(r) - 1;
          st.known[i] = st.slotKnown[s];
          st.value[i] = st.slotValue[s];
        }
        break;
      }
      case Op::Input:
      case Op::Param: break;  // not constants at compile time
      case Op::Else:
      case Op::EndIf:
      case Op::LoopTest:
      case Op::EndLoop: break;  // skipped with their region by its If or Loop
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
        const int ar = operandCount(in);
        bool all = true;
        for (int k = 0; k < ar; ++k) all = all && st.known[operand(in, k)];
        if (!all) break;
        DomainErr err = DomainErr::None;
        double v = hfPureOp(in.op, ar > 0 ? st.value[in.a] : 0, ar > 1 ? st.value[in.b] : 0,
                            ar > 2 ? st.value[in.c] : 0, err);
        if (err == DomainErr::None && std::isfinite(v)) {
          st.known[i] = 1;
          st.value[i] = v;
        }
        break;
      }
    }
  }
}

// Trip count of the top-level loop at `start`, or -1.
int tripCount(const Program& p, int start, int test, int end, int maxTrip) {
  ConstState st(p);
  constEval(p, 0, start, st);
  const int cap = p.code[start].ia > 0 ? p.code[start].ia : p.loopCap;
  for (int n = 0; n <= maxTrip; ++n) {
    constEval(p, start + 1, test, st);
    ValueId c = p.code[test].a;
    if (!st.known[c]) return -1;
    if (!hfTruth(st.value[c])) return n;
    if (n + 1 > cap) return -1;  // the point mode would report the cap
    constEval(p, test + 1, end, st);
  }
  return -1;
}

// Replaces the loop [start, end] by n copies of its test part and body plus one test part.
void unrollAt(Program& p, int start, int test, int end, int n) {
  std::vector<Instr> out(p.code.begin(), p.code.begin() + start);
  std::vector<ValueId> map(p.code.size(), kNoValue);
  for (int i = 0; i < start; ++i) map[i] = i;
  auto emitRange = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      if (i == test) continue;
      Instr in = p.code[i];
      for (int k = 0; k < operandCount(in); ++k) operand(in, k) = map[operand(in, k)];
      map[i] = static_cast<ValueId>(out.size());
      out.push_back(in);
    }
  };
  for (int k = 0; k < n; ++k) emitRange(start + 1, end);
  emitRange(start + 1, test);
  const int delta = static_cast<int>(out.size()) - (end + 1);
  for (int i = end + 1; i < static_cast<int>(p.code.size()); ++i) {
    Instr in = p.code[i];
    for (int k = 0; k < operandCount(in); ++k) {
      ValueId& v = operand(in, k);
      v = v < start ? v : v + delta;
    }
    out.push_back(in);
  }
  if (p.result > end) p.result += delta;
  p.code = std::move(out);
}

}  // namespace

bool unrollLoops(Program& p, int maxTripCount, int maxInstructions) {
  bool changed = false;
  for (int i = 0; i < static_cast<int>(p.code.size()); ++i) {
    const Op op = p.code[i].op;
    if (op == Op::If) {  // only top-level loops
      i = regionEnd(p, i);
      continue;
    }
    if (op != Op::Loop) continue;
    int end = regionEnd(p, i), test = -1, depth = 0;
    for (int k = i + 1; k < end; ++k) {
      Op o = p.code[k].op;
      if (o == Op::If || o == Op::Loop) ++depth;
      if (o == Op::EndIf || o == Op::EndLoop) --depth;
      if (o == Op::LoopTest && depth == 0) {
        test = k;
        break;
      }
    }
    int n = test < 0 ? -1 : tripCount(p, i, test, end, maxTripCount);
    if (n < 0) {
      i = end;
      continue;
    }
    long grown = static_cast<long>(p.code.size()) + static_cast<long>(n) * (end - i - 1) +
                 (test - i - 1) - (end - i + 1);
    if (grown > maxInstructions) {
      i = end;
      continue;
    }
    unrollAt(p, i, test, end, n);
    changed = true;
    --i;  // the copies start at i; re-scan from there (nested loops are now top-level)
  }
  return changed;
}

}  // namespace hfc
