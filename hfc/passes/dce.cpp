// Dead-code elimination: dead stores (to slots never read and not attributes, or overwritten
// in the same region before any read), unused values (an unused value that may raise a
// point-mode error is kept unless keepTraps is false), and empty If regions.
#include <vector>

#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

namespace {

// Marks stores that can never be observed.
void deadStores(const Program& p, std::vector<char>& deadStore) {
  const int n = static_cast<int>(p.code.size());
  const int ns = p.slotCount();
  std::vector<char> read(ns, 0);
  for (const Instr& in : p.code) {
    if (in.op == Op::LoadVar) read[in.ia] = 1;
    if (in.op == Op::LoadIdx)
      for (int k = 0; k < in.ib; ++k) read[in.ia + k] = 1;
  }
  for (int s : p.attrSlots) read[s] = 1;
  std::vector<int> pending(ns, -1);  // last store in this stretch, not yet read
  for (int i = 0; i < n; ++i) {
    const Instr& in = p.code[i];
    switch (in.op) {
      case Op::StoreVar:
        if (!read[in.ia]) {
          deadStore[i] = 1;
          break;
        }
        if (pending[in.ia] >= 0) deadStore[pending[in.ia]] = 1;
        pending[in.ia] = i;
        break;
      case Op::StoreIdx:  // kept (its index check may trap); it may write any element
        for (int k = 0; k < in.ib; ++k) pending[in.ia + k] = -1;
        break;
      case Op::LoadVar: pending[in.ia] = -1; break;
      case Op::LoadIdx:
        for (int k = 0; k < in.ib; ++k) pending[in.ia + k] = -1;
        break;
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop: std::fill(pending.begin(), pending.end(), -1); break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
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
      case Op::ZeroSetHint: break;  // no slot access
    }
  }
}

}  // namespace

bool eliminateDeadCode(Program& p, bool keepTraps) {
  const int n = static_cast<int>(p.code.size());
  std::vector<char> deadStore(n, 0);
  deadStores(p, deadStore);
  std::vector<char> live(n, 0);
  if (p.result >= 0) live[p.result] = 1;
  for (int i = n - 1; i >= 0; --i) {
    const Instr& in = p.code[i];
    bool root = false;
    switch (in.op) {
      case Op::StoreVar: root = !deadStore[i]; break;
      case Op::StoreIdx: root = true; break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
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
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop:
        root = opInfo(in.op).kind == OpKind::Control || (keepTraps && mayTrap(p, i));
        break;
    }
    if (root) live[i] = 1;
    if (!live[i]) continue;
    for (int k = 0; k < operandCount(in); ++k) live[operand(in, k)] = 1;
  }
  // Empty If regions: If immediately closed (or Else immediately closed).
  for (int i = 0; i < n; ++i) {
    if (p.code[i].op != Op::If) continue;
    int j = i + 1;
    while (j < n && !live[j]) ++j;
    if (j < n && p.code[j].op == Op::EndIf) {
      live[i] = live[j] = 0;
    } else if (j < n && p.code[j].op == Op::Else) {
      int k = j + 1;
      while (k < n && !live[k]) ++k;
      if (k < n && p.code[k].op == Op::EndIf) live[i] = live[j] = live[k] = 0;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (p.code[i].op != Op::Else || !live[i]) continue;
    int j = i + 1;
    while (j < n && !live[j]) ++j;
    if (j < n && p.code[j].op == Op::EndIf) live[i] = 0;  // empty else part
  }
  bool changed = false;
  for (int i = 0; i < n; ++i) changed = changed || !live[i];
  if (!changed) return false;
  std::vector<ValueId> repl = identityMap(p);
  compact(p, repl, live);
  return true;
}

}  // namespace hfc
