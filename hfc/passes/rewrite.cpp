// Compaction (replace + remove + renumber), region scanning and trap analysis.
#include "hfc/passes/rewrite.h"

#include <cmath>

#include "hfc/eval/hf_math.h"

namespace hfc::passes {

std::vector<ValueId> identityMap(const Program& p) {
  std::vector<ValueId> m(p.code.size());
  for (size_t i = 0; i < m.size(); ++i) m[i] = static_cast<ValueId>(i);
  return m;
}

namespace {
ValueId resolve(std::vector<ValueId>& repl, ValueId v) {
  if (v < 0) return v;
  ValueId r = v;
  while (repl[r] != r) r = repl[r];
  while (repl[v] != r) {  // path compression
    ValueId next = repl[v];
    repl[v] = r;
    v = next;
  }
  return r;
}
}  // namespace

void compact(Program& p, std::vector<ValueId>& repl, const std::vector<char>& keep) {
  std::vector<ValueId> newId(p.code.size(), kNoValue);
  std::vector<Instr> out;
  out.reserve(p.code.size());
  for (size_t i = 0; i < p.code.size(); ++i) {
    if (!keep[i]) continue;
    Instr in = p.code[i];
    for (int k = 0; k < operandCount(in); ++k) {
      ValueId& v = operand(in, k);
      v = newId[resolve(repl, v)];
    }
    newId[i] = static_cast<ValueId>(out.size());
    out.push_back(in);
  }
  if (p.result >= 0) p.result = newId[resolve(repl, p.result)];
  p.code = std::move(out);
}

int regionEnd(const Program& p, int start) {
  int depth = 0;
  for (int i = start; i < static_cast<int>(p.code.size()); ++i) {
    Op op = p.code[i].op;
    if (op == Op::If || op == Op::Loop) ++depth;
    if (op == Op::EndIf || op == Op::EndLoop) {
      if (--depth == 0) return i;
    }
  }
  return static_cast<int>(p.code.size()) - 1;
}

namespace {
// Conservative sign facts: true when v is certainly >= 0 (and not NaN from its own op).
bool nonNegative(const Program& p, ValueId v, int depth = 0) {
  if (v < 0 || depth > 8) return false;
  const Instr& in = p.code[v];
  switch (in.op) {
    case Op::Const: return in.imm >= 0;
    case Op::Square:
    case Op::Abs:
    case Op::Exp:
    case Op::Cosh: return true;
    case Op::Sqrt: return true;
    case Op::Mul:
      return in.a == in.b || (nonNegative(p, in.a, depth + 1) && nonNegative(p, in.b, depth + 1));
    case Op::Add:
    case Op::Max:
    case Op::Min:
      if (in.op == Op::Max)
        return nonNegative(p, in.a, depth + 1) || nonNegative(p, in.b, depth + 1);
      return nonNegative(p, in.a, depth + 1) && nonNegative(p, in.b, depth + 1);
    case Op::Input:
    case Op::Param:
    case Op::LoadVar:
    case Op::StoreVar:
    case Op::LoadIdx:
    case Op::StoreIdx:
    case Op::Neg:
    case Op::Sub:
    case Op::Div:
    case Op::Pow:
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
    case Op::Tanh:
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
    case Op::If:
    case Op::Else:
    case Op::EndIf:
    case Op::Loop:
    case Op::LoopTest:
    case Op::EndLoop: return false;
  }
  return false;
}

bool constAtLeast(const Program& p, ValueId v, double m) {
  return isConst(p, v) && std::fabs(p.code[v].imm) >= m;
}
}  // namespace

bool mayTrap(const Program& p, int i) {
  const Instr& in = p.code[i];
  switch (in.op) {
    case Op::Div: return !constAtLeast(p, in.b, kEps);
    case Op::Pow: {
      if (constAtLeast(p, in.a, kEps) && p.code[in.a].imm > 0) return false;
      if (isConst(p, in.b)) {
        double e = p.code[in.b].imm;
        if (e > kEps && hfPowIsIntegral(e)) return false;  // integral positive: never traps
      }
      return true;
    }
    case Op::Sqrt: return !nonNegative(p, in.a);
    case Op::Log:
    case Op::Log10:
    case Op::Tan:
    case Op::Asin:
    case Op::Acos:
    case Op::LoadVar:
    case Op::LoadIdx:
    case Op::StoreIdx: return true;
    case Op::Const:
    case Op::Input:
    case Op::Param:
    case Op::StoreVar:
    case Op::Neg:
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Square:
    case Op::Exp:
    case Op::Sin:
    case Op::Cos:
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
    case Op::If:
    case Op::Else:
    case Op::EndIf:
    case Op::Loop:
    case Op::LoopTest:
    case Op::EndLoop: return false;
  }
  return false;
}

}  // namespace hfc::passes
