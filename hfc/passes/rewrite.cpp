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
    case Op::Mul: return in.a == in.b || (nonNegative(p, in.a, depth + 1) && nonNegative(p, in.b, depth + 1));
    case Op::Add:
    case Op::Max:
    case Op::Min:
      if (in.op == Op::Max)
        return nonNegative(p, in.a, depth + 1) || nonNegative(p, in.b, depth + 1);
      return nonNegative(p, in.a, depth + 1) && nonNegative(p, in.b, depth + 1);
    default: return false;
  }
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
    default: return false;
  }
}

}  // namespace hfc::passes
