// Bracket matching for If/Else/EndIf and Loop/LoopTest/EndLoop.
#include "hfc/eval/control_map.h"

namespace hfc {

ControlMap::ControlMap(const Program& p)
    : match(p.code.size(), -1), endIf(p.code.size(), -1), arity(p.code.size(), 0) {
  for (size_t i = 0; i < p.code.size(); ++i)
    arity[i] = static_cast<unsigned char>(opInfo(p.code[i].op).arity);
  initialInit.resize(p.slots.size());
  for (size_t s = 0; s < p.slots.size(); ++s)
    initialInit[s] = p.slots[s].role == SlotRole::S ? 1 : 0;
  struct Open {
    int start;               // If or Loop
    int elseAt = -1;         // Else of an If
    std::vector<int> tests;  // LoopTests of a Loop
  };
  std::vector<Open> stack;
  for (int i = 0; i < static_cast<int>(p.code.size()); ++i) {
    switch (p.code[i].op) {
      case Op::If:
      case Op::Loop: {
        Open o;
        o.start = i;
        stack.push_back(std::move(o));
        break;
      }
      case Op::Else:
        if (!stack.empty()) stack.back().elseAt = i;
        break;
      case Op::LoopTest:
        // A LoopTest belongs to the innermost open Loop.
        for (int k = static_cast<int>(stack.size()) - 1; k >= 0; --k)
          if (p.code[stack[k].start].op == Op::Loop) {
            stack[k].tests.push_back(i);
            break;
          }
        break;
      case Op::EndIf:
        if (!stack.empty()) {
          Open o = stack.back();
          stack.pop_back();
          match[o.start] = o.elseAt >= 0 ? o.elseAt : i;
          endIf[o.start] = i;
          if (o.elseAt >= 0) match[o.elseAt] = i;
          match[i] = o.start;
        }
        break;
      case Op::EndLoop:
        if (!stack.empty()) {
          Open o = stack.back();
          stack.pop_back();
          match[o.start] = i;
          match[i] = o.start;
          for (int t : o.tests) match[t] = i;
        }
        break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
      case Op::StoreVar:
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
      case Op::ZeroSetHint: break;  // not control flow
    }
  }
}

}  // namespace hfc
