// Implementation of the shared hfLib builder helpers (lib_util.h).
#include "hfc/lib/lib_util.h"

namespace hfc::lib {

ValueId Call::elem(int i, int k) {
  const LibArg& a = args_[i];
  if (a.kind != ArgKind::Array || k < 0 || k >= a.size) {
    error("array '" + a.name + "' has " + std::to_string(a.size) +
          " element(s), the call reads element " + std::to_string(k + 1));
    return nan();
  }
  return b_.load(a.firstSlot + k);
}

ValueId Call::elemAt(int i, ValueId index0) {
  const LibArg& a = args_[i];
  return b_.loadIndexed(a.firstSlot, a.size, b_.add(index0, b_.constant(1.0)));
}

void Call::setElem(int i, int k, ValueId v) {
  const LibArg& a = args_[i];
  if (a.kind != ArgKind::Array || k < 0 || k >= a.size) {
    error("array '" + a.name + "' has " + std::to_string(a.size) +
          " element(s), the call writes element " + std::to_string(k + 1));
    return;
  }
  b_.store(a.firstSlot + k, v);
}

bool Call::constValue(ValueId v, double& out) const {
  const Program& p = b_.program();
  if (v < 0 || v >= static_cast<ValueId>(p.code.size())) return false;
  const Instr& in = p.code[v];
  if (in.op == Op::Const) {
    out = in.imm;
    return true;
  }
  if (in.op != Op::LoadVar) return false;
  // Walk back through straight-line code to the last store of that slot.
  for (ValueId i = v - 1; i >= 0; --i) {
    const Instr& s = p.code[i];
    if (opInfo(s.op).kind == OpKind::Control || s.op == Op::StoreIdx) return false;
    if (s.op == Op::StoreVar && s.ia == in.ia) {
      return constValue(s.a, out);
    }
  }
  return false;
}

ValueId cPowNonNeg(Builder& b, ValueId u, ValueId e) {
  ValueId pos = gt(b, u, b.constant(0.0));
  ValueId safe = guardDen(b, pos, u);
  ValueId viaLog = b.unary(Op::Exp, b.mul(e, b.unary(Op::Log, safe)));
  // pow(0, e) = 0 for e > 0, 1 for e == 0, +inf for e < 0.
  ValueId atZero =
      b.select(gt(b, e, b.constant(0.0)), b.constant(0.0),
               b.select(lt(b, e, b.constant(0.0)),
                        b.constant(std::numeric_limits<double>::infinity()), b.constant(1.0)));
  return b.select(pos, viaLog, atZero);
}

ValueId notImplemented(Call& k) {
  k.error("this hfLib function is not implemented by frep yet (see hfc/lib/README.md)");
  return k.nan();
}

}  // namespace hfc::lib
