// Constant folding and safe algebraic simplification:
// * a pure op whose operands are all constants becomes a Const, unless its evaluation would
//   raise a point-mode error (kept, so the error is still reported) or give a non-finite value;
// * Pow with a constant exponent on the integral branch equal to 2 becomes Square (the
//   reference returns 0 for |base| < 1e-6 where Square gives base^2 < 1e-12: documented);
// * x+0, 0+x, x-0, x*1, 1*x, x/1 -> x; neg(neg x) -> x; Select with a constant condition;
// * If with a constant condition: the untaken branch is removed and the If brackets go.
#include <cmath>
#include <vector>

#include "hfc/eval/hf_math.h"
#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

namespace {

bool constEq(const Program& p, ValueId v, double c) { return isConst(p, v) && p.code[v].imm == c; }

// Removes the untaken branch of If instructions with a constant condition.
bool foldConstantIfs(Program& p) {
  const int n = static_cast<int>(p.code.size());
  std::vector<char> keep(n, 1);
  bool changed = false;
  for (int i = 0; i < n; ++i) {
    const Instr& in = p.code[i];
    if (in.op != Op::If || !keep[i] || !isConst(p, in.a)) continue;
    bool taken = hfTruth(p.code[in.a].imm);
    int end = regionEnd(p, i);
    int elseAt = -1, depth = 0;
    for (int k = i + 1; k < end; ++k) {
      Op op = p.code[k].op;
      if (op == Op::If || op == Op::Loop) ++depth;
      if (op == Op::EndIf || op == Op::EndLoop) --depth;
      if (op == Op::Else && depth == 0) {
        elseAt = k;
        break;
      }
    }
    keep[i] = 0;
    keep[end] = 0;
    if (elseAt >= 0) keep[elseAt] = 0;
    int dropFrom = taken ? (elseAt >= 0 ? elseAt : end) : i;
    int dropTo = taken ? end : (elseAt >= 0 ? elseAt : end);
    for (int k = dropFrom; k <= dropTo; ++k) keep[k] = 0;
    changed = true;
  }
  if (!changed) return false;
  std::vector<ValueId> repl = identityMap(p);
  compact(p, repl, keep);
  return true;
}

}  // namespace

bool foldConstants(Program& p) {
  bool changed = false;
  const int n = static_cast<int>(p.code.size());
  std::vector<ValueId> repl = identityMap(p);
  auto res = [&](ValueId v) {
    while (v >= 0 && repl[v] != v) v = repl[v];
    return v;
  };
  for (int i = 0; i < n; ++i) {
    Instr& in = p.code[i];
    for (int k = 0; k < operandCount(in); ++k) operand(in, k) = res(operand(in, k));
    if (!hfIsArithmetic(in.op)) continue;
    const int ar = operandCount(in);
    bool allConst = true;
    for (int k = 0; k < ar; ++k) allConst = allConst && isConst(p, operand(in, k));
    if (allConst) {
      DomainErr err = DomainErr::None;
      double a = ar > 0 ? p.code[in.a].imm : 0, b = ar > 1 ? p.code[in.b].imm : 0,
             c = ar > 2 ? p.code[in.c].imm : 0;
      double v = hfPureOp(in.op, a, b, c, err);
      if (err == DomainErr::None && std::isfinite(v)) {
        in = Instr{Op::Const, kNoValue, kNoValue, kNoValue, 0, 0, v, in.loc};
        changed = true;
      }
      continue;
    }
    ValueId to = kNoValue;
    switch (in.op) {
      case Op::Add:
        if (constEq(p, in.b, 0))
          to = in.a;
        else if (constEq(p, in.a, 0))
          to = in.b;
        break;
      case Op::Sub:
        if (constEq(p, in.b, 0)) to = in.a;
        break;
      case Op::Mul:
        if (constEq(p, in.b, 1))
          to = in.a;
        else if (constEq(p, in.a, 1))
          to = in.b;
        break;
      case Op::Div:
        if (constEq(p, in.b, 1)) to = in.a;
        break;
      case Op::Neg:
        if (p.code[in.a].op == Op::Neg) to = p.code[in.a].a;
        break;
      case Op::Select:
        if (isConst(p, in.a)) to = hfTruth(p.code[in.a].imm) ? in.b : in.c;
        break;
      case Op::Pow:
        if (isConst(p, in.b)) {
          double e = p.code[in.b].imm;
          if (e > 0 && hfPowIsIntegral(e) && hfRound(e) == 2.0) {
            in.op = Op::Square;
            in.b = kNoValue;
            changed = true;
          }
        }
        break;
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
      case Op::ZeroSetHint: break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
      case Op::StoreVar:
      case Op::LoadIdx:
      case Op::StoreIdx:
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop: unexpectedOp(in.op, "foldConstants");  // skipped above: not arithmetic
    }
    if (to != kNoValue) {
      repl[i] = to;
      changed = true;
    }
  }
  for (int k = 0; k < 1; ++k)
    if (p.result >= 0) p.result = res(p.result);
  // Replaced instructions stay in place (now unused); DCE removes them. Replace uses now.
  if (changed) {
    std::vector<char> keep(n, 1);
    compact(p, repl, keep);
  }
  changed |= foldConstantIfs(p);
  return changed;
}

}  // namespace hfc
